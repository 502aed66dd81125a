// SPDX-License-Identifier: MIT
// readSnapshot on deliberately broken files, each made from a valid file with the HDF5 C API.
// Reference: the error list of docs/design.md, "Snapshot format" and SnapshotIO.hpp; every case must
// throw SnapshotError whose message names the file and the dataset/attribute (exact substrings).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <limits>

#include "Hdf5Surgery.hpp"
#include "SnapshotTestUtil.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace {

using snapshot::SnapshotError;
using ::testing::HasSubstr;
using testutil::Surgery;

class BrokenSnapshot : public testutil::ScratchDir {
protected:
    void SetUp() override {
        ScratchDir::SetUp();
        path_ = file("s.h5");
        snapshot::writeSnapshot(path_, testutil::makeSnapshot(kN, false, true));
    }
    //! readSnapshot must throw SnapshotError naming the file, \p object and \p what.
    void expectError(const std::string& object, const std::string& what) {
        testutil::expectReadError(path_, object, what);
    }
    static constexpr hsize_t kN = 6; // particles; contacts: kN - 1 pairs + 2 wall contacts
    static constexpr hsize_t kM = kN + 1;
    std::string path_;
};

TEST_F(BrokenSnapshot, ValidFileReads) { EXPECT_EQ(snapshot::readSnapshot(path_).particles.size(), kN); }

TEST_F(BrokenSnapshot, MissingDataset) {
    Surgery(path_).remove("/particles/radius");
    expectError("/particles/radius", "missing dataset");
}

TEST_F(BrokenSnapshot, MissingContactDataset) {
    Surgery(path_).remove("/contacts/friction");
    expectError("/contacts/friction", "missing dataset");
}

TEST_F(BrokenSnapshot, MissingGroup) {
    Surgery(path_).remove("/contacts");
    expectError("/contacts", "missing group");
}

TEST_F(BrokenSnapshot, MissingDensityAndMass) {
    Surgery(path_).remove("/particles/density");
    expectError("/particles/density", "missing dataset");
}

TEST_F(BrokenSnapshot, BothDensityAndMass) {
    Surgery(path_).replace("/particles/mass", H5T_NATIVE_DOUBLE, {kN});
    expectError("/particles/mass", "both density and mass");
}

TEST_F(BrokenSnapshot, MissingFluidDataset) {
    Surgery(path_).remove("/fluid/pressure");
    expectError("/fluid/pressure", "missing dataset");
}

TEST_F(BrokenSnapshot, WrongColumnCount) {
    Surgery(path_).replace("/particles/position", H5T_NATIVE_DOUBLE, {kN, 2});
    expectError("/particles/position", "wrong shape: expected (N,3), found (6,2)");
}

TEST_F(BrokenSnapshot, WrongRank) {
    Surgery(path_).replace("/particles/radius", H5T_NATIVE_DOUBLE, {kN, 1});
    expectError("/particles/radius", "wrong shape: expected (N), found (6,1)");
}

TEST_F(BrokenSnapshot, FloatIds) {
    Surgery(path_).replace("/particles/id", H5T_NATIVE_DOUBLE, {kN});
    expectError("/particles/id", "wrong type: expected integer, found float");
}

TEST_F(BrokenSnapshot, IntegerPositions) {
    Surgery(path_).replace("/contacts/normal", H5T_NATIVE_INT, {kM, 3});
    expectError("/contacts/normal", "wrong type: expected float, found integer");
}

TEST_F(BrokenSnapshot, RowCountMismatchInParticles) {
    Surgery(path_).replace("/particles/velocity", H5T_NATIVE_DOUBLE, {kN - 1, 3});
    expectError("/particles/velocity", "5 rows, but /particles/id has 6");
}

TEST_F(BrokenSnapshot, RowCountMismatchInContacts) {
    std::vector<std::int64_t> ids(kM + 1, 1000);
    Surgery(path_).replace("/contacts/id2", H5T_NATIVE_INT64, {kM + 1}, ids.data());
    expectError("/contacts/id2", "8 rows, but /contacts/id1 has 7");
}

TEST_F(BrokenSnapshot, NaNPosition) {
    Surgery(path_).editDoubles("/particles/position", [](auto& v) { v[3 * 4 + 1] = std::nan(""); });
    expectError("/particles/position[4]", "non-finite");
}

TEST_F(BrokenSnapshot, InfiniteForce) {
    Surgery(path_).editDoubles("/contacts/force_tangential",
                               [](auto& v) { v[2] = -std::numeric_limits<double>::infinity(); });
    expectError("/contacts/force_tangential[0]", "non-finite");
}

TEST_F(BrokenSnapshot, NaNInFluidProfile) {
    Surgery(path_).editDoubles("/fluid/pressure", [](auto& v) { v[1] = std::nan(""); });
    expectError("/fluid/pressure[1]", "non-finite");
}

TEST_F(BrokenSnapshot, ContactIdNamingNoParticle) {
    Surgery(path_).editInt64s("/contacts/id2", [](auto& v) { v[2] = 424242; });
    expectError("/contacts/id2[2]", "id 424242 names no particle");
}

TEST_F(BrokenSnapshot, WallIdInId1) {
    Surgery(path_).editInt64s("/contacts/id1", [](auto& v) { v[0] = -1; });
    expectError("/contacts/id1[0]", "id -1 names no particle");
}

TEST_F(BrokenSnapshot, DuplicatePairInReverseOrder) {
    // Row 1 is the pair (1007, 1014); make row 2 (1014, 1007): the same unordered pair.
    {
        Surgery s(path_);
        s.editInt64s("/contacts/id1", [](auto& v) { v[2] = 1014; });
        s.editInt64s("/contacts/id2", [](auto& v) { v[2] = 1007; });
    }
    expectError("/contacts[2]", "duplicate contact (1014, 1007) already at row 1");
}

TEST_F(BrokenSnapshot, DuplicateWallContact) {
    // Rows 5 and 6 are two wall contacts of particle 1000 at different points; make them identical.
    Surgery(path_).editDoubles("/contacts/point", [](auto& v) {
        for (int a = 0; a < 3; ++a) v[3 * 6 + a] = v[3 * 5 + a];
    });
    expectError("/contacts[6]", "duplicate contact (1000, -1) already at row 5");
}

TEST_F(BrokenSnapshot, NonUnitNormal) {
    Surgery(path_).editDoubles("/contacts/normal", [](auto& v) {
        for (int a = 0; a < 3; ++a) v[3 * 3 + a] *= 1.00001; // |n| = 1.00001: above the 1e-6 tolerance
    });
    expectError("/contacts/normal[3]", "not a unit vector");
}

TEST_F(BrokenSnapshot, UnknownSchemaVersion) {
    Surgery(path_).intAttr("/", "schema_version", {2}, true);
    expectError("attribute schema_version of /", "unknown schema version 2");
}

TEST_F(BrokenSnapshot, WrongFormatAttribute) {
    Surgery(path_).stringAttr("/", "format", "yade-snapshot");
    expectError("attribute format of /", "is \"yade-snapshot\", expected \"fluidise-snapshot\"");
}

TEST_F(BrokenSnapshot, OtherStringStoragesAreAccepted) {
    // Same values, stored as other writers do: fixed-length without NUL, variable-length (h5py).
    Surgery(path_).stringAttr("/", "format", "fluidise-snapshot");
    Surgery(path_).stringAttr("/", "source", "yade", true);
    const snapshot::Snapshot s = snapshot::readSnapshot(path_);
    EXPECT_EQ(s.particles.size(), kN);
    EXPECT_EQ(s.source, "yade");
}

TEST_F(BrokenSnapshot, MissingAttribute) {
    Surgery(path_).removeAttr("/", "time");
    expectError("attribute time of /", "missing attribute");
}

TEST_F(BrokenSnapshot, WrongAttributeShape) {
    Surgery(path_).intAttr("/domain", "periodic", {0, 1}, false);
    expectError("attribute periodic of /domain", "wrong shape: expected (3), found (2)");
}

TEST_F(BrokenSnapshot, PeriodicFlagNotBoolean) {
    Surgery(path_).intAttr("/domain", "periodic", {0, 2, 0}, false);
    expectError("attribute periodic of /domain", "0 or 1");
}

TEST_F(BrokenSnapshot, DatasetWhereGroupExpected) {
    {
        Surgery s(path_);
        s.remove("/domain");
        s.replace("/domain", H5T_NATIVE_DOUBLE, {3});
    }
    expectError("/domain", "cannot open as a group");
}

TEST_F(BrokenSnapshot, TruncatedCopiesThrowAndNeverCrash) {
    // Every prefix length from a set spread over the file, down to a few bytes.
    const auto size = std::filesystem::file_size(path_);
    std::vector<std::uintmax_t> lengths = {0, 4, 8, 100, 500, 1000, size / 4, size / 2, size - 100, size - 8, size - 1};
    for (std::uintmax_t n = 1024; n < size; n += 1024) lengths.push_back(n);
    testutil::expectTruncatedCopiesRefused(path_, lengths, [&](std::uintmax_t n) { return file("cut-" + std::to_string(n) + ".h5"); });
}

} // namespace
