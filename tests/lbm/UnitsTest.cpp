// SPDX-License-Identifier: MIT
// Units: the relations of docs/design.md, "Units and the converter": dt = (tau - 1/2) dx^2 / (3 nu),
// force factor rho_f dx^4 / dt^2, torque rho_f dx^5 / dt^2, pressure rho_f dx^2 / dt^2. Tolerances: round-off of a few operations.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lbm/LbmSolver.hpp"
#include "lbm/Units.hpp"

namespace lbm {
namespace {

TEST(Units, TimeStepOfWaterAtTau056AndDx016mm) {
  // tau = 0.56, dx = 0.16 mm, water nu = 1e-6 m^2/s -> dt = 5.1e-4 s.
  const Units u = Units::fromViscosity(0.16e-3, 1e-6, 0.56, 1000);
  EXPECT_NEAR(u.dt(), 0.06 * 0.16e-3 * 0.16e-3 / 3e-6, 1e-18);
  EXPECT_NEAR(u.dt(), 5.12e-4, 1e-6);
  EXPECT_NEAR(u.tauFromViscosity(1e-6), 0.56, 1e-13);
  EXPECT_NEAR(u.viscosityFromTau(0.56), 1e-6, 1e-19);
}

TEST(Units, ConversionsRoundTripWithDimensionalFactors) {
  const Real dx = 2e-4, dt = 3e-4, rho = 998;
  const Units u(dx, dt, rho);
  EXPECT_DOUBLE_EQ(u.forceToSI(1.0), rho * dx * dx * dx * dx / (dt * dt)); // 4 ulp
  EXPECT_DOUBLE_EQ(u.torqueToSI(1.0), rho * std::pow(dx, 5) / (dt * dt));
  EXPECT_DOUBLE_EQ(u.pressureToSI(1.0), rho * dx * dx / (dt * dt));
  EXPECT_DOUBLE_EQ(u.velocityToSI(1.0), dx / dt);
  for (Real q : {1e-3, 0.37, 12.0}) {
    EXPECT_NEAR(u.forceToLattice(u.forceToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.torqueToLattice(u.torqueToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.pressureToLattice(u.pressureToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.velocityToLattice(u.velocityToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.lengthToLattice(u.lengthToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.accelerationToLattice(u.accelerationToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.forceDensityToLattice(u.forceDensityToSI(q)), q, 1e-14 * q);
    EXPECT_NEAR(u.viscosityToLattice(u.viscosityToSI(q)), q, 1e-14 * q);
  }
  // gravity on water as a Guo force density: rho_f g [N/m^3] -> lattice = g in lattice acceleration
  EXPECT_NEAR(u.forceDensityToLattice(rho * 9.81), u.accelerationToLattice(9.81), 1e-15);
  EXPECT_NEAR(Units::mach(1 / std::sqrt(3.0)), 1.0, 1e-15);
}

TEST(Units, TauAtOrBelowHalfIsRefused) {
  EXPECT_THROW(Units::dtFromTau(0.5, 1e-6, 1e-4), std::invalid_argument);
  EXPECT_THROW(Units::fromViscosity(1e-4, 1e-6, 0.49, 1000), std::invalid_argument);
  const Units u(1e-4, 1e-3, 1000);
  EXPECT_THROW(u.tauFromViscosity(0.0), std::invalid_argument);
  EXPECT_THROW(Units(0, 1, 1), std::invalid_argument);
  SolverParams p;
  p.nx = p.ny = p.nz = 4;
  p.tau = 0.5;
  EXPECT_THROW(LbmSolver{p}, std::invalid_argument);
  p.tau = 0.5000001;
  EXPECT_NO_THROW(LbmSolver{p});
}

} // namespace
} // namespace lbm
