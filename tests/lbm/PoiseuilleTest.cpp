// SPDX-License-Identifier: MIT
// Plane Poiseuille flow between half-way bounce-back walls at x = 0 and x = W (cell centres at i + 1/2),
// driven by a Guo body force or by anti-bounce-back pressure faces. Reference: the analytical parabola
// u_z(x) = G x (W - x) / (2 rho nu), G = body force density or pressure gradient.
#include <gtest/gtest.h>

#include <cstdio>

#include "TestUtil.hpp"

namespace lbm {
namespace {

SolverParams channel(int W, int nz, CollisionModel model, Real tau) {
  SolverParams p;
  p.nx = W;
  p.ny = 1;
  p.nz = nz;
  p.collision = model;
  p.tau = tau;
  p.face(Face::XMin).kind = p.face(Face::XMax).kind = BoundaryKind::Wall;
  return p;
}

//! L2 error of the mean u_z(x) profile against the parabola for gradient G.
Real profileError(LbmSolver& s, Real G) {
  const Grid& g = s.grid();
  const Real W = g.nx, nu = (s.params().tau - 0.5) / 3;
  const std::vector<Real>& u = s.velocity();
  std::vector<Real> num(g.nx, 0.0), ref(g.nx);
  for (int z = 0; z < g.nz; ++z)
    for (int x = 0; x < g.nx; ++x) num[x] += u[2 * g.cells() + g.index(x, 0, z)] / g.nz;
  for (int x = 0; x < g.nx; ++x) {
    const Real xc = x + 0.5;
    ref[x] = G * xc * (W - xc) / (2 * s.params().rho0 * nu);
  }
  return test::relativeL2(num, ref);
}

// Body-force driven, BGK tau = 0.8: half-way bounce-back puts the wall off x = 0 by a tau-dependent
// O(1/W^2) amount (Ginzburg & d'Humieres 2003), so the error must fall by ~4 per doubling of W.
// Tolerance: ratio in [3.6, 4.4] (second order within 10 %), u_max = 0.01 at every W.
TEST(Poiseuille, BodyForceBgkConvergesSecondOrder) {
  std::vector<Real> err;
  for (int W : {8, 16, 32}) {
    SolverParams p = channel(W, 1, CollisionModel::BGK, 0.8);
    const Real nu = (p.tau - 0.5) / 3, G = 8 * nu * 0.01 / (W * W);
    p.bodyForce[2] = G;
    LbmSolver s(p);
    test::runToSteadyState(s, 200, 400000, 1e-11);
    err.push_back(profileError(s, G));
    std::printf("body-force BGK W=%d L2 error %.3e\n", W, err.back());
  }
  EXPECT_LT(err[0], 0.05);
  for (std::size_t k = 1; k < err.size(); ++k) {
    const Real ratio = err[k - 1] / err[k];
    RecordProperty("ratio" + std::to_string(k), std::to_string(ratio));
    EXPECT_GT(ratio, 3.6);
    EXPECT_LT(ratio, 4.4);
  }
}

// TRT with magic 3/16 places the bounce-back wall exactly half-way for Poiseuille flow (Ginzburg,
// Verhaeghe & d'Humieres 2008), so the parabola is reproduced at any resolution up to the steady-state
// tolerance: L2 error < 1e-8 at W = 8.
TEST(Poiseuille, BodyForceTrtMagic316IsExact) {
  SolverParams p = channel(8, 1, CollisionModel::TRT, 0.8);
  const Real nu = (p.tau - 0.5) / 3, G = 8 * nu * 0.01 / 64;
  p.bodyForce[2] = G;
  LbmSolver s(p);
  test::runToSteadyState(s, 200, 400000, 1e-12);
  const Real e = profileError(s, G);
  std::printf("body-force TRT(3/16) W=8 L2 error %.3e\n", e);
  EXPECT_LT(e, 1e-8);
}

// Pressure driven (densities on the faces z = 0 and z = nz), BGK tau = 0.8, G = cs^2 drho / nz.
// Diffusive scaling u_max = 0.08 / W: the pressure faces add an O(u^2) error (measured ~2 u_max^2 at
// fixed u_max), which then also falls as 1/W^2. Same wall-location error as the body-force case, so
// the ratio must be ~4 per doubling; tolerance [3.6, 4.4] (second order within 10 %).
TEST(Poiseuille, PressureDrivenBgkConvergesSecondOrder) {
  std::vector<Real> err;
  const int nz = 4;
  for (int W : {8, 16, 32}) {
    SolverParams p = channel(W, nz, CollisionModel::BGK, 0.8);
    const Real nu = (p.tau - 0.5) / 3, G = 8 * nu * (0.08 / W) / (W * W), drho = G * nz / d3q19::cs2;
    p.face(Face::ZMin).kind = p.face(Face::ZMax).kind = BoundaryKind::Pressure;
    p.face(Face::ZMin).density = 1 + drho / 2;
    p.face(Face::ZMax).density = 1 - drho / 2;
    LbmSolver s(p);
    test::runToSteadyState(s, 200, 400000, 1e-11);
    err.push_back(profileError(s, G));
    std::printf("pressure BGK W=%d L2 error %.3e\n", W, err.back());
  }
  EXPECT_LT(err[0], 0.05);
  for (std::size_t k = 1; k < err.size(); ++k) {
    const Real ratio = err[k - 1] / err[k];
    RecordProperty("ratio" + std::to_string(k), std::to_string(ratio));
    EXPECT_GT(ratio, 3.6);
    EXPECT_LT(ratio, 4.4);
  }
}

} // namespace
} // namespace lbm
