// SPDX-License-Identifier: MIT
// Drag on a simple cubic array of spheres against Zick & Homsy (1982): K = 4.292 at c = 0.125 and
// K = 15.4 at c = 0.343 (docs/design.md, "Validation references"), K = g L^3 / (6 pi mu a U). Asserted:
// within 5 % at 16 cells per diameter with TRT (magic 3/16) and Eq. 33, the resolution error the
// error-against-run-time table gives there (-0.5 % / -3.1 %) with room for the denser array. Measured at tau = 0.8 (16 cells per diameter):
//   solid operator Eq. 33 (SolidEquilibrium): c = 0.125 -0.5 %, c = 0.343 -3.1 %        -> asserted (5 %)
//   solid operator Eq. 28 (NobleTorczynski, the default): -4.1 % and -12.4 %           -> recorded
// (U: the lattice's mass flux per unit area, SliceProfiles::throughput.)
// The BGK tau-dependence is recorded too (BGK's PSM permeability depends on tau).
#include <gtest/gtest.h>

#include <cstdio>

#include "lbm/cases/ValidationCases.hpp"

namespace lbm {
namespace {

cases::CaseResult runAndReport(const char* what, Real c, CollisionModel m, Real tau, SolidOperator op) {
  const cases::CaseResult r = cases::zickHomsy(c, 16, m, tau, op);
  std::printf("Zick-Homsy %s c=%.3f tau=%.2f L=%d d=%.2f: K=%.4f (sphere-force K %.4f) ref %.3f error %+.2f%% "
              "steps %d time %.2fs\n",
              what, c, tau, r.cells, r.diameter, r.value, r.secondary, r.reference, 100 * r.error, r.steps, r.seconds);
  return r;
}

TEST(ZickHomsy, TrtSolidEquilibriumWithin5PercentAt16CellsPerDiameter) {
  for (Real c : {0.125, 0.343}) {
    const cases::CaseResult r = runAndReport("TRT Eq.33", c, CollisionModel::TRT, 0.8, SolidOperator::SolidEquilibrium);
    RecordProperty(c < 0.2 ? "K_c0125_trt_eq33" : "K_c0343_trt_eq33", std::to_string(r.value));
    EXPECT_LT(std::abs(r.error), 0.05) << "c = " << c;
  }
}

TEST(ZickHomsy, RecordsDefaultOperatorAndBgkTauDependence) {
  // Recorded for lbm/README.md, not targets. Sanity bounds only: TRT Eq. 28 within 15 %, BGK within 25 %
  // (Palabos bounce-back BGK at c = 0.216 is 9-26 % high at 12-24 cells per diameter).
  for (Real c : {0.125, 0.343}) {
    const cases::CaseResult r = runAndReport("TRT Eq.28", c, CollisionModel::TRT, 0.8, SolidOperator::NobleTorczynski);
    RecordProperty(c < 0.2 ? "K_c0125_trt_eq28" : "K_c0343_trt_eq28", std::to_string(r.value));
    EXPECT_LT(std::abs(r.error), 0.15);
  }
  for (Real tau : {0.7, 1.0}) {
    const cases::CaseResult r = runAndReport("BGK Eq.28", 0.125, CollisionModel::BGK, tau, SolidOperator::NobleTorczynski);
    RecordProperty("K_c0125_bgk_tau" + std::to_string(tau), std::to_string(r.value));
    EXPECT_LT(std::abs(r.error), 0.25);
  }
}

} // namespace
} // namespace lbm
