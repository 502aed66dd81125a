// SPDX-License-Identifier: MIT
// PSM limit eps = 1: a plug of fully solid cells stops the flow and carries the drive.
#include <gtest/gtest.h>

#include <cstdio>

#include "TestUtil.hpp"

namespace lbm {
namespace {

TEST(PsmPlug, SolidPlugStopsTheFlow) {
  // Body-force channel (walls on x, periodic y and z) with two layers of eps = 1 across the whole
  // section. Reference: no discharge. Measured (12x10x14, tau 0.7): the transient leak decays by ~e per
  // 600 steps, to 5e-12 of the open-channel discharge after 9000 steps for the Noble-Torczynski operator
  // and to round-off for Eq. 33; tolerance 1e-6 of the open discharge after 8000 steps on a 6x6x10 box.
  // The superposition operator (Eq. 29) is not impermeable at B = 1 (its (1 - omega) f_neq term passes
  // through): its steady leak is recorded, not asserted.
  for (SolidOperator op : {SolidOperator::NobleTorczynski, SolidOperator::SolidEquilibrium, SolidOperator::Superposition}) {
    SolverParams p = test::channelParams(6, 10, 0.7, 1e-5);
    p.solidOperator = op;
    LbmSolver open(p), plugged(p);
    std::vector<Real> eps(plugged.grid().cells(), 0.0);
    const Grid& g = plugged.grid();
    for (int z : {4, 5})
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x) eps[g.index(x, y, z)] = 1.0;
    plugged.setFixedSolid(eps);
    open.run(8000);
    plugged.run(8000);
    const Real qOpen = open.sliceProfiles().superficialVelocity[2];
    const SliceProfiles prof = plugged.sliceProfiles();
    EXPECT_EQ(prof.porosity[4], 0.0);
    const Real leak = std::abs(prof.superficialVelocity[2]) / qOpen;
    std::printf("plug leak (operator %d): %.3e of the open discharge\n", int(op), leak);
    if (op == SolidOperator::Superposition) {
      RecordProperty("superposition_leak", std::to_string(leak));
      continue;
    }
    for (int z = 0; z < g.nz; ++z) EXPECT_LT(std::abs(prof.superficialVelocity[z]), 1e-6 * qOpen) << "z = " << z;
  }
}

TEST(PsmPlug, PlugInPeriodicBoxCarriesTheWholeDrive) {
  // Fully periodic box with a plug: at rest the plug takes the whole body force F V_fluid (momentum
  // balance; tolerance 1e-6 relative, steady-state residual after 4000 steps).
  SolverParams p;
  p.nx = p.ny = 6;
  p.nz = 10;
  p.tau = 0.7;
  p.bodyForce[2] = 1e-5;
  LbmSolver s(p);
  const Grid& g = s.grid();
  std::vector<Real> eps(g.cells(), 0.0);
  for (int y = 0; y < g.ny; ++y)
    for (int x = 0; x < g.nx; ++x) eps[g.index(x, y, 4)] = eps[g.index(x, y, 5)] = 1.0;
  s.setFixedSolid(eps);
  s.run(4000);
  EXPECT_NEAR(s.fixedSolidForce()[2] / (p.bodyForce[2] * g.nx * g.ny * (g.nz - 2)), 1.0, 1e-6);
}

} // namespace
} // namespace lbm
