// SPDX-License-Identifier: MIT
// snapshot::validate on in-memory snapshots. Reference: the rule list in SnapshotIO.hpp;
// each broken case must throw SnapshotError naming the dataset (exact substring).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "SnapshotTestUtil.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace {

using snapshot::Snapshot;
using snapshot::SnapshotError;
using ::testing::HasSubstr;

void expectInvalid(const Snapshot& s, const std::string& object, const std::string& what) {
    try {
        snapshot::validate(s, "WHERE");
        ADD_FAILURE() << "no error; expected " << object;
    } catch (const SnapshotError& e) {
        EXPECT_THAT(e.what(), HasSubstr("WHERE: " + object));
        EXPECT_THAT(e.what(), HasSubstr(what));
    }
}

TEST(Validate, ValidSnapshotsPass) {
    EXPECT_NO_THROW(snapshot::validate(testutil::makeSnapshot(10), "x"));
    EXPECT_NO_THROW(snapshot::validate(testutil::makeSnapshot(10, true, true), "x"));
    EXPECT_NO_THROW(snapshot::validate(testutil::makeSnapshot(0), "x"));
}

TEST(Validate, SizeMismatch) {
    Snapshot s = testutil::makeSnapshot(5);
    s.particles.angularVelocity.pop_back();
    expectInvalid(s, "/particles/angular_velocity", "4 rows, but /particles/id has 5");
    s = testutil::makeSnapshot(5);
    s.contacts.friction.push_back(0.3);
    expectInvalid(s, "/contacts/friction", "7 rows, but /contacts/id1 has 6");
}

TEST(Validate, DensityOrMass) {
    Snapshot s = testutil::makeSnapshot(3);
    s.particles.mass = {1, 2, 3};
    expectInvalid(s, "/particles/mass", "both density and mass");
    s.particles.mass.clear();
    s.particles.density.clear();
    expectInvalid(s, "/particles/density", "neither density nor mass");
}

TEST(Validate, PositiveRadiusAndMass) {
    Snapshot s = testutil::makeSnapshot(3, true);
    s.particles.mass[1] = 0.0;
    expectInvalid(s, "/particles/mass[1]", "positive");
    s = testutil::makeSnapshot(3);
    s.particles.radius[0] = std::nan("");
    expectInvalid(s, "/particles/radius[0]", "positive");
}

TEST(Validate, ParticleIds) {
    Snapshot s = testutil::makeSnapshot(4);
    s.particles.id[3] = s.particles.id[1];
    expectInvalid(s, "/particles/id[3]", "duplicate particle id 1007 (also at row 1)");
    s = testutil::makeSnapshot(4);
    s.particles.id[0] = -1;
    expectInvalid(s, "/particles/id[0]", "negative particle id");
}

TEST(Validate, SelfContact) {
    Snapshot s = testutil::makeSnapshot(4);
    s.contacts.id2[1] = s.contacts.id1[1];
    expectInvalid(s, "/contacts/id2[1]", "with itself");
}

TEST(Validate, NormalTolerance) {
    // |n| = 1 + 5e-7 is inside the 1e-6 tolerance, 1 + 2e-6 is outside.
    Snapshot s = testutil::makeSnapshot(3);
    s.contacts.normal[0] = {0, 0, 1 + 5e-7};
    EXPECT_NO_THROW(snapshot::validate(s, "x"));
    s.contacts.normal[0] = {0, 0, 1 + 2e-6};
    expectInvalid(s, "/contacts/normal[0]", "not a unit vector");
}

TEST(Validate, WallContactsOfOneParticleAtDifferentPointsAreDistinct) {
    Snapshot s = testutil::makeSnapshot(3);
    const std::size_t a = s.contacts.size() - 2, b = s.contacts.size() - 1;
    ASSERT_EQ(s.contacts.id1[a], s.contacts.id1[b]);
    EXPECT_NO_THROW(snapshot::validate(s, "x"));
    s.contacts.point[b] = s.contacts.point[a];
    expectInvalid(s, "/contacts[" + std::to_string(b) + "]", "duplicate contact");
}

TEST(Validate, DomainAndFluid) {
    Snapshot s = testutil::makeSnapshot(2, false, true);
    s.domain.boxMax[2] = s.domain.boxMin[2];
    expectInvalid(s, "attribute box_max of /domain", "axis 2");
    s = testutil::makeSnapshot(2, false, true);
    s.fluid->profileZ[3] = s.fluid->profileZ[2];
    expectInvalid(s, "/fluid/profile_z[3]", "not increasing");
    s = testutil::makeSnapshot(2, false, true);
    s.fluid->nuF = 0;
    expectInvalid(s, "attribute nu_f of /fluid", "positive");
    s = testutil::makeSnapshot(2);
    s.time = std::nan("");
    expectInvalid(s, "attribute time of /", "non-finite");
}

TEST(Validate, NegativeFriction) {
    Snapshot s = testutil::makeSnapshot(3);
    s.contacts.friction[0] = -0.1;
    expectInvalid(s, "/contacts/friction[0]", ">= 0");
}

} // namespace
