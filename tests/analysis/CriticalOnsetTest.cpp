// SPDX-License-Identifier: MIT
// CriticalOnset: the stage and the interpolated onset where R falls through 1, Ms through 0.75 and
// sigma'_zz / sigma'_zz0 below 0.05.
#include <gtest/gtest.h>

#include "CriticalOnset.hpp"
#include "LayerTable.hpp"

using namespace analysis;

namespace {
SnapshotRow stage(const std::string& file, double time, double R, double Ms, double szz, double ihyd) {
    SnapshotRow s;
    s.file = file;
    s.time = time;
    LayerRow l;
    l.layer = 1;
    l.R = R;
    l.Ms = Ms;
    l.iHyd = ihyd;
    l.sigma = std::array<double, 6>{0, 0, szz, 0, 0, 0};
    s.layers.push_back(l);
    s.bed = l;
    s.bed.layer = 0;
    return s;
}
} // namespace

// Reference, by hand: R = 1.2, 1.1, 0.9 crosses 1 between stages 1 and 2 at t = 0.1/0.2 = 0.5 ->
// stage 2, stage_interp 1.5, time 15, i_hyd 0.5 + 0.5 (1.0 - 0.5) = 0.75. Ms = 0.8, 0.78, 0.70 crosses
// 0.75 at t = 0.03/0.08 = 0.375 -> 1.375. sigma/sigma0 = 1, 0.5, 0.02 crosses 0.05 at t = 0.45/0.48
// -> 1.9375. Linear interpolation of a few doubles: 1e-12.
TEST(CriticalOnset, InterpolatesTheCrossings) {
    std::vector<SnapshotRow> series{stage("a.h5", 0, 1.2, 0.8, 100.0, 0.2), stage("b.h5", 10, 1.1, 0.78, 50.0, 0.5),
                                    stage("c.h5", 20, 0.9, 0.70, 2.0, 1.0)};
    CriticalOnset c;
    c.compute(series);
    ASSERT_EQ(c.getLayers().size(), 1u);
    const auto& o = c.getLayers()[0];
    ASSERT_TRUE(o.R && o.Ms && o.sigma);
    EXPECT_EQ(o.R->stage, 2);
    EXPECT_EQ(o.R->file, "c.h5");
    EXPECT_NEAR(o.R->stageInterp, 1.5, 1e-12);
    EXPECT_NEAR(o.R->time, 15.0, 1e-12);
    EXPECT_NEAR(*o.R->iHyd, 0.75, 1e-12);
    EXPECT_NEAR(*o.R->sigmaRatio, 0.5 + 0.5 * (0.02 - 0.5), 1e-12);
    EXPECT_NEAR(o.Ms->stageInterp, 1.375, 1e-12);
    EXPECT_NEAR(o.sigma->stageInterp, 1.0 + 0.45 / 0.48, 1e-12);
    EXPECT_EQ(o.sigma->stage, 2);
}

// Reference: a series that never crosses gives no onset; an explicit sigma0 (the reference state)
// replaces the first snapshot's: with sigma0 = 2000 the ratios are 0.05 (not below) then 0.025
// (below): first stage below is 1, and the interpolated onset is where the ratio equals 0.05, at
// stage 0 (t = 0). 1e-12: rounding of 100/2000.
TEST(CriticalOnset, NoCrossingAndExplicitSigma0) {
    std::vector<SnapshotRow> series{stage("a.h5", 0, 1.2, 0.8, 100.0, 0.2), stage("b.h5", 1, 1.1, 0.78, 50.0, 0.5)};
    CriticalOnset c;
    c.compute(series);
    EXPECT_FALSE(c.getLayers()[0].R);
    EXPECT_FALSE(c.getBed().Ms);
    c.compute(series, {2000.0, 2000.0});
    ASSERT_TRUE(c.getLayers()[0].sigma);
    EXPECT_EQ(c.getLayers()[0].sigma->stage, 1);
    EXPECT_NEAR(c.getLayers()[0].sigma->stageInterp, 0.0, 1e-12);
}
