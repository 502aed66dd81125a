// SPDX-License-Identifier: MIT
// The reader gives the snapshot that was written, whatever the layout of the file: the writer's own
// (contiguous native datasets, read into huge-page buffers; a large one of 9.6 MB), and the layouts other
// writers choose (chunked and deflate-compressed as h5py or h5repack write them, big-endian, float32,
// a user block before the HDF5 data). And a file the writer made before the reader was reworked
// (tests/data/snapshot/hand_network_v1.h5) still reads, with its values.
// Reference: the snapshot as written; doubles copied without arithmetic, so equality is exact (float32
// storage: equal to the float-rounded values).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "SnapshotTestUtil.hpp"
#include "snapshot/SnapshotIO.hpp"
#include "snapshot/SnapshotSchema.hpp"

using namespace snapshot;

namespace {

class ReadPath : public testutil::ScratchDir {};

//! The datasets of a snapshot file (no /fluid in these tests).
const std::vector<std::string> kDatasets = {
    "/particles/id",      "/particles/position",       "/particles/radius",     "/particles/velocity",
    "/particles/angular_velocity", "/particles/density", "/contacts/id1",        "/contacts/id2",
    "/contacts/point",    "/contacts/normal",          "/contacts/force_normal", "/contacts/force_tangential",
    "/contacts/friction"};

herr_t copyAttr(hid_t loc, const char* name, const H5A_info_t*, void* dst) {
    const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    const hid_t t = H5Aget_type(a), s = H5Aget_space(a);
    std::vector<char> buf(H5Tget_size(t) * std::max<hssize_t>(1, H5Sget_simple_extent_npoints(s)));
    H5Aread(a, t, buf.data());
    const hid_t b = H5Acreate2(*static_cast<hid_t*>(dst), name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(b, t, buf.data());
    H5Aclose(b);
    H5Sclose(s);
    H5Tclose(t);
    H5Aclose(a);
    return 0;
}

//! Rewrites \p src as \p dst: the same groups and attributes, every dataset re-created by \p make
//! (which gets the dataset's native type, dataspace and data), with a user block of \p userBlock bytes.
void rewrite(const std::string& src, const std::string& dst, hsize_t userBlock,
             const std::function<hid_t(hid_t file, const std::string& path, hid_t space, hid_t& fileType)>& dcpl) {
    const hid_t in = H5Fopen(src.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    if (userBlock) H5Pset_userblock(fcpl, userBlock);
    const hid_t out = H5Fcreate(dst.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    ASSERT_GE(out, 0);
    hid_t root = out;
    H5Aiterate2(in, H5_INDEX_NAME, H5_ITER_INC, nullptr, copyAttr, &root);
    for (const char* g : {"/domain", "/particles", "/contacts"}) {
        const hid_t gi = H5Gopen2(in, g, H5P_DEFAULT);
        hid_t go = H5Gcreate2(out, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Aiterate2(gi, H5_INDEX_NAME, H5_ITER_INC, nullptr, copyAttr, &go);
        H5Gclose(go);
        H5Gclose(gi);
    }
    for (const auto& path : kDatasets) {
        const hid_t d = H5Dopen2(in, path.c_str(), H5P_DEFAULT);
        const hid_t t = H5Dget_type(d), s = H5Dget_space(d);
        const hid_t mem = H5Tget_native_type(t, H5T_DIR_ASCEND);
        std::vector<char> buf(H5Tget_size(mem) * std::max<hssize_t>(1, H5Sget_simple_extent_npoints(s)));
        H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
        hid_t fileType = H5Tcopy(t);
        const hid_t p = dcpl(out, path, s, fileType);
        const hid_t e = H5Dcreate2(out, path.c_str(), fileType, s, H5P_DEFAULT, p, H5P_DEFAULT);
        ASSERT_GE(e, 0) << path;
        ASSERT_GE(H5Dwrite(e, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), 0) << path;
        H5Dclose(e);
        H5Pclose(p);
        H5Tclose(fileType);
        H5Tclose(mem);
        H5Sclose(s);
        H5Tclose(t);
        H5Dclose(d);
    }
    H5Fclose(out);
    H5Pclose(fcpl);
    H5Fclose(in);
}

hid_t contiguous(hid_t, const std::string&, hid_t, hid_t&) { return H5Pcreate(H5P_DATASET_CREATE); }

//! Chunks of 1000 rows, shuffled and deflated at level 6 (h5repack -f SHUF -f GZIP=6 -l CHUNK=1000x3).
hid_t chunkedDeflate(hid_t, const std::string&, hid_t space, hid_t&) {
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
    const hid_t p = H5Pcreate(H5P_DATASET_CREATE);
    if (dims[0] == 0) return p; // an empty dataset cannot be chunked with a zero extent
    hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 1000), rank == 2 ? dims[1] : 1};
    H5Pset_chunk(p, rank, chunk);
    H5Pset_shuffle(p);
    H5Pset_deflate(p, 6);
    return p;
}

//! Contiguous, but big-endian for every double and float32 for positions (another writer's choices).
hid_t foreignTypes(hid_t, const std::string& path, hid_t, hid_t& fileType) {
    if (H5Tget_class(fileType) == H5T_FLOAT) {
        H5Tclose(fileType);
        fileType = H5Tcopy(path == "/particles/position" ? H5T_IEEE_F32BE : H5T_IEEE_F64BE);
    }
    return H5Pcreate(H5P_DATASET_CREATE);
}

void expectSame(const Snapshot& a, const Snapshot& b) {
    EXPECT_EQ(a.particles.id, b.particles.id);
    EXPECT_EQ(a.particles.position, b.particles.position);
    EXPECT_EQ(a.particles.radius, b.particles.radius);
    EXPECT_EQ(a.particles.velocity, b.particles.velocity);
    EXPECT_EQ(a.particles.angularVelocity, b.particles.angularVelocity);
    EXPECT_EQ(a.particles.density, b.particles.density);
    EXPECT_EQ(a.contacts.id1, b.contacts.id1);
    EXPECT_EQ(a.contacts.id2, b.contacts.id2);
    EXPECT_EQ(a.contacts.point, b.contacts.point);
    EXPECT_EQ(a.contacts.normal, b.contacts.normal);
    EXPECT_EQ(a.contacts.forceNormal, b.contacts.forceNormal);
    EXPECT_EQ(a.contacts.forceTangential, b.contacts.forceTangential);
    EXPECT_EQ(a.contacts.friction, b.contacts.friction);
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.domain.boxMax, b.domain.boxMax);
}

// 400,000 grains: positions are 9.6 MB, several huge pages.
constexpr std::size_t kLarge = 400000;

} // namespace

TEST_F(ReadPath, LargeSnapshotReadsAsWritten) {
    const Snapshot s = testutil::makeSnapshot(kLarge);
    writeSnapshot(file("a.h5"), s);
    expectSame(readSnapshot(file("a.h5")), s);
}

TEST_F(ReadPath, ChunkedDeflateFileReadsTheSame) {
    const Snapshot s = testutil::makeSnapshot(20000); // 20 chunks per dataset
    writeSnapshot(file("a.h5"), s);
    rewrite(file("a.h5"), file("chunked.h5"), 0, chunkedDeflate);
    expectSame(readSnapshot(file("chunked.h5")), s);
}

TEST_F(ReadPath, UserBlockFileReadsTheSame) {
    const Snapshot s = testutil::makeSnapshot(kLarge);
    writeSnapshot(file("a.h5"), s);
    rewrite(file("a.h5"), file("ub.h5"), 4096, contiguous);
    expectSame(readSnapshot(file("ub.h5")), s);
}

TEST_F(ReadPath, BigEndianAndFloat32FileReadsConverted) {
    const Snapshot s = testutil::makeSnapshot(1000);
    writeSnapshot(file("a.h5"), s);
    rewrite(file("a.h5"), file("be.h5"), 0, foreignTypes);
    const Snapshot r = readSnapshot(file("be.h5"));
    EXPECT_EQ(r.particles.radius, s.particles.radius);           // big-endian double: exact
    EXPECT_EQ(r.contacts.forceNormal, s.contacts.forceNormal);
    for (std::size_t i = 0; i < s.particles.size(); ++i)        // float32: the float-rounded value
        for (int a = 0; a < 3; ++a)
            EXPECT_EQ(r.particles.position[i][a], static_cast<double>(static_cast<float>(s.particles.position[i][a])));
}

// Written by the snapshot writer of the previous release (the six-grain hand network of
// tests/analysis/Fixtures.hpp): ids 10..15, ten contact rows of which one is a wall contact of grain 12.
TEST(ReadPathFixture, FileOfThePreviousWriterReads) {
    const Snapshot s = readSnapshot(std::string(FLUIDISE_SNAPSHOT_DATA_DIR) + "/hand_network_v1.h5");
    EXPECT_EQ(s.particles.id, (std::vector<std::int64_t>{10, 11, 12, 13, 14, 15}));
    ASSERT_EQ(s.contacts.size(), 10u);
    EXPECT_EQ(s.contacts.id1[6], 12);
    EXPECT_EQ(s.contacts.id2[6], Contacts::kWallId);
    EXPECT_EQ(s.particles.position[4], (Vec3{1.5, 0.5, 1.5}));
    EXPECT_EQ(s.contacts.friction[0], 0.5);
    EXPECT_EQ(s.domain.boxMax, (Vec3{3, 1, 2}));
}
