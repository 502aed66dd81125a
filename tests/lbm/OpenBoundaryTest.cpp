// SPDX-License-Identifier: MIT
// Face boundaries: pressure faces (non-equilibrium extrapolation) filling a duct at rest, staged
// gradients and slice profiles of the seepage column; a velocity inlet; a moving wall (Couette).
#include <gtest/gtest.h>

#include "TestUtil.hpp"

namespace lbm {
namespace {

TEST(OpenBoundary, EqualPressureFacesKeepFluidAtRest) {
  // Walls on x and y, both z faces at rho = 1.002, start at rho = 1: the box fills to rho = 1.002 at rest.
  // Tolerance: |rho - 1.002| < 1e-10; |u| < 1e-8: the fill transient leaves a non-decaying velocity
  // pattern in the wall cells next to the pressure faces, measured 5.6e-9 (steady from step 1000 to
  // 8000), i.e. 3e-6 of the initial density jump.
  SolverParams p;
  p.nx = p.ny = 6;
  p.nz = 10;
  for (int f = 0; f < 4; ++f) p.faces[f].kind = BoundaryKind::Wall;
  p.face(Face::ZMin).kind = p.face(Face::ZMax).kind = BoundaryKind::Pressure;
  p.face(Face::ZMin).density = p.face(Face::ZMax).density = 1.002;
  LbmSolver s(p);
  s.run(3000);
  for (Real rho : s.density()) EXPECT_NEAR(rho, 1.002, 1e-10);
  for (Real u : s.velocity()) EXPECT_NEAR(u, 0.0, 1e-8);
}

TEST(OpenBoundary, StagedPressureGradientAndSliceProfiles) {
  // Seepage column without grains (walls on x, y; pressure on z): the excess pressure profile is linear
  // between the face values cs^2 (rho_w - 1) (1e-3 of the drop: the duct flow only adds O(u^2)), and the
  // mass flux rho q is the same in every slice (mass conservation, 1e-6 relative; q itself varies as
  // 1/rho, by ~drho/rho = 1e-3 along the column).
  SolverParams p;
  p.nx = p.ny = 8;
  p.nz = 16;
  for (int f = 0; f < 4; ++f) p.faces[f].kind = BoundaryKind::Wall;
  p.face(Face::ZMin).kind = p.face(Face::ZMax).kind = BoundaryKind::Pressure;
  LbmSolver s(p);
  for (Real drho : {0.0005, 0.001}) { // two stages of the inlet pressure
    s.setFaceDensity(Face::ZMin, 1 + drho);
    test::runToSteadyState(s, 200, 40000, 1e-9);
    const SliceProfiles prof = s.sliceProfiles();
    const Real dp = d3q19::cs2 * drho;
    for (int k = 0; k < p.nz; ++k) {
      EXPECT_NEAR(prof.pressure[k], dp * (1 - prof.z[k] / p.nz), 1e-3 * dp) << k;
      const Real rhoK = 1 + prof.pressure[k] / d3q19::cs2, rho0 = 1 + prof.pressure[0] / d3q19::cs2;
      EXPECT_NEAR(rhoK * prof.superficialVelocity[k] / (rho0 * prof.superficialVelocity[0]), 1.0, 1e-6);
      EXPECT_EQ(prof.porosity[k], 1.0);
    }
    EXPECT_GT(prof.superficialVelocity[0], 0);
  }
}

TEST(OpenBoundary, VelocityInletFixesTheDischarge) {
  // Velocity inlet u = (0, 0, U) on z = 0, pressure outlet rho = 1 on z = nz, walls on x and y. Ladd's
  // half-way condition injects rho_c U per inlet cell (Velocity wins over Wall at the edges), so at
  // steady state the mass flux sum rho u_z of every slice equals U sum rho over the inlet layer.
  // Tolerance 1e-6 relative (steady-state residual).
  SolverParams p;
  p.nx = p.ny = 6;
  p.nz = 12;
  for (int f = 0; f < 4; ++f) p.faces[f].kind = BoundaryKind::Wall;
  p.face(Face::ZMin).kind = BoundaryKind::Velocity;
  p.face(Face::ZMin).velocity[2] = 0.01;
  p.face(Face::ZMax).kind = BoundaryKind::Pressure;
  LbmSolver s(p);
  test::runToSteadyState(s, 200, 40000, 1e-10);
  const Grid& g = s.grid();
  const std::vector<Real>& rho = s.density();
  const std::vector<Real>& u = s.velocity();
  auto sliceSum = [&](int k, bool flux) {
    Real sum = 0;
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t n = g.index(x, y, k);
        sum += flux ? rho[n] * u[2 * g.cells() + n] : rho[n];
      }
    return sum;
  };
  const Real injected = 0.01 * sliceSum(0, false);
  for (int k = 0; k < p.nz; ++k) EXPECT_NEAR(sliceSum(k, true) / injected, 1.0, 1e-6) << k;
}

TEST(OpenBoundary, MovingWallGivesExactCouetteProfile) {
  // Plane Couette: wall at x = 0 at rest, wall at x = W moving with u_z = U (Ladd's moving bounce-back),
  // periodic y and z. Reference u_z(x) = U x / W at the cell centres; half-way bounce-back is exact for a
  // linear profile, tolerance 1e-9 of U (steady-state residual).
  SolverParams p;
  p.nx = 10;
  p.ny = p.nz = 1;
  p.face(Face::XMin).kind = p.face(Face::XMax).kind = BoundaryKind::Wall;
  LbmSolver s(p);
  const Real U = 0.01;
  s.setFaceVelocity(Face::XMax, Vec3(0, 0, U));
  test::runToSteadyState(s, 200, 100000, 1e-12);
  const std::vector<Real>& u = s.velocity();
  for (int x = 0; x < p.nx; ++x) EXPECT_NEAR(u[2 * s.grid().cells() + x], U * (x + 0.5) / p.nx, 1e-9 * U) << x;
}

} // namespace
} // namespace lbm
