// SPDX-License-Identifier: MIT
// Coupler::fluidField (the lattice's 3D fields for /fluid/field) against the Coupler's own slice
// profile and the sphere volume: the same quantities, defined once, must agree.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "snapshot/SnapshotIO.hpp"
#include "yade_engine/Coupler.hpp"

using namespace yade_engine;

namespace {

constexpr double kPi = 3.14159265358979323846;

//! 4 x 5 x 8 mm column of 0.5 mm cells (8 x 10 x 16: distinct extents), walls on x and y, seepage
//! G over the lowest 5 mm, one fixed sphere of radius 1.2 mm inside the forced layers.
struct SeepageColumn {
    CouplerParams p;
    double pos[3] = {0.002, 0.0025, 0.0025}, vel[3] = {0, 0, 0}, ang[3] = {0, 0, 0}, radius = 1.2e-3;
    SeepageColumn() {
        p.boxMin = {0, 0, 0};
        p.boxMax = {0.004, 0.005, 0.008};
        p.dx = 0.5e-3;
        p.tau = 0.8;
        p.gravity = {0, 0, 0};
        p.boundary = {AxisBoundary::Walls, AxisBoundary::Walls, AxisBoundary::Periodic};
        p.threads = 1;
    }
};

TEST(CouplerField, GridOriginAndSphereVolume) {
    // Reference: the lattice geometry (cell centres at boxMin + dx (i + 1/2)) and the sphere volume
    // 4/3 pi r^3, which the PSM mapping reproduces to < 1e-3 (12 sub-samples: 5e-4; docs/design.md,
    // "Lattice Boltzmann with partially saturated cells").
    SeepageColumn s;
    Coupler c(s.p);
    c.step(1, s.pos, s.vel, s.ang, &s.radius, 2);
    const snapshot::FluidField f = c.fluidField();
    EXPECT_EQ(f.size, (std::array<std::int64_t, 3>{8, 10, 16}));
    EXPECT_EQ(f.spacing, 0.5e-3);
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(f.origin[a], 0.25e-3);
    ASSERT_EQ(f.velocity.size(), 3 * f.cells());
    double volume = 0;
    for (const float e : f.solidFraction) volume += e;
    volume *= std::pow(s.p.dx, 3);
    const double exact = 4.0 / 3.0 * kPi * std::pow(s.radius, 3);
    EXPECT_NEAR(volume / exact, 1.0, 1e-3);
    // the sphere's centre cell (4, 5, 5) is solid, a corner cell is fluid
    EXPECT_NEAR(f.solidFraction[f.index(4, 5, 5)], 1.0f, 1e-6f);
    EXPECT_EQ(f.solidFraction[f.index(0, 0, 15)], 0.0f);
}

TEST(CouplerField, SliceMeansEqualTheProfile) {
    // Reference: Coupler::fluidProfile's definitions (lbm/SliceProfiles.hpp): per z slice the excess
    // pressure averaged over the fluid, sum phi p / sum phi with phi = 1 - min(eps, 1), seepage mean
    // gradient included, and the superficial velocity sum phi u_z / A. The field holds the same cell
    // values in float32: tolerance 1e-6 of the largest value (float rounding ~6e-8 relative per cell).
    SeepageColumn s;
    Coupler c(s.p);
    const double G = 0.5; // Pa/m
    c.setSeepage(G, 0.0, 0.005);
    c.step(1, s.pos, s.vel, s.ang, &s.radius, 200);
    const snapshot::FluidField f = c.fluidField();
    const snapshot::Fluid prof = c.fluidProfile();
    ASSERT_EQ(prof.profileZ.size(), std::size_t(f.size[2]));
    double pMax = 0, qMax = 0;
    for (std::size_t k = 0; k < prof.profileZ.size(); ++k) {
        pMax = std::max(pMax, std::abs(prof.pressure[k]));
        qMax = std::max(qMax, std::abs(prof.dischargeVelocity[k]));
    }
    ASSERT_GT(pMax, 0.5 * G * 0.005); // the seepage drop is in both
    ASSERT_GT(qMax, 0.0);
    for (std::int64_t k = 0; k < f.size[2]; ++k) {
        EXPECT_DOUBLE_EQ(f.origin[2] + k * f.spacing, prof.profileZ[k]);
        double sp = 0, sphi = 0, q = 0;
        for (std::int64_t i = 0; i < f.size[0]; ++i)
            for (std::int64_t j = 0; j < f.size[1]; ++j) {
                const std::size_t n = f.index(i, j, k);
                const double phi = 1.0 - std::min(1.0, double(f.solidFraction[n]));
                sp += phi * f.pressure[n];
                sphi += phi;
                q += phi * f.velocity[3 * n + 2];
            }
        EXPECT_NEAR(sp / sphi, prof.pressure[k], 1e-6 * pMax) << "slice " << k;
        EXPECT_NEAR(q / double(f.size[0] * f.size[1]), prof.dischargeVelocity[k], 1e-6 * qMax) << "slice " << k;
    }
}

TEST(CouplerField, WrittenAndReadBackThroughTheSnapshot) {
    // Reference: the Coupler's field itself (float32 stored as float32: exact).
    SeepageColumn s;
    Coupler c(s.p);
    c.step(1, s.pos, s.vel, s.ang, &s.radius, 5);
    snapshot::Snapshot snap;
    snap.source = "synthetic";
    snap.domain.boxMin = {0, 0, 0};
    snap.domain.boxMax = {0.004, 0.005, 0.008};
    snap.fluid = c.fluidProfile();
    snap.fluid->field = c.fluidField();
    const std::string path = ::testing::TempDir() + "coupler-field-" + std::to_string(::getpid()) + ".h5";
    snapshot::writeSnapshot(path, snap);
    const snapshot::Snapshot r = snapshot::readSnapshot(path);
    std::remove(path.c_str());
    ASSERT_TRUE(r.fluid && r.fluid->field);
    EXPECT_EQ(r.fluid->field->velocity, snap.fluid->field->velocity);
    EXPECT_EQ(r.fluid->field->pressure, snap.fluid->field->pressure);
    EXPECT_EQ(r.fluid->field->solidFraction, snap.fluid->field->solidFraction);
}

} // namespace
