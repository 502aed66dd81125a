// SPDX-License-Identifier: MIT
// SliceProfiles::throughput: the lattice's mass flux through each z slice (detail::sliceMassFlux).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "TestUtil.hpp"

namespace lbm {
namespace {

//! A body-force channel (walls on x, periodic y and z) with a porous middle: random fixed solid fractions
//! in layers 5-10 and, inside them, four resting spheres (PSM slots with particle ids).
LbmSolver porousChannel(SolidOperator op, CollisionModel model) {
  SolverParams p = test::channelParams(8, 16, 0.8, 1e-5);
  p.collision = model;
  p.solidOperator = op;
  LbmSolver s(p);
  const Grid& g = s.grid();
  std::vector<Real> eps(g.cells(), 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u01(0, 0.9);
  for (int z = 5; z < 11; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) eps[g.index(x, y, z)] = u01(rng);
  s.setFixedSolid(eps);
  const Real pos[12] = {2.5, 2.5, 7.0, 5.5, 5.5, 7.5, 2.5, 5.5, 9.0, 5.5, 2.5, 8.5};
  const Real zero[12] = {};
  const Real radius[4] = {1.6, 1.4, 1.5, 1.2};
  s.setParticles(4, pos, zero, zero, radius);
  return s;
}

//! Mass of the fluid in z slices [z0, z1) (lattice units).
Real sliceMass(LbmSolver& s, int z0, int z1) {
  const std::vector<Real>& rho = s.density();
  const Grid& g = s.grid();
  Real m = 0;
  for (std::size_t n = g.index(0, 0, z0), end = g.index(0, 0, z1); n < end; ++n) m += rho[n];
  return m;
}

TEST(Throughput, SteadyFlowCarriesTheSameMassThroughEverySlice) {
  // Reference: mass conservation. throughput[k] is exactly the mean of the mass crossing slice k's two
  // faces in a step, so in a steady flow it is the same in every slice, inside the porous layers as in the
  // free fluid. Measured after 6000 steps (u steady to < 1e-9 relative): spread 1e-12 for Eq. 29 and
  // Eq. 33, tolerance 1e-10 (round-off of 16 slice sums of 64 cells). The Noble-Torczynski operator (Eq.
  // 28) reaches a steady velocity but not a steady density: its porous layers gain mass at a constant
  // rate (here 2.3e-8 per step, 6e-11 of their mass), which the free fluid delivers, so its throughput
  // falls through the porous layers by ~6e-6 of itself. For it the test checks instead that the two agree:
  // the porous layers' mass gain per step against rho0 A (F_in - F_out), the face fluxes F_in at z = 5 and
  // F_out at z = 11 taken from the throughput of the free slices beside them (F_in = T_4 + (T_4 - T_3) / 2,
  // F_out = T_11 - (T_12 - T_11) / 2: exact when the face flux varies linearly along the free fluid, as a
  // uniform loss of mass there makes it). Tolerance 1e-4: the mass gain is measured over 1000 steps while
  // it changes by ~1e-6 per step (without the face correction the ratio is 0.900, the block's 6 of 16 slices).
  // The fluid-fraction-weighted superficialVelocity is not constant through the porous layers (0.42-0.56
  // of the throughput at its lowest here, checked < 0.95), which is what this quantity is for. In the free
  // fluid both agree to rho / rho0 (tolerance 1e-4: the density varies by ~1e-5 here).
  for (SolidOperator op : {SolidOperator::NobleTorczynski, SolidOperator::Superposition, SolidOperator::SolidEquilibrium})
    for (CollisionModel model : {CollisionModel::BGK, CollisionModel::TRT}) {
      LbmSolver s = porousChannel(op, model);
      s.run(6000);
      const Real m0 = sliceMass(s, 5, 11);
      const int window = 1000;
      s.run(window);
      const Real massGain = (sliceMass(s, 5, 11) - m0) / window;
      const SliceProfiles prof = s.sliceProfiles();
      ASSERT_EQ(prof.throughput.size(), prof.z.size());
      const Real q0 = prof.throughput[0];
      ASSERT_GT(q0, 0);
      Real spread = 0, weightedMin = q0;
      for (std::size_t k = 0; k < prof.z.size(); ++k) {
        spread = std::max(spread, std::abs(prof.throughput[k] - q0) / q0);
        weightedMin = std::min(weightedMin, prof.superficialVelocity[k]);
      }
      const std::vector<Real>& T = prof.throughput;
      const Real area = s.grid().nx * s.grid().ny;
      const Real fall = s.params().rho0 * area * ((T[4] + (T[4] - T[3]) / 2) - (T[11] - (T[12] - T[11]) / 2));
      std::printf("operator %d, model %d: throughput %.6e, spread %.2e, porous mass gain %.3e per step against "
                  "the throughput's fall %.3e, weighted min / throughput %.3f\n",
                  int(op), int(model), q0, spread, massGain, fall, weightedMin / q0);
      if (op == SolidOperator::NobleTorczynski) EXPECT_NEAR(fall / massGain, 1.0, 1e-4) << "model " << int(model);
      else EXPECT_LT(spread, 1e-10) << "operator " << int(op) << ", model " << int(model);
      EXPECT_LT(weightedMin, 0.95 * q0);
      for (int k : {0, 1, 14, 15}) EXPECT_NEAR(prof.superficialVelocity[k] / prof.throughput[k], 1.0, 1e-4) << "z = " << k;
    }
}

TEST(Throughput, EmptyChannelEqualsTheSuperficialVelocity) {
  // Without solid, in a steady flow, throughput = sum rho u_z / (rho0 A) and superficialVelocity =
  // sum u_z / A: equal to the density's deviation from rho0 (< 1e-4 here). (While the flow accelerates they
  // differ by the half step's force F / 2, which u includes and the streaming has not yet carried.)
  LbmSolver s(test::channelParams(6, 8, 0.8, 1e-5));
  test::runToSteadyState(s, 100, 20000, 1e-9);
  const SliceProfiles prof = s.sliceProfiles();
  for (std::size_t k = 0; k < prof.z.size(); ++k)
    EXPECT_NEAR(prof.throughput[k] / prof.superficialVelocity[k], 1.0, 1e-4) << "z = " << k;
}

} // namespace
} // namespace lbm
