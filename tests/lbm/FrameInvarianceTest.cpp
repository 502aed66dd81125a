// SPDX-License-Identifier: MIT
// Galilean (frame) invariance of the PSM force: a sphere moving at +U through still fluid feels minus
// the force of a fixed sphere in a uniform stream +U (the two flows are mirror images after a Galilean
// transformation), on the force averaged over steps 50-300 after the impulsive start; the moving sphere
// is re-mapped every step (it crosses 3 cells). Measured: 5.6e-4, of the order of the mapping's volume
// error (up to 4.5e-4, varying with the sphere's offset as it crosses cells; SolidFractionTest).
// The bound, 2e-3, is that error's scale (~4x the volume error, 3.6x the measured value); a sign or frame
// error gives an O(1) difference.
#include <gtest/gtest.h>

#include <cstdio>

#include "lbm/LbmSolver.hpp"

namespace lbm {
namespace {

Vec3 meanForce(bool moving, Real U) {
  SolverParams p;
  p.nx = p.ny = p.nz = 24;
  p.collision = CollisionModel::TRT;
  p.tau = 0.7;
  LbmSolver s(p);
  if (!moving) s.initialiseEquilibrium(1.0, Vec3(U, 0, 0));
  const Real r[1] = {4.0}, w[3] = {0, 0, 0};
  const Real vel[3] = {moving ? U : 0, 0, 0};
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int k = 0; k < 300; ++k) {
    const Real pos[3] = {10.3 + (moving ? U * k : 0), 12.1, 11.8};
    s.setParticles(1, pos, vel, w, r);
    s.step();
    if (k >= 50) {
      sum += Vec3(s.particleForces()[0], s.particleForces()[1], s.particleForces()[2]);
      ++n;
    }
  }
  return sum / n;
}

TEST(FrameInvariance, MovingSphereEqualsMinusFixedSphereInStream) {
  const Real U = 0.01;
  const Vec3 moving = meanForce(true, U), fixed = meanForce(false, U);
  const Real rel = (moving + fixed).norm() / fixed.norm();
  std::printf("frame invariance: F_moving = %.6e, F_fixed = %.6e, |sum| / |F_fixed| = %.3e\n", moving[0], fixed[0], rel);
  RecordProperty("relative_difference", std::to_string(rel));
  EXPECT_GT(fixed[0], 0);
  EXPECT_LT(moving[0], 0);
  EXPECT_LT(rel, 2e-3);  // the mapping error's scale: ~4x its volume error (4.5e-4), 3.6x the measured 5.6e-4
}

} // namespace
} // namespace lbm
