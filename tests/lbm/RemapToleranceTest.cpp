// SPDX-License-Identifier: MIT
// Force error of the incremental sphere mapping (SolverParams::remapTolerance > 0): a sphere that keeps
// its cells until its centre is more than tol cells from where they were sampled. Reference: the same
// sphere re-mapped at every step (tolerance 0), moving at U = 0.01 cells/step through fluid at rest
// (TRT tau 0.7, r = 4, periodic 24^3, the set-up of FrameInvarianceTest), forces of steps 50..299.
// Bounds at the assertions; lbm/README.md quotes the printed figures.
#include <gtest/gtest.h>

#include <cstdio>

#include "lbm/LbmSolver.hpp"

namespace lbm {
namespace {

//! Force history of a sphere (r = 4) moving at U along x through a periodic 24^3 box of fluid at rest
//! (TRT tau 0.7), re-mapped with the given tolerance; steps 50..299 (after the impulsive start).
std::vector<Vec3> movingSphereForces(Real U, Real tolerance, std::size_t& resampled) {
  SolverParams p;
  p.nx = p.ny = p.nz = 24;
  p.tau = 0.7;
  p.remapTolerance = tolerance;
  LbmSolver s(p);
  const Real r[1] = {4.0}, vel[3] = {U, 0, 0};
  std::vector<Vec3> F;
  resampled = 0;
  for (int k = 0; k < 300; ++k) {
    const Real pos[3] = {10.3 + U * k, 12.1, 11.8};
    s.setParticles(1, pos, vel, nullptr, r);
    resampled += s.resampledParticles();
    s.step();
    if (k >= 50) F.emplace_back(s.particleForces()[0], s.particleForces()[1], s.particleForces()[2]);
  }
  return F;
}

TEST(RemapTolerance, ForceErrorIsBoundedByTheTolerance) {
  const Real U = 0.01;
  std::size_t n0 = 0;
  const std::vector<Vec3> ref = movingSphereForces(U, 0.0, n0);
  Vec3 mean0 = Vec3::Zero();
  for (const Vec3& f : ref) mean0 += f / ref.size();
  for (Real tol : {0.01, 0.02, 0.05, 0.1}) {
    std::size_t n = 0;
    const std::vector<Vec3> F = movingSphereForces(U, tol, n);
    Vec3 mean = Vec3::Zero();
    Real worst = 0;
    for (std::size_t k = 0; k < F.size(); ++k) {
      mean += F[k] / F.size();
      worst = std::max(worst, (F[k] - ref[k]).norm() / mean0.norm());
    }
    const Real meanErr = (mean - mean0).norm() / mean0.norm();
    std::printf("remap tolerance %.2f dx: %zu of 300 steps re-sampled, mean drag error %.2e, worst step %.2e "
                "(of the mean drag %.4e)\n", tol, n, meanErr, worst, mean0[0]);
    RecordProperty("worst_step_error_tol" + std::to_string(tol), std::to_string(worst));
    // Bounds (measured 2026-12: worst/tol = 0.05-0.07, mean/tol = 1.7e-4-2.6e-4): a sphere whose cells lag
    // its centre by up to tol cells feels at most 0.1 tol of its drag in error at any step, and its mean
    // drag changes by less than 1e-3 tol (at tol = 0.05: 5e-5, below the 5.6e-4 by which a moving sphere
    // already differs from a fixed one in a stream, FrameInvarianceTest, and the 4.5e-4 volume error of
    // the mapping, SolidFractionTest).
    EXPECT_LT(worst, 0.1 * tol) << "tolerance " << tol;
    EXPECT_LT(meanErr, 1e-3 * tol) << "tolerance " << tol;
    // It re-samples about once per tol / U steps (plus round-off ties), never more often than every step.
    EXPECT_LE(n, std::size_t(300 * U / tol * 1.1 + 2)) << "tolerance " << tol;
  }
  EXPECT_EQ(n0, 300u); // tolerance 0: a moving sphere is re-sampled at every step
}

} // namespace
} // namespace lbm
