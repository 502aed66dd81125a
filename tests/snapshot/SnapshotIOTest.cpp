// SPDX-License-Identifier: MIT
// Round trips and atomic writes of snapshot::writeSnapshot / readSnapshot.
// Reference: the in-memory snapshot written; tolerance: none (bitwise equality of every field).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "SnapshotTestUtil.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace {

using snapshot::Snapshot;
using snapshot::SnapshotError;
using snapshot::Vec3;
using ::testing::HasSubstr;

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectIdentical(const Snapshot& a, const Snapshot& b) {
    EXPECT_TRUE(sameBits(a.time, b.time));
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.source, b.source);
    EXPECT_TRUE(sameBits(std::vector<Vec3>{a.domain.boxMin, a.domain.boxMax, a.domain.gravity},
                         std::vector<Vec3>{b.domain.boxMin, b.domain.boxMax, b.domain.gravity}));
    EXPECT_EQ(a.domain.periodic, b.domain.periodic);
    const auto &p = a.particles, &q = b.particles;
    EXPECT_EQ(p.id, q.id);
    EXPECT_TRUE(sameBits(p.position, q.position));
    EXPECT_TRUE(sameBits(p.radius, q.radius));
    EXPECT_TRUE(sameBits(p.velocity, q.velocity));
    EXPECT_TRUE(sameBits(p.angularVelocity, q.angularVelocity));
    EXPECT_TRUE(sameBits(p.density, q.density));
    EXPECT_TRUE(sameBits(p.mass, q.mass));
    const auto &c = a.contacts, &d = b.contacts;
    EXPECT_EQ(c.id1, d.id1);
    EXPECT_EQ(c.id2, d.id2);
    EXPECT_TRUE(sameBits(c.point, d.point));
    EXPECT_TRUE(sameBits(c.normal, d.normal));
    EXPECT_TRUE(sameBits(c.forceNormal, d.forceNormal));
    EXPECT_TRUE(sameBits(c.forceTangential, d.forceTangential));
    EXPECT_TRUE(sameBits(c.friction, d.friction));
    ASSERT_EQ(a.fluid.has_value(), b.fluid.has_value());
    if (a.fluid) {
        const auto &f = *a.fluid, &g = *b.fluid;
        EXPECT_TRUE(sameBits(f.profileZ, g.profileZ));
        EXPECT_TRUE(sameBits(f.pressure, g.pressure));
        EXPECT_TRUE(sameBits(f.dischargeVelocity, g.dischargeVelocity));
        EXPECT_TRUE(sameBits(std::vector<double>{f.rhoF, f.nuF, f.inletPressure, f.outletPressure, f.dx, f.dt},
                             std::vector<double>{g.rhoF, g.nuF, g.inletPressure, g.outletPressure, g.dx, g.dt}));
    }
}

class SnapshotIO : public testutil::ScratchDir {};

TEST_F(SnapshotIO, RoundTripWithDensityIsBitwiseExact) {
    const Snapshot s = testutil::makeSnapshot(20);
    snapshot::writeSnapshot(file("a.h5"), s);
    expectIdentical(s, snapshot::readSnapshot(file("a.h5")));
    EXPECT_EQ(entries(), 1u); // no temporary left behind
}

TEST_F(SnapshotIO, RoundTripWithMassAndFluidIsBitwiseExact) {
    const Snapshot s = testutil::makeSnapshot(13, true, true);
    snapshot::writeSnapshot(file("b.h5"), s);
    const Snapshot r = snapshot::readSnapshot(file("b.h5"));
    EXPECT_TRUE(r.particles.density.empty());
    expectIdentical(s, r);
}

TEST_F(SnapshotIO, RoundTripWithoutContactsKeepsEmptyDatasets) {
    Snapshot s = testutil::makeSnapshot(1); // one particle: only its two wall contacts
    s.contacts = {};
    snapshot::writeSnapshot(file("c.h5"), s);
    const Snapshot r = snapshot::readSnapshot(file("c.h5"));
    EXPECT_EQ(r.contacts.size(), 0u);
    expectIdentical(s, r);
}

TEST_F(SnapshotIO, RoundTripOfAnEmptySnapshot) {
    const Snapshot s = testutil::makeSnapshot(0);
    snapshot::writeSnapshot(file("d.h5"), s);
    expectIdentical(s, snapshot::readSnapshot(file("d.h5")));
}

TEST_F(SnapshotIO, OverwritesAnExistingFile) {
    snapshot::writeSnapshot(file("e.h5"), testutil::makeSnapshot(3));
    const Snapshot s = testutil::makeSnapshot(7, true);
    snapshot::writeSnapshot(file("e.h5"), s);
    expectIdentical(s, snapshot::readSnapshot(file("e.h5")));
    EXPECT_EQ(entries(), 1u);
}

TEST_F(SnapshotIO, InvalidSnapshotIsNotWrittenAndOldFileSurvives) {
    const Snapshot good = testutil::makeSnapshot(4);
    snapshot::writeSnapshot(file("f.h5"), good);
    Snapshot bad = good;
    bad.particles.radius[2] = -1.0;
    try {
        snapshot::writeSnapshot(file("f.h5"), bad);
        FAIL() << "no error";
    } catch (const SnapshotError& e) {
        EXPECT_THAT(e.what(), HasSubstr(file("f.h5")));
        EXPECT_THAT(e.what(), HasSubstr("/particles/radius[2]"));
    }
    expectIdentical(good, snapshot::readSnapshot(file("f.h5")));
    EXPECT_EQ(entries(), 1u);
}

TEST_F(SnapshotIO, FailedRenameRemovesTheTemporary) {
    // The target is an existing non-empty folder: the temporary is fully written, then rename fails.
    std::filesystem::create_directories(dir_ / "target" / "keep");
    EXPECT_THROW(snapshot::writeSnapshot(file("target"), testutil::makeSnapshot(5)), SnapshotError);
    EXPECT_EQ(entries(), 1u); // only the folder itself
    EXPECT_TRUE(std::filesystem::is_directory(dir_ / "target" / "keep"));
}

TEST_F(SnapshotIO, UnwritableFolderGivesAnErrorAndNoFile) {
    EXPECT_THROW(snapshot::writeSnapshot(file("no/such/dir/g.h5"), testutil::makeSnapshot(2)), SnapshotError);
    EXPECT_EQ(entries(), 0u);
}

TEST_F(SnapshotIO, MissingFileAndNonHdf5FileAreRejected) {
    EXPECT_THROW(snapshot::readSnapshot(file("absent.h5")), SnapshotError);
    std::ofstream(file("text.h5")) << "this is not an HDF5 file\n";
    try {
        snapshot::readSnapshot(file("text.h5"));
        FAIL() << "no error";
    } catch (const SnapshotError& e) {
        EXPECT_THAT(e.what(), HasSubstr(file("text.h5")));
        EXPECT_THAT(e.what(), HasSubstr("signature"));
    }
    EXPECT_THROW(snapshot::readSnapshot(dir_.string()), SnapshotError); // a folder
}

} // namespace
