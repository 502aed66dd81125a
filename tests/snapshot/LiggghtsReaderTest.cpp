// SPDX-License-Identifier: MIT
// importer::readLiggghts on small dumps written by the test (plain and gzipped).
// Reference: hand-computed values of the three-grain scene below (exact in binary floating point
// unless a tolerance is stated); errors must name "FILE:LINE".
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>

#include "SnapshotTestUtil.hpp"
#include "import/LiggghtsReader.hpp"

namespace {

using importer::ImportError;
using importer::LiggghtsOptions;
using snapshot::Vec3;
using ::testing::HasSubstr;

std::string header(long step, std::size_t n, const std::string& what, const std::string& cols) {
    return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF " + what + "\n" + std::to_string(n) +
           "\nITEM: BOX BOUNDS ff ff ff\n-0.01 0.01\n-0.01 0.01\n-0.001 0.02\nITEM: " + (what == "ATOMS" ? "ATOMS" : "ENTRIES") +
           " " + cols + "\n";
}

std::string localCols(const char* c, int k) {
    std::string s;
    for (int i = 1; i <= k; ++i) s += std::string(i > 1 ? " " : "") + c + "[" + std::to_string(i) + "]";
    return s;
}

// Three grains of radius 0.5 mm: 1 at the origin height 0.5 mm on the floor, 2 along +x, 3 along +y.
const char* kAtomRows = "1 1 0 0 5e-4 5e-4 1 2 3 4 5 6\n"
                        "2 1 9.5e-4 0 5e-4 5e-4 0 0 0 0 0 0\n"
                        "3 1 0 9.5e-4 5e-4 5e-4 0 0 0 0 0 0\n";
std::string atoms(long step = 100) {
    return header(step, 3, "ATOMS", "id type x y z radius vx vy vz omegax omegay omegaz") + kAtomRows;
}

// 22 columns: pos(6) id(3) force(3) force_normal(3) force_tangential(3) delta contactPoint(3).
// Force on 1 from 2 is -2e-3 along x (pushes 1 away from 2) plus 1e-4 along y (tangential).
const char* kPairRows =
    "0 0 5e-4 9.5e-4 0 5e-4 1 2 0 -2e-3 1e-4 0 -2e-3 0 0 0 1e-4 0 5e-5 4.75e-4 0 5e-4\n"
    "0 0 5e-4 0 9.5e-4 5e-4 1 3 0 0 -1e-3 0 0 -1e-3 0 0 0 0 5e-5 0 4.75e-4 5e-4\n";
std::string pairs(long step = 100) { return header(step, 2, "ENTRIES", localCols("c_pgl", 22)) + kPairRows; }

// 19 columns: pos(6: contact point, centre) id(3: mesh, triangle, particle) force fn ft delta.
const char* kWallRows = "0 0 0 0 0 5e-4 0 1 1 1e-5 0 3e-3 0 0 3e-3 1e-5 0 0 2e-6\n";
std::string walls(long step = 100) { return header(step, 1, "ENTRIES", localCols("c_wgl", 19)) + kWallRows; }

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void writeGz(const std::string& path, const std::string& text) {
    gzFile gz = gzopen(path.c_str(), "wb");
    ASSERT_NE(gz, nullptr);
    ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    ASSERT_EQ(gzclose(gz), Z_OK);
}

class Liggghts : public testutil::ScratchDir {
protected:
    void SetUp() override {
        ScratchDir::SetUp();
        writeText(file("atoms.dump"), atoms());
        writeText(file("pairs.dump"), pairs());
        writeText(file("walls.dump"), walls());
        opts_.atomsPath = file("atoms.dump");
        opts_.pairsPath = file("pairs.dump");
        opts_.wallsPath = file("walls.dump");
        opts_.friction = 0.3;
        opts_.box = std::array<double, 6>{-0.004, 0.004, -0.004, 0.004, 0.0, 0.012};
        opts_.timestep = 2e-6;
    }
    //! readLiggghts must throw ImportError containing "FILE:LINE:" and \p what.
    void expectError(const std::string& fileLine, const std::string& what) {
        try {
            importer::readLiggghts(opts_);
            ADD_FAILURE() << "no error; expected " << fileLine << " " << what;
        } catch (const ImportError& e) {
            EXPECT_THAT(e.what(), HasSubstr(fileLine + ": "));
            EXPECT_THAT(e.what(), HasSubstr(what));
        }
    }
    LiggghtsOptions opts_;
};

TEST_F(Liggghts, ImportsParticlesPairsAndWalls) {
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_EQ(s.source, "liggghts");
    EXPECT_EQ(s.step, 100);
    EXPECT_DOUBLE_EQ(s.time, 2e-4); // 100 steps of 2e-6 s, to 4 ulp
    EXPECT_EQ(s.domain.boxMin, (Vec3{-0.004, -0.004, 0.0}));
    EXPECT_EQ(s.domain.boxMax, (Vec3{0.004, 0.004, 0.012}));
    const auto& p = s.particles;
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p.id, (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(p.position[1], (Vec3{9.5e-4, 0, 5e-4}));
    EXPECT_EQ(p.velocity[0], (Vec3{1, 2, 3}));
    EXPECT_EQ(p.angularVelocity[0], (Vec3{4, 5, 6}));
    EXPECT_EQ(p.density, (std::vector<double>(3, 2650.0))); // the default: no mass/density column
    const auto& c = s.contacts;
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c.id1, (std::vector<std::int64_t>{1, 1, 1}));
    EXPECT_EQ(c.id2, (std::vector<std::int64_t>{2, 3, -1}));
    EXPECT_EQ(c.normal[0], (Vec3{1, 0, 0}));
    EXPECT_EQ(c.normal[1], (Vec3{0, 1, 0}));
    EXPECT_EQ(c.normal[2], (Vec3{0, 0, -1})); // from the particle toward the floor
    EXPECT_EQ(c.forceNormal[0], (Vec3{-2e-3, 0, 0}));
    EXPECT_EQ(c.forceTangential[0], (Vec3{0, 1e-4, 0}));
    EXPECT_EQ(c.point[0], (Vec3{4.75e-4, 0, 5e-4}));
    EXPECT_EQ(c.point[2], (Vec3{0, 0, 0}));
    EXPECT_EQ(c.forceNormal[2], (Vec3{0, 0, 3e-3}));
    EXPECT_EQ(c.friction, (std::vector<double>(3, 0.3)));
    for (std::size_t k = 0; k < c.size(); ++k) // compression: force_normal . normal < 0
        EXPECT_LT(c.forceNormal[k][0] * c.normal[k][0] + c.forceNormal[k][1] * c.normal[k][1] +
                      c.forceNormal[k][2] * c.normal[k][2],
                  0.0);
}

TEST_F(Liggghts, GzippedDumpsGiveTheSameSnapshot) {
    const snapshot::Snapshot plain = importer::readLiggghts(opts_);
    writeGz(file("atoms.dump.gz"), atoms());
    writeGz(file("pairs.dump.gz"), pairs());
    writeGz(file("walls.dump.gz"), walls());
    opts_.atomsPath = file("atoms.dump.gz");
    opts_.pairsPath = file("pairs.dump.gz");
    opts_.wallsPath = file("walls.dump.gz");
    const snapshot::Snapshot gz = importer::readLiggghts(opts_);
    EXPECT_EQ(gz.particles.position, plain.particles.position);
    EXPECT_EQ(gz.contacts.forceNormal, plain.contacts.forceNormal);
    EXPECT_EQ(gz.contacts.point, plain.contacts.point);
}

TEST_F(Liggghts, AtomColumnsAreFoundByNameAndMassIsUsed) {
    writeText(file("atoms.dump"), header(100, 3, "ATOMS", "mass radius z y x id") +
                                      "1e-6 5e-4 5e-4 0 0 1\n2e-6 5e-4 5e-4 0 9.5e-4 2\n3e-6 5e-4 5e-4 9.5e-4 0 3\n");
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_EQ(s.particles.mass, (std::vector<double>{1e-6, 2e-6, 3e-6}));
    EXPECT_TRUE(s.particles.density.empty());
    EXPECT_EQ(s.particles.position[2], (Vec3{0, 9.5e-4, 5e-4}));
    EXPECT_EQ(s.particles.velocity[2], (Vec3{0, 0, 0})); // no velocity columns: zero
}

TEST_F(Liggghts, Layout18ComputesTheContactPoint) {
    // pos id force fn ft: point = (x1 r2 + x2 r1) / (r1 + r2), the middle for equal radii (to 1 ulp).
    writeText(file("pairs.dump"), header(100, 1, "ENTRIES", localCols("c_p", 18)) +
                                      "0 0 5e-4 9.5e-4 0 5e-4 1 2 0 -2e-3 1e-4 0 -2e-3 0 0 0 1e-4 0\n");
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_DOUBLE_EQ(s.contacts.point[0][0], 4.75e-4);
    EXPECT_DOUBLE_EQ(s.contacts.point[0][2], 5e-4);
    EXPECT_EQ(s.contacts.forceTangential[0], (Vec3{0, 1e-4, 0}));
}

TEST_F(Liggghts, Layout12SplitsTheForceAlongTheNormal) {
    // pos id force only: fn = (F.n) n, ft = F - fn; n = (1,0,0) makes the split exact.
    writeText(file("pairs.dump"),
              header(100, 1, "ENTRIES", localCols("c_p", 12)) + "0 0 5e-4 9.5e-4 0 5e-4 1 2 0 -2e-3 1e-4 7e-5\n");
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_EQ(s.contacts.forceNormal[0], (Vec3{-2e-3, 0, 0}));
    EXPECT_EQ(s.contacts.forceTangential[0], (Vec3{0, 1e-4, 7e-5}));
}

TEST_F(Liggghts, ExplicitPairColumnsInAnyKeywordOrder) {
    // id force_tangential force_normal history=3 vel -> written as vel(6) id(3) fn(3) ft(3) history(3).
    writeText(file("pairs.dump"), header(100, 1, "ENTRIES", localCols("c_p", 18)) +
                                      "9 9 9 9 9 9 1 2 0 -2e-3 0 0 0 1e-4 0 7 7 7\n");
    opts_.pairColumns = "id, force_tangential force_normal,history=3 vel";
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_EQ(s.contacts.normal[0], (Vec3{1, 0, 0})); // from the atoms dump's centres
    EXPECT_EQ(s.contacts.forceNormal[0], (Vec3{-2e-3, 0, 0}));
    EXPECT_EQ(s.contacts.forceTangential[0], (Vec3{0, 1e-4, 0}));
    EXPECT_DOUBLE_EQ(s.contacts.point[0][0], 4.75e-4);
}

TEST_F(Liggghts, BadExplicitLayouts) {
    opts_.pairColumns = "pos id";
    EXPECT_THROW(importer::readLiggghts(opts_), ImportError); // no force
    opts_.pairColumns = "pos id force speed";
    EXPECT_THROW(importer::readLiggghts(opts_), ImportError); // unknown keyword
    opts_.pairColumns = "pos id force force_normal force_tangential delta"; // 19, the dump has 22
    expectError(file("pairs.dump") + ":9", "has 19 columns, the dump has 22");
}

TEST_F(Liggghts, LastAtomsSnapshotAndTheMatchingPairSnapshot) {
    writeText(file("atoms.dump"), atoms(50) + atoms(100));
    writeText(file("pairs.dump"), header(50, 0, "ENTRIES", localCols("c_pgl", 22)) + pairs(100));
    writeText(file("walls.dump"), walls(100) + walls(150));
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_EQ(s.step, 100);
    EXPECT_EQ(s.contacts.size(), 3u);
}

TEST_F(Liggghts, EmptyContactListsAreFine) {
    writeText(file("pairs.dump"), header(100, 0, "ENTRIES", localCols("c_pgl", 22)));
    opts_.wallsPath.clear();
    EXPECT_EQ(importer::readLiggghts(opts_).contacts.size(), 0u);
}

TEST_F(Liggghts, BoxFromStl) {
    writeText(file("w.stl"), "solid box\n facet normal 0 0 1\n  outer loop\n   vertex -0.004 -0.004 0\n"
                             "   vertex 0.004 -0.004 0\n   vertex 0.004 0.004 0.012\n  endloop\n endfacet\nendsolid box\n");
    opts_.box.reset();
    opts_.wallsStlPath = file("w.stl");
    const snapshot::Snapshot s = importer::readLiggghts(opts_);
    EXPECT_EQ(s.domain.boxMin, (Vec3{-0.004, -0.004, 0}));
    EXPECT_EQ(s.domain.boxMax, (Vec3{0.004, 0.004, 0.012}));
    writeText(file("w.stl"), "solid box\n   vertex -0.004 -0.004 zero\n");
    try {
        importer::readStlBox(file("w.stl"));
        ADD_FAILURE() << "no error";
    } catch (const ImportError& e) {
        EXPECT_THAT(e.what(), HasSubstr(file("w.stl") + ":2: expected 'vertex X Y Z'"));
    }
}

TEST_F(Liggghts, OptionErrors) {
    opts_.friction = -1; // the default: not given
    EXPECT_THROW(importer::readLiggghts(opts_), ImportError);
    opts_.friction = 0.3;
    opts_.wallsStlPath = file("w.stl");
    EXPECT_THROW(importer::readLiggghts(opts_), ImportError); // box and STL both given
    opts_.wallsStlPath.clear();
    opts_.box.reset();
    EXPECT_THROW(importer::readLiggghts(opts_), ImportError); // neither
}

// ---- errors in the files: "FILE:LINE: what" ----

TEST_F(Liggghts, MissingFile) {
    opts_.pairsPath = file("nope.dump");
    expectError(file("nope.dump") + ":0", "cannot open");
}

TEST_F(Liggghts, TruncatedAtomsFile) {
    const std::string text = atoms();
    writeText(file("atoms.dump"), text.substr(0, text.rfind("3 1 0")));
    expectError(file("atoms.dump") + ":12", "truncated file: expected 3 rows (NUMBER OF ATOMS), found 2");
}

TEST_F(Liggghts, FileCutInsideALine) {
    const std::string text = atoms();
    writeText(file("atoms.dump"), text.substr(0, text.size() - 5));
    expectError(file("atoms.dump") + ":12", "last line has no end of line");
}

TEST_F(Liggghts, TruncatedHeader) {
    writeText(file("walls.dump"), "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n");
    expectError(file("walls.dump") + ":4", "truncated file: expected the number of entries");
}

TEST_F(Liggghts, TruncatedGzipFile) {
    std::string big = atoms();
    writeGz(file("atoms.dump.gz"), big);
    const auto size = std::filesystem::file_size(file("atoms.dump.gz"));
    std::filesystem::resize_file(file("atoms.dump.gz"), size - 12);
    opts_.atomsPath = file("atoms.dump.gz");
    EXPECT_THROW(importer::readLiggghts(opts_), ImportError);
}

TEST_F(Liggghts, MissingAtomColumn) {
    writeText(file("atoms.dump"), header(100, 1, "ATOMS", "id type x y z vx vy vz") + "1 1 0 0 0 0 0 0\n");
    expectError(file("atoms.dump") + ":9", "missing column 'radius'");
}

TEST_F(Liggghts, NonNumericField) {
    std::string text = pairs();
    text.replace(text.find("-2e-3"), 5, "-2e-x");
    writeText(file("pairs.dump"), text);
    expectError(file("pairs.dump") + ":10", "column 10 (c_pgl[10]): not a finite number: '-2e-x'");
}

TEST_F(Liggghts, NonFiniteField) {
    std::string text = atoms();
    text.replace(text.find("9.5e-4 0 5e-4"), 6, "nan");
    writeText(file("atoms.dump"), text);
    expectError(file("atoms.dump") + ":11", "not a finite number: 'nan'");
}

TEST_F(Liggghts, WrongFieldCount) {
    writeText(file("walls.dump"), header(100, 1, "ENTRIES", localCols("c_wgl", 19)) + "0 0 0\n");
    expectError(file("walls.dump") + ":10", "expected 19 fields, found 3");
}

TEST_F(Liggghts, MoreRowsThanDeclared) {
    writeText(file("pairs.dump"), header(100, 1, "ENTRIES", localCols("c_pgl", 22)) + kPairRows);
    expectError(file("pairs.dump") + ":11", "more rows than 1 (NUMBER OF ENTRIES)");
}

TEST_F(Liggghts, FewerRowsThanDeclaredBeforeTheNextSnapshot) {
    writeText(file("atoms.dump"), header(100, 4, "ATOMS", "id type x y z radius vx vy vz omegax omegay omegaz") +
                                      kAtomRows + atoms(200));
    expectError(file("atoms.dump") + ":13", "expected 4 rows (NUMBER OF ATOMS), found 3 before this line");
}

TEST_F(Liggghts, TimestepsDiffer) {
    writeText(file("walls.dump"), walls(101));
    expectError(file("walls.dump") + ":2", "timestep 101 differs from the atoms dump's 100 (" + file("atoms.dump") + ":2)");
}

TEST_F(Liggghts, UnknownIdInPairs) {
    std::string text = pairs();
    text.replace(text.find(" 1 3 0 "), 7, " 1 9 0 ");
    writeText(file("pairs.dump"), text);
    expectError(file("pairs.dump") + ":11", "id2 9 is not in the atoms dump");
}

TEST_F(Liggghts, UnknownIdInWalls) {
    std::string text = walls();
    text.replace(text.find(" 0 1 1 "), 7, " 0 1 4 ");
    writeText(file("walls.dump"), text);
    expectError(file("walls.dump") + ":10", "particle id 4 is not in the atoms dump");
}

TEST_F(Liggghts, NonIntegerId) {
    std::string text = atoms();
    text.replace(text.find("\n2 1 "), 5, "\n2.5 1 ");
    writeText(file("atoms.dump"), text);
    expectError(file("atoms.dump") + ":11", "not a valid id");
}

TEST_F(Liggghts, DuplicateAtom) {
    std::string text = atoms();
    text.replace(text.find("\n3 1 "), 5, "\n2 1 ");
    writeText(file("atoms.dump"), text);
    expectError(file("atoms.dump") + ":12", "atom id 2 appears twice (first at line 11)");
}

TEST_F(Liggghts, DuplicateContact) {
    // the second row repeats the pair of the first, seen from particle 2
    writeText(file("pairs.dump"), header(100, 2, "ENTRIES", localCols("c_pgl", 22)) +
                                      std::string(kPairRows).substr(0, std::string(kPairRows).find('\n') + 1) +
                                      "9.5e-4 0 5e-4 0 0 5e-4 2 1 0 2e-3 0 0 2e-3 0 0 0 0 0 5e-5 4.75e-4 0 5e-4\n");
    expectError(file("pairs.dump") + ":11", "contact (2, 1) listed twice (first at line 10)");
}

TEST_F(Liggghts, UnknownColumnCount) {
    writeText(file("pairs.dump"), header(100, 0, "ENTRIES", localCols("c_pgl", 14)));
    expectError(file("pairs.dump") + ":9", "cannot tell the meaning of 14 columns");
}

TEST_F(Liggghts, WrongItemOrder) {
    writeText(file("walls.dump"), "ITEM: TIMESTEP\n100\nITEM: BOX BOUNDS ff ff ff\n");
    expectError(file("walls.dump") + ":3", "expected 'ITEM: NUMBER OF ENTRIES'");
}

TEST_F(Liggghts, BinaryGarbage) {
    writeText(file("atoms.dump"), std::string("ITEM: TIMESTEP\n1\0\0\n", 19));
    expectError(file("atoms.dump") + ":2", "NUL byte");
}

} // namespace
