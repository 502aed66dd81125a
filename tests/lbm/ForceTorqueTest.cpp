// SPDX-License-Identifier: MIT
// Signs of the PSM force and torque (docs/design.md, "Lattice Boltzmann with partially saturated cells": a fixed sphere in a stream feels drag along it), the torque switch, and the
// momentum balance of a fixed sphere. References are qualitative signs and exact balances.
#include <gtest/gtest.h>

#include "TestUtil.hpp"

namespace lbm {
namespace {

SolverParams periodicBox(int n) {
  SolverParams p;
  p.nx = p.ny = p.nz = n;
  p.tau = 0.8;
  return p;
}

TEST(ForceTorque, FixedSphereInUniformStreamIsDraggedDownstream) {
  // Stream along +x (and then -y): the force points with the stream; the cross components vanish by
  // symmetry (< 1e-3 of the drag) and a non-rotating centred sphere feels no torque (< 1e-3 F r).
  LbmSolver s(periodicBox(16));
  s.initialiseEquilibrium(1.0, Vec3(0.02, 0, 0));
  const Real pos[3] = {8, 8, 8}, vel[3] = {}, r[1] = {3.0};
  s.setParticles(1, pos, vel, nullptr, r);
  s.run(20);
  const std::vector<Real>& F = s.particleForces();
  EXPECT_GT(F[0], 0);
  EXPECT_LT(std::abs(F[1]), 1e-3 * F[0]);
  EXPECT_LT(std::abs(F[2]), 1e-3 * F[0]);
  for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(s.particleTorques()[a]), 1e-3 * F[0] * r[0]);

  LbmSolver t(periodicBox(16));
  t.initialiseEquilibrium(1.0, Vec3(0, -0.02, 0));
  t.setParticles(1, pos, vel, nullptr, r);
  t.run(20);
  EXPECT_LT(t.particleForces()[1], 0);
}

TEST(ForceTorque, SpinningSphereInStillFluidFeelsResistingTorque) {
  // Omega along +z: the torque is along -z; a spin about x gives a torque along -x. No net force
  // (< 1e-3 of T / r): the sphere is centred on a cell corner, so the mapping is symmetric.
  for (int axis : {2, 0}) {
    LbmSolver s(periodicBox(16));
    const Real pos[3] = {8, 8, 8}, vel[3] = {}, r[1] = {3.5};
    Real w[3] = {0, 0, 0};
    w[axis] = 0.005;
    s.setParticles(1, pos, vel, w, r);
    s.run(20);
    const std::vector<Real>& T = s.particleTorques();
    EXPECT_LT(T[axis], 0);
    for (int a = 0; a < 3; ++a) {
      if (a != axis) {
        EXPECT_LT(std::abs(T[a]), 1e-6 * std::abs(T[axis]));
      }
      EXPECT_LT(std::abs(s.particleForces()[a]), 1e-3 * std::abs(T[axis]) / r[0]);
    }
  }
}

TEST(ForceTorque, PeriodicShiftInvarianceAcrossKernelPaths) {
  // A moving, spinning sphere straddling the periodic x face (its cells at x = 0 and nx - 1 take the
  // scalar boundary-aware path) against the same sphere shifted by whole cells to the box interior (the
  // vectorised PSM row path). Reference: translation invariance; tolerance 1e-12 relative (round-off
  // of the two code paths' different operation order).
  const Real vel[3] = {0.01, -0.003, 0.002}, w[3] = {0.001, 0.002, -0.003}, r[1] = {3.6};
  Vec3 F[2], T[2];
  for (int c = 0; c < 2; ++c) {
    LbmSolver s(periodicBox(16));
    s.initialiseEquilibrium(1.0, Vec3(0.01, 0.0, 0.005));
    const Real pos[3] = {c == 0 ? 0.4 : 8.4, 7.7, 8.2};
    s.setParticles(1, pos, vel, w, r);
    s.run(15);
    F[c] = Vec3(s.particleForces()[0], s.particleForces()[1], s.particleForces()[2]);
    T[c] = Vec3(s.particleTorques()[0], s.particleTorques()[1], s.particleTorques()[2]);
  }
  EXPECT_LT((F[0] - F[1]).norm(), 1e-12 * F[1].norm());
  EXPECT_LT((T[0] - T[1]).norm(), 1e-12 * T[1].norm());
}

TEST(ForceTorque, TorqueSwitchSkipsOnlyTheTorque) {
  SolverParams p = periodicBox(12);
  p.computeTorque = false;
  LbmSolver off(p), on(periodicBox(12));
  const Real pos[3] = {6.3, 5.9, 6.2}, vel[3] = {0.01, 0, 0}, w[3] = {0, 0.004, 0}, r[1] = {2.8};
  off.setParticles(1, pos, vel, w, r);
  on.setParticles(1, pos, vel, w, r);
  off.run(10);
  on.run(10);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(off.particleTorques()[a], 0.0);
    EXPECT_EQ(off.particleForces()[a], on.particleForces()[a]); // force is bit-identical
  }
  EXPECT_NE(on.particleTorques()[1], 0.0);
}

TEST(ForceTorque, BodyForceMomentumBalanceOnFixedSphere) {
  // Periodic box driven by a body force F on the fluid weighted by 1 - B: at steady state the sphere
  // takes all of it, F_sphere = F sum_n (1 - B_n). Reference: exact momentum balance; tolerance 1e-4
  // relative (steady-state residual after the run).
  SolverParams p = periodicBox(12);
  p.collision = CollisionModel::TRT;
  p.tau = 1.0;
  p.bodyForce[2] = 1e-6;
  LbmSolver s(p);
  const Real pos[3] = {6, 6, 6}, vel[3] = {}, r[1] = {3.0};
  s.setParticles(1, pos, vel, nullptr, r);
  test::runToSteadyState(s, 100, 20000, 1e-7);
  Real fluid = 0;
  const std::vector<Real> eps = s.solidFraction();
  for (Real e : eps) fluid += 1 - psmWeight(p.weighting, std::min(e, 1.0), p.tau);
  EXPECT_NEAR(s.particleForces()[2] / (p.bodyForce[2] * fluid), 1.0, 1e-4);
}

} // namespace
} // namespace lbm
