// SPDX-License-Identifier: MIT
// lbm-bench: throughput of the D3Q19 sweep in MLUPS (million lattice-cell updates per second) for
//   (1) a periodic pure-fluid box (TRT, vectorised fast path), and
//   (2) a packed bed of spheres with PSM on (FCC lattice of jittered spheres, porosity ~0.4, d = 8 cells),
// with 1 and 2 threads, against the roofline MLUPS_max = B / 304 B, B the non-temporal triad bandwidth
// measured in the same run with the same thread count. Usage: lbm-bench [n (default 200)] [steps (default 20)]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <omp.h>
#include <random>
#include <vector>

#include "Triad.hpp"
#include "lbm/LbmSolver.hpp"

using namespace lbm;

namespace {

double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Bed {
  std::vector<Real> pos, vel, radius;
  Real solid = 0, diameter = 0;
};

//! FCC lattice (4 spheres per cube of side a) of spheres of diameter ~d filling the periodic box: m = n / A
//! cubes per side (A the cube side for diameter d), the radius then set so that the solid fraction is
//! 0.74048 (r / r_touch)^3 = 0.6, centres jittered by +-0.1 d (jittered neighbours may overlap slightly,
//! as in a compressed packing; their shared cells use the two PSM slots).
Bed fccBed(int n, Real d) {
  Bed bed;
  const Real shrink = std::cbrt(0.6 / 0.74048);
  const Real A = d / 2 / shrink * 2 * std::sqrt(2.0);
  const int m = std::max(1, int(std::lround(n / A)));
  const Real a = Real(n) / m, r = a / (2 * std::sqrt(2.0)) * shrink;
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> jit(-0.1 * d, 0.1 * d);
  const Real basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        for (const auto& b : basis) {
          const Real p[3] = {(i + b[0] + 0.25) * a, (j + b[1] + 0.25) * a, (k + b[2] + 0.25) * a};
          for (int c = 0; c < 3; ++c) bed.pos.push_back(p[c] + jit(rng));
          for (int c = 0; c < 3; ++c) bed.vel.push_back(0);
          bed.radius.push_back(r);
        }
  bed.solid = bed.radius.size() * 4.0 / 3 * M_PI * r * r * r / (Real(n) * n * n);
  bed.diameter = 2 * r;
  return bed;
}

//! MLUPS of `steps` sweeps after one warm-up step.
double mlups(LbmSolver& s, int steps) {
  s.step();
  const double t0 = seconds();
  s.run(steps);
  return double(s.grid().cells()) * steps / (seconds() - t0) / 1e6;
}

} // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 200;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 20;
  const std::size_t triadN = (std::size_t(1) << 30) / 8 / 3 * 3 / 2; // 3 arrays, 1.5 GiB in total
  std::printf("lbm-bench: %d^3 cells, %d timed steps per case, D3Q19 double precision, TRT\n", n, steps);

  double bw[3] = {0, 0, 0}, fluid[3] = {0, 0, 0}, psm[3] = {0, 0, 0}, mapSec[3] = {0, 0, 0};
  double bytesPerCell = 0, porosity = 0, diameter = 0, eps = 0;
  std::size_t spheres = 0, overflow = 0;
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    bw[t] = bench::triadBandwidth(triadN, 5);
    SolverParams p;
    p.nx = p.ny = p.nz = n;
    p.tau = 0.8;
    {
      LbmSolver s(p);
      s.initialiseEquilibrium(1.0, Vec3(0.01, 0.005, 0));
      fluid[t] = mlups(s, steps);
      bytesPerCell = s.bytesPerCell();
    }
    {
      LbmSolver s(p);
      const Bed bed = fccBed(n, 8.0);
      spheres = bed.radius.size();
      porosity = 1 - bed.solid;
      diameter = bed.diameter;
      s.initialiseEquilibrium(1.0, Vec3(0, 0, 0.001));
      s.setParticles(bed.radius.size(), bed.pos.data(), bed.vel.data(), nullptr, bed.radius.data()); // allocates
      const double t0 = seconds(); // steady-state cost of one re-mapping (done every coupled step)
      s.setParticles(bed.radius.size(), bed.pos.data(), bed.vel.data(), nullptr, bed.radius.data());
      mapSec[t] = seconds() - t0;
      overflow = s.overflowCells();
      eps = 0;
      for (Real e : s.solidFraction()) eps += std::min(e, 1.0);
      eps /= double(s.grid().cells());
      psm[t] = mlups(s, steps);
    }
    const double roof = bw[t] / 304.0 / 1e6;
    std::printf("threads %d: triad %.1f GB/s -> roofline %.1f MLUPS | fluid %.1f MLUPS (%.0f%%) | PSM bed %.1f MLUPS "
                "(%.0f%%), sphere mapping %.3f s\n",
                t, bw[t] / 1e9, roof, fluid[t], 100 * fluid[t] / roof, psm[t], 100 * psm[t] / roof, mapSec[t]);
  }
  std::printf("bed: %zu spheres, d = %.2f cells, porosity %.3f (mapped %.3f), %zu cells with > %d solids; "
              "memory %.0f bytes per cell\n",
              spheres, diameter, porosity, 1 - eps, overflow, kMaxOverlap, bytesPerCell);
  std::printf("mlups_fluid_1t=%.1f mlups_fluid_2t=%.1f mlups_psm_2t=%.1f roofline_mlups_2t=%.1f bytes_per_cell=%.0f\n",
              fluid[1], fluid[2], psm[2], bw[2] / 304.0 / 1e6, bytesPerCell);
  return 0;
}
