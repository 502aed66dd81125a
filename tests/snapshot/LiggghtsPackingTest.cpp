// SPDX-License-Identifier: MIT
// importer::readLiggghts on the real packing made by the test liggghts_small_packing (fixture
// liggghts_small, tests/data/liggghts/in.small). References: LIGGGHTS's own computes in the same
// dump (c_cn of compute contact/atom) and statics of a bed at rest.
#include <gtest/gtest.h>

#include <cmath>

#include "import/DumpFrame.hpp"
#include "import/LiggghtsReader.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace {

const std::string kDir = FLUIDISE_LIGGGHTS_SMALL_DIR;

double dot(const snapshot::Vec3& a, const snapshot::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const snapshot::Vec3& a) { return std::sqrt(dot(a, a)); }

class SmallPacking : public ::testing::Test {
protected:
    void SetUp() override {
        importer::LiggghtsOptions o;
        o.atomsPath = kDir + "/atoms.dump";
        o.pairsPath = kDir + "/pairs.dump";
        o.wallsPath = kDir + "/walls.dump";
        o.wallsStlPath = kDir + "/walls.stl";
        o.friction = 0.3; // in.small: coefficientFriction 0.3
        o.timestep = 4e-6;
        snap_ = importer::readLiggghts(o);
        importer::LineReader in(o.atomsPath);
        ASSERT_TRUE(importer::readFrame(in, "ATOMS", atoms_));
    }
    snapshot::Snapshot snap_;
    importer::DumpFrame atoms_;
};

TEST_F(SmallPacking, EveryAtomIsImported) {
    // Reference: NUMBER OF ATOMS of the dump, and in.small's Npart = 300; the box is the STL's (8 x 8 x 12 mm).
    EXPECT_EQ(snap_.particles.size(), atoms_.rows);
    EXPECT_EQ(snap_.particles.size(), 300u);
    EXPECT_DOUBLE_EQ(snap_.domain.boxMin[0], -0.004);
    EXPECT_DOUBLE_EQ(snap_.domain.boxMax[2], 0.012);
}

TEST_F(SmallPacking, ContactCountEqualsHalfTheSumOfContactAtom) {
    // Reference: LIGGGHTS compute contact/atom (c_cn) counts each particle-particle contact at both
    // grains; exact integer equality.
    const int cn = atoms_.find("c_cn");
    ASSERT_GE(cn, 0);
    double sum = 0;
    for (std::size_t i = 0; i < atoms_.rows; ++i) sum += atoms_.at(i, cn);
    std::size_t pairs = 0;
    for (auto id2 : snap_.contacts.id2) pairs += id2 != snapshot::Contacts::kWallId;
    EXPECT_EQ(2.0 * static_cast<double>(pairs), sum);
    EXPECT_GT(pairs, snap_.particles.size()); // a settled bed: Z > 2
}

TEST_F(SmallPacking, NormalForcesAreCompressiveAndWithinCoulomb) {
    // Force on id1 from id2 (or the wall) pushes id1 away: force_normal . normal < 0 for every
    // contact of a bed at rest (no cohesion); tangential force |ft| <= mu |fn| (relative 1e-9).
    const auto& c = snap_.contacts;
    for (std::size_t k = 0; k < c.size(); ++k) {
        EXPECT_LT(dot(c.forceNormal[k], c.normal[k]), 0.0) << "contact " << k;
        EXPECT_LE(norm(c.forceTangential[k]), 0.3 * norm(c.forceNormal[k]) * (1 + 1e-9)) << "contact " << k;
        EXPECT_LT(std::fabs(dot(c.forceTangential[k], c.normal[k])), 1e-9 * norm(c.forceNormal[k]) + 1e-300);
    }
}

TEST_F(SmallPacking, WallForcesCarryTheWeight) {
    // Statics of a bed at rest: the vertical wall forces on the grains sum to their weight
    // M g (rho = 2650 kg/m^3, g = 9.81 m/s^2); tolerance 1e-3 relative (residual motion).
    double weight = 0, up = 0;
    for (std::size_t i = 0; i < snap_.particles.size(); ++i) weight += snap_.particles.massOf(i) * 9.81;
    const auto& c = snap_.contacts;
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c.id2[k] == snapshot::Contacts::kWallId) up += c.forceNormal[k][2] + c.forceTangential[k][2];
    EXPECT_NEAR(up / weight, 1.0, 1e-3);
}

TEST_F(SmallPacking, SnapshotRoundTrip) {
    // Reference: the imported snapshot; exact equality of counts and of a force array.
    const std::string path = ::testing::TempDir() + "/fluidise-small-packing.h5";
    snapshot::writeSnapshot(path, snap_);
    const snapshot::Snapshot r = snapshot::readSnapshot(path);
    std::remove(path.c_str());
    EXPECT_EQ(r.particles.size(), snap_.particles.size());
    EXPECT_EQ(r.contacts.forceNormal, snap_.contacts.forceNormal);
}

} // namespace
