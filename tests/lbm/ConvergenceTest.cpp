// SPDX-License-Identifier: MIT
// A validation run that reaches its step cap before its steady-state criterion holds reports an error,
// never a number: lbm::cases (Poiseuille, Zick & Homsy), the tests' steady-state helper and lbm-validate
// (exit 1, tests/lbm/CMakeLists.txt) say "not converged after N steps, last relative change X".
// Reference: each case below needs far more steps than its cap (Zick-Homsy d = 5: ~800 steps to 1e-6;
// Poiseuille W = 8: ~2000 steps to 1e-11; lbm/README.md), so each must throw with that message.
#include <gtest/gtest.h>

#include <string>

#include "TestUtil.hpp"

namespace lbm {
namespace {

void expectNotConverged(const cases::NotConverged& e, int cap) {
  const std::string what = e.what();
  EXPECT_EQ(what.rfind("not converged after " + std::to_string(cap) + " steps, last relative change ", 0), 0u)
      << what;
  EXPECT_EQ(e.steps(), cap);
  EXPECT_GT(e.lastChange(), 0); // still changing: the reason it is not converged
}

TEST(Convergence, ZickHomsyAtTheCapIsAnError) {
  try {
    cases::zickHomsy(0.125, 5, CollisionModel::TRT, 0.8, SolidOperator::NobleTorczynski, 1e-6, 200);
    ADD_FAILURE() << "a Zick-Homsy run capped at 200 steps returned a value";
  } catch (const cases::NotConverged& e) {
    expectNotConverged(e, 200);
    EXPECT_GT(e.lastChange(), 1e-6); // above the criterion
  }
}

TEST(Convergence, PoiseuilleAtTheCapIsAnError) {
  try {
    cases::planePoiseuille(8, CollisionModel::BGK, 0.8, false, 400);
    ADD_FAILURE() << "a Poiseuille run capped at 400 steps returned a value";
  } catch (const cases::NotConverged& e) {
    expectNotConverged(e, 400);
  }
}

TEST(Convergence, TestHelperAtTheCapIsAnError) {
  SolverParams p;
  p.nx = 8;
  p.ny = p.nz = 1;
  p.tau = 0.8;
  p.face(Face::XMin).kind = p.face(Face::XMax).kind = BoundaryKind::Wall;
  p.bodyForce[2] = 1e-6;
  LbmSolver s(p);
  try {
    test::runToSteadyState(s, 100, 300, 1e-11);
    ADD_FAILURE() << "the steady-state helper returned after its cap";
  } catch (const cases::NotConverged& e) {
    expectNotConverged(e, 300);
  }
  // The same channel with room to converge returns the steps it took (below the cap).
  LbmSolver t(p);
  EXPECT_LT(test::runToSteadyState(t, 200, 400000, 1e-11), 400000);
}

} // namespace
} // namespace lbm
