// SPDX-License-Identifier: MIT
// The optional /fluid/field group (docs/design.md, "Snapshot format"): float32 fields written and read back
// bit for bit, deflate-compressed, absent without breaking older files, and refused with a message
// naming the dataset or attribute when broken (the reader rules of SnapshotIO.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "Hdf5Surgery.hpp"
#include "SnapshotTestUtil.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace {

using snapshot::SnapshotError;
using testutil::Surgery;
using ::testing::HasSubstr;

constexpr std::int64_t kNx = 3, kNy = 4, kNz = 5; // distinct extents: a transposed shape is caught

//! A field of distinct values per cell and component (signed, tiny, -0.0), so any reordering or
//! truncation to fewer bits changes some value.
snapshot::FluidField makeField(std::int64_t nx = kNx, std::int64_t ny = kNy, std::int64_t nz = kNz) {
    snapshot::FluidField f;
    f.origin = {-0.01 + 8e-5, -0.02 + 8e-5, 8e-5};
    f.spacing = 1.6e-4;
    f.size = {nx, ny, nz};
    const std::size_t n = f.cells();
    for (std::size_t c = 0; c < n; ++c) {
        for (int a = 0; a < 3; ++a) f.velocity.push_back(1e-3f * std::sin(float(3 * c + a)) + (a == 1 ? 1e-30f : 0.f));
        f.pressure.push_back(c == 0 ? -0.0f : 12.5f - 0.37f * float(c));
        f.solidFraction.push_back(float(c % 7) / 6.0f * 1.05f); // up to 1.05: overlapping grains
    }
    return f;
}

snapshot::Snapshot withField(const snapshot::FluidField& f) {
    snapshot::Snapshot s = testutil::makeSnapshot(6, false, true);
    s.fluid->field = f;
    return s;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

class FieldRoundTrip : public testutil::ScratchDir {};

// Reference: the values written (float32 stored as float32: no rounding, exact bits, -0.0 kept).
TEST_F(FieldRoundTrip, RoundTripIsBitExact) {
    const auto f = makeField();
    snapshot::writeSnapshot(file("s.h5"), withField(f));
    const snapshot::Snapshot r = snapshot::readSnapshot(file("s.h5"));
    ASSERT_TRUE(r.fluid && r.fluid->field);
    const auto& g = *r.fluid->field;
    EXPECT_EQ(g.size, f.size);
    EXPECT_EQ(g.origin, f.origin);   // doubles, exact
    EXPECT_EQ(g.spacing, f.spacing); // exact
    EXPECT_TRUE(sameBits(g.velocity, f.velocity));
    EXPECT_TRUE(sameBits(g.pressure, f.pressure));
    EXPECT_TRUE(sameBits(g.solidFraction, f.solidFraction));
    EXPECT_TRUE(std::signbit(g.pressure[0]));
    // the row-major (nx, ny, nz) order of the file: index(i, j, k) = (i ny + j) nz + k
    EXPECT_EQ(g.index(2, 3, 4), g.cells() - 1);
    EXPECT_EQ(g.index(1, 0, 0), std::size_t(kNy * kNz));
}

// Reference: HDF5's own description of the stored datasets (filter list, datatype, storage size).
TEST_F(FieldRoundTrip, StoredAsCompressedFloat32) {
    auto f = makeField(32, 32, 64); // 65536 cells of smooth data: deflate must shrink it
    for (std::size_t c = 0; c < f.cells(); ++c) f.pressure[c] = float(c / 1024); // one value per z column block
    snapshot::writeSnapshot(file("s.h5"), withField(f));
    const hid_t h = H5Fopen(file("s.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(h, 0);
    for (const char* name : {"/fluid/field/velocity", "/fluid/field/pressure", "/fluid/field/solid_fraction"}) {
        const hid_t d = H5Dopen2(h, name, H5P_DEFAULT);
        ASSERT_GE(d, 0) << name;
        const hid_t t = H5Dget_type(d);
        EXPECT_TRUE(H5Tequal(t, H5T_NATIVE_FLOAT) > 0) << name;
        const hid_t p = H5Dget_create_plist(d);
        bool deflate = false;
        for (int i = 0; i < H5Pget_nfilters(p); ++i) {
            unsigned flags = 0, cd[4] = {};
            std::size_t ncd = 4;
            deflate |= H5Pget_filter2(p, static_cast<unsigned>(i), &flags, &ncd, cd, 0, nullptr, nullptr) == H5Z_FILTER_DEFLATE;
        }
        EXPECT_TRUE(deflate) << name;
        const hid_t s = H5Dget_space(d);
        const auto logical = static_cast<hsize_t>(H5Sget_simple_extent_npoints(s)) * 4;
        if (std::string(name) == "/fluid/field/pressure") {
            EXPECT_LT(H5Dget_storage_size(d), logical / 20) << name; // blocks of equal values: > 20:1
        }
        H5Sclose(s);
        H5Pclose(p);
        H5Tclose(t);
        H5Dclose(d);
    }
    H5Fclose(h);
    EXPECT_TRUE(sameBits(snapshot::readSnapshot(file("s.h5")).fluid->field->pressure, f.pressure));
}

// Reference: schema v1 without the optional group (files written before it existed stay valid).
TEST_F(FieldRoundTrip, AbsentFieldStaysAbsent) {
    snapshot::writeSnapshot(file("a.h5"), testutil::makeSnapshot(6, false, true));
    const auto r = snapshot::readSnapshot(file("a.h5"));
    ASSERT_TRUE(r.fluid.has_value());
    EXPECT_FALSE(r.fluid->field.has_value());
}

// Reference: validate() rules; a rejected write leaves no file (writeSnapshot validates first).
TEST_F(FieldRoundTrip, WriteRefusesInconsistentField) {
    auto f = makeField();
    f.velocity.pop_back();
    try {
        snapshot::writeSnapshot(file("w.h5"), withField(f));
        ADD_FAILURE() << "no error";
    } catch (const SnapshotError& e) {
        EXPECT_THAT(e.what(), HasSubstr("/fluid/field/velocity"));
    }
    f = makeField();
    f.solidFraction[7] = -0.5f;
    EXPECT_THROW(snapshot::writeSnapshot(file("w.h5"), withField(f)), SnapshotError);
    f = makeField();
    f.spacing = 0;
    EXPECT_THROW(snapshot::writeSnapshot(file("w.h5"), withField(f)), SnapshotError);
    EXPECT_EQ(entries(), 0u);
}

class BrokenField : public testutil::ScratchDir {
protected:
    void SetUp() override {
        ScratchDir::SetUp();
        path_ = file("s.h5");
        snapshot::writeSnapshot(path_, withField(makeField()));
    }
    void expectError(const std::string& object, const std::string& what) {
        testutil::expectReadError(path_, object, what);
    }
    std::string path_;
};

TEST_F(BrokenField, MissingDataset) {
    Surgery(path_).remove("/fluid/field/solid_fraction");
    expectError("/fluid/field/solid_fraction", "missing dataset");
}

TEST_F(BrokenField, VelocityWithoutComponents) {
    Surgery(path_).replace("/fluid/field/velocity", H5T_NATIVE_FLOAT, {kNx, kNy, kNz});
    expectError("/fluid/field/velocity", "wrong shape: expected (3,4,5,3), found (3,4,5)");
}

TEST_F(BrokenField, TransposedPressure) {
    Surgery(path_).replace("/fluid/field/pressure", H5T_NATIVE_FLOAT, {kNz, kNy, kNx});
    expectError("/fluid/field/pressure", "wrong shape: expected (3,4,5), found (5,4,3)");
}

TEST_F(BrokenField, IntegerSolidFraction) {
    Surgery(path_).replace("/fluid/field/solid_fraction", H5T_NATIVE_INT, {kNx, kNy, kNz});
    expectError("/fluid/field/solid_fraction", "wrong type: expected float, found integer");
}

TEST_F(BrokenField, NaNPressure) {
    Surgery(path_).editFloats("/fluid/field/pressure", [](auto& v) { v[17] = std::nanf(""); });
    expectError("/fluid/field/pressure[17]", "non-finite");
}

TEST_F(BrokenField, InfiniteVelocity) {
    Surgery(path_).editFloats("/fluid/field/velocity", [](auto& v) { v[3 * 9 + 2] = std::numeric_limits<float>::infinity(); });
    expectError("/fluid/field/velocity[9]", "non-finite");
}

TEST_F(BrokenField, MissingSpacing) {
    Surgery(path_).removeAttr("/fluid/field", "spacing");
    expectError("attribute spacing of /fluid/field", "missing attribute");
}

TEST_F(BrokenField, ZeroExtent) {
    Surgery(path_).intAttr("/fluid/field", "size", {3, 0, 5}, false);
    expectError("attribute size of /fluid/field", "must be in [1,");
}

TEST_F(BrokenField, SizeDisagreesWithDatasets) {
    Surgery(path_).intAttr("/fluid/field", "size", {3, 4, 6}, false);
    expectError("/fluid/field/velocity", "wrong shape: expected (3,4,6,3), found (3,4,5,3)");
}

TEST_F(BrokenField, FieldIsADataset) {
    {
        Surgery s(path_);
        s.remove("/fluid/field");
        s.replace("/fluid/field", H5T_NATIVE_FLOAT, {3});
    }
    expectError("/fluid/field", "cannot open as a group");
}

// Reference: the reader contract "never crashes on a malformed file": every prefix of a file with
// compressed chunks must be refused with an error naming the file.
TEST_F(BrokenField, TruncatedCopiesThrow) {
    const auto size = std::filesystem::file_size(path_);
    testutil::expectTruncatedCopiesRefused(path_, {size / 3, size / 2, size - 200, size - 1},
                                           [&](std::uintmax_t n) { return file("cut-" + std::to_string(n) + ".h5"); });
}

} // namespace
