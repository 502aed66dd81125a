// SPDX-License-Identifier: MIT
// A free sphere released in still fluid and moved with the Coupler's load as YADE moves it (explicit, the
// load held for the next step): the drag must slow it down. The PSM operator of Owen et al. (2011) Eq. 33
// fails this on its own (the fluid inside the solid is never relaxed: j -> 2 rho v_p - j each step, so the
// grain-fluid mode grows by 1 + 2 rho_f / rho_s per step at any resolution); averaging the load over two
// LBM steps (CouplerParams::averageForces) removes that mode.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "yade_engine/Coupler.hpp"

using namespace yade_engine;

namespace {

constexpr double kPi = 3.14159265358979323846;

//! Quartz grain of 0.3 mm at 5 cells per diameter in a periodic water cube 6 diameters wide, tau 0.56.
CouplerParams grainBox(const char* op, bool average) {
    CouplerParams p;
    const double d = 0.3e-3, dx = d / 5;
    p.boxMin = {0, 0, 0};
    p.boxMax = {30 * dx, 30 * dx, 30 * dx};
    p.dx = dx;
    p.tau = 0.56;
    p.collision = "bgk";
    p.solidOperator = op;
    p.averageForces = average;
    p.gravity = {0, 0, 0};
    p.subSamples = 8;
    p.threads = 1;
    p.boundary = {AxisBoundary::Periodic, AxisBoundary::Periodic, AxisBoundary::Periodic};
    return p;
}

//! Velocity v_z / v0 after each of \p steps LBM steps of a grain released at v0 = 1 mm/s upwards (explicit
//! Euler with the load of the step before, as the DEM sees it); stops early if the Coupler throws.
std::vector<double> release(const CouplerParams& p, int steps, bool* blewUp = nullptr) {
    Coupler c(p);
    const double r = 0.15e-3, m = 2650 * 4.0 / 3.0 * kPi * r * r * r, dt = c.dtLbm(), v0 = 1e-3;
    double x[3] = {p.boxMax[0] / 2, p.boxMax[1] / 2, p.boxMax[2] / 2}, v[3] = {0, 0, v0}, w[3] = {0, 0, 0};
    std::vector<double> out;
    if (blewUp) *blewUp = false;
    for (int k = 0; k < steps; ++k) {
        try {
            c.step(1, x, v, w, &r, 1);
        } catch (const std::runtime_error&) { // the Mach guard
            if (blewUp) *blewUp = true;
            break;
        }
        for (int a = 0; a < 3; ++a) {
            v[a] += c.forces()[a] / m * dt;
            x[a] += v[a] * dt;
        }
        out.push_back(v[2] / v0);
    }
    return out;
}

} // namespace

TEST(FreeSphere, DragSlowsTheGrainWithEq28AndWithEq33AveragedOverTwoSteps) {
    // Reference: Stokes-like decay, a released grain only slows down in still fluid (no energy source).
    // Measured (v/v0 after 100 / 400 steps): Eq. 28 0.28 / 0.10, Eq. 33 averaged 0.21 / 0.08. Asserted: the
    // speed never exceeds v0 (plus 1e-9 of round-off) and has fallen below half of it after 400 steps
    // (a physical drag time of the grain is ~ 60 LBM steps here, so half is a loose bound that still fails
    // for an operator that feeds the motion).
    for (const char* op : {"nt", "solid-eq"}) {
        const std::vector<double> v = release(grainBox(op, std::string(op) == "solid-eq"), 400);
        ASSERT_EQ(v.size(), 400u) << op;
        for (double x : v) EXPECT_LT(std::abs(x), 1 + 1e-9) << op;
        EXPECT_LT(v.back(), 0.5) << op;
        EXPECT_GT(v.back(), 0.0) << op; // slowed, not reversed
    }
}

TEST(FreeSphere, Eq33WithoutAveragingFeedsTheGrainsMotion) {
    // Reference: the linear analysis above, |lambda| = 1 + 2 rho_f / rho_s = 1.75 per step. Measured: v/v0 1.36
    // after 10 steps, Mach guard after 27. Asserted: within 60 steps the grain is faster than released or the
    // run stops at the Mach guard: the reason averageForces exists (if this ever passes without it, the
    // operator or the load convention changed).
    bool blewUp = false;
    const std::vector<double> v = release(grainBox("solid-eq", false), 60, &blewUp);
    double vmax = 0;
    for (double x : v) vmax = std::max(vmax, std::abs(x));
    EXPECT_TRUE(blewUp || vmax > 1.0) << "v/v0 max " << vmax;
}

TEST(FreeSphere, AveragedLoadIsTheMeanOfTheLastTwoSteps) {
    // Reference: a Coupler without averaging fed the same grain states; the averaged one must hand out
    // (F_k + F_{k-1}) / 2 of it, the first step F_1 itself, and the same after a step of several LBM steps.
    // Same arithmetic: 1e-12 relative.
    Coupler plain(grainBox("solid-eq", false)), mean(grainBox("solid-eq", true));
    const double r = 0.15e-3;
    double x[3] = {0.9e-3, 0.9e-3, 0.9e-3}, v[3] = {0, 0, 1e-3}, w[3] = {0, 0, 2.0};
    std::vector<double> prev;
    for (int k = 0; k < 5; ++k) {
        v[2] = 1e-3 * (1 + 0.1 * k); // moving grain, fixed here: both see the same input
        plain.step(1, x, v, w, &r, 1);
        mean.step(1, x, v, w, &r, 1);
        const std::vector<double> now = plain.forces();
        for (int a = 0; a < 3; ++a) {
            const double expected = prev.empty() ? now[a] : 0.5 * (now[a] + prev[a]);
            EXPECT_NEAR(mean.forces()[a], expected, 1e-12 * std::abs(now[2]) + 1e-30) << "step " << k << " axis " << a;
        }
        prev = now;
    }
    // two LBM steps in one call: the mean of that call's two steps
    plain.step(1, x, v, w, &r, 1);
    const std::vector<double> first = plain.forces();
    plain.step(1, x, v, w, &r, 1);
    mean.step(1, x, v, w, &r, 2);
    EXPECT_NEAR(mean.forces()[2], 0.5 * (first[2] + plain.forces()[2]), 1e-12 * std::abs(first[2]));
}
