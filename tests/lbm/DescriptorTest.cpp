// SPDX-License-Identifier: MIT
// D3Q19 descriptor, equilibrium moments and the collision increment's conservation laws.
// References: the lattice moment identities (Kruger et al. 2017, Eqs. 3.60-3.64); tolerances are
// round-off (1e-15 relative for sums of 19 O(1) terms).
#include <gtest/gtest.h>

#include "lbm/Collision.hpp"
#include "lbm/Equilibrium.hpp"

namespace lbm {
namespace {

using namespace d3q19;

TEST(D3Q19, OrderRestFacesEdgesWithAdjacentOpposites) {
  EXPECT_EQ(c[0][0] * c[0][0] + c[0][1] * c[0][1] + c[0][2] * c[0][2], 0);
  for (int i = 1; i <= 6; ++i) EXPECT_EQ(std::abs(c[i][0]) + std::abs(c[i][1]) + std::abs(c[i][2]), 1);
  for (int i = 7; i < Q; ++i) EXPECT_EQ(std::abs(c[i][0]) + std::abs(c[i][1]) + std::abs(c[i][2]), 2);
  for (int i = 1; i < Q; i += 2) EXPECT_EQ(opp(i), i + 1);
  // all 19 velocities distinct
  for (int i = 0; i < Q; ++i)
    for (int j = i + 1; j < Q; ++j)
      EXPECT_FALSE(c[i][0] == c[j][0] && c[i][1] == c[j][1] && c[i][2] == c[j][2]);
}

TEST(D3Q19, FourthMomentIsIsotropic) {
  // sum w c_a c_b c_c c_d = cs^4 (d_ab d_cd + d_ac d_bd + d_ad d_bc), needed for Navier-Stokes.
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int g = 0; g < 3; ++g)
        for (int d = 0; d < 3; ++d) {
          Real s = 0;
          for (int i = 0; i < Q; ++i) s += w[i] * c[i][a] * c[i][b] * c[i][g] * c[i][d];
          const Real ref = cs2 * cs2 * ((a == b) * (g == d) + (a == g) * (b == d) + (a == d) * (b == g));
          EXPECT_NEAR(s, ref, 1e-15);
        }
}

TEST(Equilibrium, MomentsAreRhoRhoUAndMomentumFlux) {
  const Real rho = 1.03, u[3] = {0.02, -0.015, 0.031};
  Pops feq;
  equilibria(rho, u[0], u[1], u[2], feq);
  Real r, jx, jy, jz;
  moments(feq, r, jx, jy, jz);
  EXPECT_NEAR(r, rho, 1e-15);
  EXPECT_NEAR(jx, rho * u[0], 1e-16);
  EXPECT_NEAR(jy, rho * u[1], 1e-16);
  EXPECT_NEAR(jz, rho * u[2], 1e-16);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) { // Pi_ab = rho cs^2 delta_ab + rho u_a u_b
      Real pi = 0;
      for (int i = 0; i < Q; ++i) pi += feq[i] * c[i][a] * c[i][b];
      EXPECT_NEAR(pi, rho * cs2 * (a == b) + rho * u[a] * u[b], 1e-15);
    }
}

TEST(Collision, ConservesMassAndAddsBodyForceMomentum) {
  // Mass is conserved exactly and momentum changes by F (Guo et al. 2002), for BGK and TRT.
  Pops f;
  equilibria(1.01, 0.03, -0.01, 0.02, f);
  for (int i = 0; i < Q; ++i) f[i] *= 1 + 0.01 * std::sin(1.7 * i); // off equilibrium
  const Real F[3] = {1e-4, -2e-4, 3e-5};
  for (CollisionModel m : {CollisionModel::BGK, CollisionModel::TRT}) {
    const Relaxation rel = Relaxation::make(m, 0.7, 3.0 / 16);
    Real rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const Real ux = (jx + F[0] / 2) / rho, uy = (jy + F[1] / 2) / rho, uz = (jz + F[2] / 2) / rho;
    Pops d;
    collisionIncrement(rel, f, rho, ux, uy, uz, F[0], F[1], F[2], d);
    Real dr, dx, dy, dz;
    moments(d, dr, dx, dy, dz);
    EXPECT_NEAR(dr, 0, 1e-16);
    EXPECT_NEAR(dx, F[0], 1e-16);
    EXPECT_NEAR(dy, F[1], 1e-16);
    EXPECT_NEAR(dz, F[2], 1e-16);
  }
}

TEST(Collision, UnforcedIncrementIsTheForcedOneAtZeroForce) {
  // collisionIncrement<false> compiles the Guo source out; with F = 0 the forced one adds exact zeros.
  // Reference: the forced increment. Tolerance 1e-15 of the largest increment: round-off only (the
  // compiler may fuse a product with a different addend into one FMA when the zero term is absent,
  // measured differences 1 ulp).
  Pops f;
  equilibria(0.99, -0.02, 0.04, 0.01, f);
  for (int i = 0; i < Q; ++i) f[i] *= 1 + 0.02 * std::cos(0.9 * i);
  for (CollisionModel m : {CollisionModel::BGK, CollisionModel::TRT}) {
    const Relaxation rel = Relaxation::make(m, 0.56, 3.0 / 16);
    Real rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    Pops forced, unforced;
    collisionIncrement(rel, f, rho, jx / rho, jy / rho, jz / rho, 0.0, 0.0, 0.0, forced);
    collisionIncrement<false>(rel, f, rho, jx / rho, jy / rho, jz / rho, 0.0, 0.0, 0.0, unforced);
    Real scale = 0;
    for (int i = 0; i < Q; ++i) scale = std::max(scale, std::abs(forced[i]));
    for (int i = 0; i < Q; ++i) EXPECT_NEAR(forced[i], unforced[i], 1e-15 * scale) << i;
  }
}

TEST(Collision, TrtRatesFollowMagicParameter) {
  // Lambda = (1/w+ - 1/2)(1/w- - 1/2) (Ginzburg et al. 2008); BGK has w- = w+.
  const Relaxation trt = Relaxation::make(CollisionModel::TRT, 0.56, 3.0 / 16);
  EXPECT_NEAR((1 / trt.omegaPlus - 0.5) * (1 / trt.omegaMinus - 0.5), 3.0 / 16, 1e-14);
  const Relaxation bgk = Relaxation::make(CollisionModel::BGK, 0.56, 3.0 / 16);
  EXPECT_DOUBLE_EQ(bgk.omegaMinus, bgk.omegaPlus);
}

} // namespace
} // namespace lbm
