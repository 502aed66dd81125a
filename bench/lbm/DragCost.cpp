// SPDX-License-Identifier: MIT
// lbm-bench-drag: the cost of the corrected drag (docs/drag.md) in a coupled step, against the column's
// default mapping in the same run. A coupled LBM step is one re-mapping of grains that have all moved (the
// coupler hands new positions every step; every moved sphere is re-sampled) followed by one PSM step.
// The bed is a random packing of the column's sand (studies/drag/packings/, triply periodic), repeated
// twice per axis, at the column's 5 cells per d_min, BGK tau 0.56, Noble-Torczynski operator:
//   baseline   Noble-Torczynski weights B(eps, tau), each sphere mapped with its own radius;
//   corrected  GapSolid weights and the calibrated hydrodynamic radius (lbm::calibratedRadius).
// The two settings alternate in blocks (baseline, corrected, baseline, ...), so that a change of the
// machine's load during the run affects both; the ratio is the median of the per-round ratios.
// Usage: lbm-bench-drag PACKING_FILE [rounds (default 7)] [steps per block (default 40)]
// Last line (machine-readable): step_baseline_ms= step_corrected_ms= ratio_median= ratio_min= ratio_max=
// cpu_ratio_median= cpu_ratio_min= cpu_ratio_max=
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "lbm/HydrodynamicRadius.hpp"
#include "lbm/LbmSolver.hpp"
#include "lbm/cases/DragCases.hpp"
#include "lbm/cases/ValidationCases.hpp"

using namespace lbm;

namespace {

//! CPU time of the process [s]: on a loaded machine a single-thread run's CPU time per step is not inflated
//! by the time slices other processes take, as its wall time is.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Bed {
  int n = 0;                      // cells per side
  std::vector<Real> pos, radius;  // cells
  Real dMin = 0;
};

//! The packing scaled to cellsPerDmin and repeated m times per axis (a periodic packing tiles exactly).
Bed tiledBed(const cases::Packing& pk, Real cellsPerDmin, int m) {
  Bed b;
  const int n1 = int(std::lround(pk.box[0] * cellsPerDmin / pk.dMin()));
  const Real scale = n1 / pk.box[0];
  b.n = m * n1;
  b.dMin = pk.dMin() * scale;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        for (std::size_t s = 0; s < pk.radius.size(); ++s) {
          const int t[3] = {i, j, k};
          for (int q = 0; q < 3; ++q) b.pos.push_back(pk.centre[3 * s + q] * scale + t[q] * n1);
          b.radius.push_back(pk.radius[s] * scale);
        }
  return b;
}

struct Setting {
  const char* name;
  PsmWeighting weighting;
  HydrodynamicRadius radius;
};

//! One solver per setting, kept for the whole run (the coupler keeps its solver too).
struct Case {
  Setting set;
  std::unique_ptr<LbmSolver> solver;
  std::vector<Real> pos;
  std::size_t solidCells = 0;
  std::vector<double> msPerStep, cpuMsPerStep;
};

SolverParams paramsFor(const Bed& bed, const Setting& s) {
  SolverParams p;
  p.nx = p.ny = p.nz = bed.n;
  p.collision = CollisionModel::BGK;
  p.tau = 0.56;
  p.solidOperator = SolidOperator::NobleTorczynski;
  p.weighting = s.weighting;
  p.radiusShift = s.radius.shift;
  p.radiusShiftOverD = s.radius.shiftOverD;
  p.bodyForce[2] = 1e-6; // a slow seepage (Re << 1); the cost does not depend on its size
  return p;
}

//! steps coupled steps: every sphere moved by a small random displacement (a few 1e-3 cells, the order of
//! a grain's motion in one LBM step near the onset), re-mapped, one PSM step.
void coupledBlock(Case& c, const Bed& bed, std::mt19937& rng, int steps) {
  std::uniform_real_distribution<Real> jiggle(-2e-3, 2e-3);
  const std::size_t np = bed.radius.size();
  const std::vector<Real> vel(3 * np, 0.0);
  const double t0 = cases::wallSeconds(), c0 = cpuSeconds();
  for (int s = 0; s < steps; ++s) {
    for (std::size_t k = 0; k < c.pos.size(); ++k) c.pos[k] = bed.pos[k] + jiggle(rng);
    c.solver->setParticles(np, c.pos.data(), vel.data(), nullptr, bed.radius.data());
    c.solver->step();
  }
  c.msPerStep.push_back(1e3 * (cases::wallSeconds() - t0) / steps);
  c.cpuMsPerStep.push_back(1e3 * (cpuSeconds() - c0) / steps);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: lbm-bench-drag PACKING_FILE [ROUNDS (>= 1, default 7)] [STEPS (>= 1, default 40)]\n");
    return 2;
  }
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 40;
  if (rounds < 1 || steps < 1) {
    std::fprintf(stderr, "lbm-bench-drag: ROUNDS = %s and STEPS = %s must be integers >= 1\n", argc > 2 ? argv[2] : "7",
                 argc > 3 ? argv[3] : "40");
    return 2;
  }
  try {
    const cases::Packing pk = cases::readPacking(argv[1]);
    const Bed bed = tiledBed(pk, 5.0, 2);
    const auto calibrated = calibratedRadius(CollisionModel::BGK, 0.56, SolidOperator::NobleTorczynski,
                                             PsmWeighting::GapSolid);
    if (!calibrated) {
      std::fprintf(stderr, "lbm-bench-drag: no calibrated radius for BGK tau 0.56, Noble-Torczynski, GapSolid\n");
      return 1;
    }
    const Setting settings[2] = {{"baseline (NT weights, radius r)", PsmWeighting::TauDependent, {}},
                                 {"corrected (GapSolid, calibrated radius)", PsmWeighting::GapSolid, *calibrated}};
    std::vector<Case> cs;
    const std::size_t np = bed.radius.size();
    const std::vector<Real> vel(3 * np, 0.0);
    for (const Setting& s : settings) {
      cs.push_back(Case{s, std::make_unique<LbmSolver>(paramsFor(bed, s)), bed.pos, 0, {}, {}});
      Case& c = cs.back();
      c.solver->initialiseEquilibrium(1.0, Vec3(0, 0, 0));
      c.solver->setParticles(np, c.pos.data(), vel.data(), nullptr, bed.radius.data());
      for (Real e : c.solver->solidFraction()) c.solidCells += e > 0;
      c.solver->run(steps); // warm-up: first touch of every array, flow under way
    }
    std::printf("lbm-bench-drag: %s x 8 = %zu spheres, %d^3 cells, d_min %.2f cells, BGK tau 0.56, Eq. 28; "
                "%d rounds of %d coupled steps per setting\n",
                pk.source.c_str(), np, bed.n, bed.dMin, rounds, steps);
    std::mt19937 rng(7);
    std::vector<double> ratio, cpuRatio;
    for (int r = 0; r < rounds; ++r) {
      for (Case& c : cs) coupledBlock(c, bed, rng, steps);
      ratio.push_back(cs[1].msPerStep.back() / cs[0].msPerStep.back());
      cpuRatio.push_back(cs[1].cpuMsPerStep.back() / cs[0].cpuMsPerStep.back());
    }
    for (const Case& c : cs)
      std::printf("  %-40s %8.3f ms wall, %8.3f ms CPU per coupled step (medians of %d blocks), %zu cells with "
                  "solid\n", c.set.name, median(c.msPerStep), median(c.cpuMsPerStep), rounds, c.solidCells);
    const auto [lo, hi] = std::minmax_element(ratio.begin(), ratio.end());
    const auto [clo, chi] = std::minmax_element(cpuRatio.begin(), cpuRatio.end());
    std::printf("corrected / baseline: wall time median %.3f (rounds %.3f .. %.3f), CPU time median %.3f (rounds "
                "%.3f .. %.3f; the measure on a loaded machine when run on one thread)\n",
                median(ratio), *lo, *hi, median(cpuRatio), *clo, *chi);
    std::printf("step_baseline_ms=%.4f step_corrected_ms=%.4f ratio_median=%.4f ratio_min=%.4f ratio_max=%.4f "
                "cpu_ratio_median=%.4f cpu_ratio_min=%.4f cpu_ratio_max=%.4f\n",
                median(cs[0].msPerStep), median(cs[1].msPerStep), median(ratio), *lo, *hi, median(cpuRatio), *clo,
                *chi);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lbm-bench-drag: %s\n", e.what());
    return 1;
  }
  return 0;
}
