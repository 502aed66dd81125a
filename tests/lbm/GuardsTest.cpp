// SPDX-License-Identifier: MIT
// Guards: tau <= 1/2 refused; Mach above machWarn warned once; above machLimit stopped; non-finite
// populations stop the run naming step, cell and population.
#include <gtest/gtest.h>

#include <limits>

#include "lbm/LbmSolver.hpp"

namespace lbm {
namespace {

SolverParams small() {
  SolverParams p;
  p.nx = p.ny = p.nz = 6;
  p.tau = 0.8;
  return p;
}

TEST(Guards, InvalidParametersAreRefused) {
  SolverParams p = small();
  p.tau = 0.45;
  EXPECT_THROW(LbmSolver{p}, std::invalid_argument);
  p = small();
  p.face(Face::XMin).kind = BoundaryKind::Wall; // XMax still periodic
  EXPECT_THROW(LbmSolver{p}, std::invalid_argument);
  p = small();
  p.nx = 0;
  EXPECT_THROW(LbmSolver{p}, std::invalid_argument);
  LbmSolver s(small());
  const Real pos[3] = {3, 3, 3}, vel[3] = {}, r[1] = {3.5}; // wider than the 6-cell periodic box
  EXPECT_THROW(s.setParticles(1, pos, vel, nullptr, r), std::invalid_argument);
  const Real bad[1] = {-1};
  EXPECT_THROW(s.setParticles(1, pos, vel, nullptr, bad), std::invalid_argument);
  EXPECT_THROW(s.setFaceDensity(Face::ZMin, 1.01), std::invalid_argument); // not a pressure face
}

TEST(Guards, MachAboveWarnLevelWarnsOnce) {
  LbmSolver s(small());
  s.initialiseEquilibrium(1.0, Vec3(0.07, 0, 0)); // Ma = 0.07 sqrt(3) = 0.121
  testing::internal::CaptureStderr();
  s.run(3);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("Mach number"), std::string::npos);
  EXPECT_EQ(err.find("Mach number", err.find("Mach number") + 1), std::string::npos); // printed once
  EXPECT_EQ(s.machWarnings(), 3u);
  EXPECT_NEAR(s.mach(), 0.07 * std::sqrt(3.0), 1e-12);
}

TEST(Guards, MachAboveLimitStops) {
  LbmSolver s(small());
  s.initialiseEquilibrium(1.0, Vec3(0, 0.2, 0)); // Ma = 0.35 > 0.3
  testing::internal::CaptureStderr();
  try {
    s.step();
    FAIL() << "no SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("Mach number"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos);
  }
  testing::internal::GetCapturedStderr();
}

TEST(Guards, NonFinitePopulationNamesStepCellAndField) {
  LbmSolver s(small());
  s.run(2);
  std::vector<Real> f(s.populations().begin(), s.populations().end());
  const std::size_t N = s.grid().cells(), cell = s.grid().index(2, 3, 4);
  f[5 * N + cell] = std::numeric_limits<Real>::quiet_NaN(); // f_5 (+z) at (2, 3, 4) streams to (2, 3, 5)
  s.setPopulations(f.data(), f.size());
  try {
    s.step();
    FAIL() << "no SolverError";
  } catch (const SolverError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cell (2, 3, 5)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("population f_"), std::string::npos) << msg;
  }
  LbmSolver t(small());
  std::vector<Real> g(t.populations().begin(), t.populations().end());
  g[0] = std::numeric_limits<Real>::infinity();
  t.setPopulations(g.data(), g.size());
  EXPECT_THROW(t.step(), SolverError);
}

} // namespace
} // namespace lbm
