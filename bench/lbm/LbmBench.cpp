// SPDX-License-Identifier: MIT
// lbm-bench: throughput of the D3Q19 sweep in MLUPS (million lattice-cell updates per second) for
//   (1) a periodic pure-fluid box (TRT, vectorised fast path), and
//   (2) a packed bed of spheres with PSM on (FCC lattice of jittered spheres, porosity ~0.4, d = 8 cells),
// with 1 and 2 threads, against the roofline MLUPS_max = B / (bytes the sweep moves per cell), B the
// STREAM-like non-temporal triad bandwidth measured in the same run with the same thread count.
// Also the cost of re-mapping the bed: unmoved (the incremental mapping keeps every sphere's cells) and
// with every sphere moved (all re-sampled), next to one PSM step.
// Usage: lbm-bench [n (default 200)] [steps (default 20)]. Run it on an idle machine: a build or another
// run on the same cores lowers every number here (studies/performance/lbm_throughput.sh checks the load first).
//        lbm-bench --sweep fluid|psm [n (48)] [steps (4)]: only that case's sweeps on the current threads,
//        no triad and no timing, for instruction counts that do not depend on the machine's load:
//        OMP_NUM_THREADS=1 valgrind --tool=callgrind --toggle-collect='lbm::detail::streamCollide*'
//          build/bin/lbm-bench --sweep fluid 48 4   -> Ir / (48^3 x 5) = instructions per cell update
//        (valgrind 3.19 runs no AVX-512: count a build configured with -DFLUIDISE_NATIVE=OFF
//        -DCMAKE_CXX_FLAGS="-march=native -mno-avx512f", or read the AVX-512 loop with objdump/llvm-mca).
// Last line (machine-readable): mlups_fluid_1t= mlups_fluid_2t= mlups_psm_2t= roofline_mlups_2t=
// bytes_per_cell= remap_static_ms= step_psm_ms= remap_moving_ms=
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <omp.h>
#include <random>
#include <string>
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

//! Seconds per step of `steps` sweeps after one warm-up step.
double secondsPerStep(LbmSolver& s, int steps) {
  s.step();
  const double t0 = seconds();
  s.run(steps);
  return (seconds() - t0) / steps;
}

//! Memory traffic of one sweep per cell (the roofline's bytes): 19 populations read and 19 written with
//! streaming stores (no read for ownership), 2 x 19 x 8 = 304 B, plus the PSM slots the sweep reads: the
//! slot count of every cell in a row holding solid (1 B) and B + particle id of every used slot (12 B).
double sweepBytesPerCell(const LbmSolver& s) {
  const PsmSlots& psm = s.psmSlots();
  const Grid& g = s.grid();
  double slotBytes = 0;
  for (std::size_t r = 0; r < psm.rowSolid.size(); ++r)
    if (psm.rowSolid[r]) slotBytes += g.nx;
  for (std::uint8_t k : psm.nOverlap) slotBytes += 12.0 * std::min<int>(k, kMaxOverlap);
  return 2.0 * d3q19::Q * sizeof(Real) + slotBytes / double(g.cells());
}

struct CaseLine {
  double mlups = 0, bytes = 0, roof = 0;
};

void printCase(const char* name, int threads, const CaseLine& c) {
  std::printf("  %-22s %dt: %7.1f MLUPS | %5.0f B/cell | roofline %6.1f MLUPS | %4.0f %% of roofline\n", name,
              threads, c.mlups, c.bytes, c.roof, 100 * c.mlups / c.roof);
}


//! The --sweep mode: steps + 1 sweeps of one case, nothing else.
int sweepOnly(const std::string& which, int n, int steps) {
  SolverParams p;
  p.nx = p.ny = p.nz = n;
  p.tau = 0.8;
  LbmSolver s(p);
  if (which == "psm") {
    const Bed bed = fccBed(n, 8.0);
    s.initialiseEquilibrium(1.0, Vec3(0, 0, 0.001));
    s.setParticles(bed.radius.size(), bed.pos.data(), bed.vel.data(), nullptr, bed.radius.data());
  } else if (which == "fluid") {
    s.initialiseEquilibrium(1.0, Vec3(0.01, 0.005, 0));
  } else {
    std::fprintf(stderr, "lbm-bench --sweep: case must be fluid or psm\n");
    return 2;
  }
  s.run(steps + 1);
  // FNV-1a over the bytes of the populations and forces: equal checksums = bit-identical results (to
  // check that a kernel change altered no arithmetic).
  std::uint64_t h = 1469598103934665603ull;
  auto hash = [&h](const void* data, std::size_t bytes) {
    const unsigned char* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  hash(s.populations().data(), s.populations().size() * sizeof(Real));
  hash(s.particleForces().data(), s.particleForces().size() * sizeof(Real));
  hash(s.particleTorques().data(), s.particleTorques().size() * sizeof(Real));
  std::printf("%s: %d^3 cells, %d sweeps, max |u| %.6e, checksum %016llx\n", which.c_str(), n, steps + 1,
              s.maxVelocity(), static_cast<unsigned long long>(h));
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--sweep")
    return sweepOnly(argv[2], argc > 3 ? std::atoi(argv[3]) : 48, argc > 4 ? std::atoi(argv[4]) : 4);
  const int n = argc > 1 ? std::atoi(argv[1]) : 200;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 20;
  if (n < 8 || steps < 1) {
    std::fprintf(stderr, "usage: lbm-bench [N (cells per side, >= 8; default 200)] [STEPS (>= 1; default 20)]\n"
                         "       lbm-bench --sweep fluid|psm [N] [STEPS]\n"
                         "lbm-bench: got N = %s, STEPS = %s\n", argc > 1 ? argv[1] : "200", argc > 2 ? argv[2] : "20");
    return 2;
  }
  const std::size_t triadN = (std::size_t(1) << 30) / 8 / 3 * 3 / 2; // 3 arrays, 1.5 GiB in total
  std::printf("lbm-bench: %d^3 cells, %d timed steps per case, D3Q19 double precision, TRT\n", n, steps);

  double bw[3] = {0, 0, 0};
  CaseLine fluid[3], psm[3];
  double remapStatic[3] = {0, 0, 0}, remapMoving[3] = {0, 0, 0}, stepPsm[3] = {0, 0, 0};
  double memoryPerCell = 0, porosity = 0, diameter = 0, eps = 0;
  std::size_t spheres = 0, overflow = 0;
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    bw[t] = bench::triadBandwidth(triadN, 10);
    SolverParams p;
    p.nx = p.ny = p.nz = n;
    p.tau = 0.8;
    {
      LbmSolver s(p);
      s.initialiseEquilibrium(1.0, Vec3(0.01, 0.005, 0));
      fluid[t].mlups = double(s.grid().cells()) / secondsPerStep(s, steps) / 1e6;
      fluid[t].bytes = sweepBytesPerCell(s);
      fluid[t].roof = bw[t] / fluid[t].bytes / 1e6;
      memoryPerCell = s.bytesPerCell();
    }
    {
      LbmSolver s(p);
      Bed bed = fccBed(n, 8.0);
      const std::size_t np = bed.radius.size();
      spheres = np;
      porosity = 1 - bed.solid;
      diameter = bed.diameter;
      s.initialiseEquilibrium(1.0, Vec3(0, 0, 0.001));
      s.setParticles(np, bed.pos.data(), bed.vel.data(), nullptr, bed.radius.data()); // allocates, samples all
      double t0 = seconds(); // a bed at rest (every coupled step hands the positions again)
      s.setParticles(np, bed.pos.data(), bed.vel.data(), nullptr, bed.radius.data());
      remapStatic[t] = seconds() - t0;
      for (std::size_t k = 0; k < np; ++k) bed.pos[3 * k + 2] += 0.1; // every sphere moved: all re-sampled
      t0 = seconds();
      s.setParticles(np, bed.pos.data(), bed.vel.data(), nullptr, bed.radius.data());
      remapMoving[t] = seconds() - t0;
      overflow = s.overflowCells();
      eps = 0;
      for (Real e : s.solidFraction()) eps += std::min(e, 1.0);
      eps /= double(s.grid().cells());
      stepPsm[t] = secondsPerStep(s, steps);
      psm[t].mlups = double(s.grid().cells()) / stepPsm[t] / 1e6;
      psm[t].bytes = sweepBytesPerCell(s);
      psm[t].roof = bw[t] / psm[t].bytes / 1e6;
    }
    std::printf("threads %d: non-temporal triad %.1f GB/s\n", t, bw[t] / 1e9);
    printCase("periodic fluid box", t, fluid[t]);
    printCase("PSM bed", t, psm[t]);
    std::printf("  re-mapping the bed: unmoved %.3f ms, all spheres moved %.1f ms; one PSM step %.1f ms "
                "(unmoved re-mapping = %.2f %% of a step)\n",
                1e3 * remapStatic[t], 1e3 * remapMoving[t], 1e3 * stepPsm[t], 100 * remapStatic[t] / stepPsm[t]);
  }
  std::printf("bed: %zu spheres, d = %.2f cells, porosity %.3f (mapped %.3f), %zu cells with > %d solids; "
              "memory %.0f bytes per cell\n",
              spheres, diameter, porosity, 1 - eps, overflow, kMaxOverlap, memoryPerCell);
  std::printf("mlups_fluid_1t=%.1f mlups_fluid_2t=%.1f mlups_psm_2t=%.1f roofline_mlups_2t=%.1f bytes_per_cell=%.0f "
              "remap_static_ms=%.3f step_psm_ms=%.1f remap_moving_ms=%.1f\n",
              fluid[1].mlups, fluid[2].mlups, psm[2].mlups, fluid[2].roof, fluid[2].bytes, 1e3 * remapStatic[2],
              1e3 * stepPsm[2], 1e3 * remapMoving[2]);
  return 0;
}
