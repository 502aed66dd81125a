// SPDX-License-Identifier: MIT
// `fluidise export`: the files it writes, the .pvd series, and the contract shared with `analyse`
// (exit 0 / 2 bad usage / 1 bad input, messages naming the file, nothing written on failure).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "Fixtures.hpp"
#include "RunCli.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

//! A scratch folder with the hand network at t = 0 (a.h5) and t = 1.5 without its contact P1-P4 (b.h5).
class ExportCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("fluidise-export-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        auto a = fixtures::makeHandNetwork();
        snapshot::writeSnapshot(path("a.h5"), a);
        auto b = a;
        b.time = 1.5;
        for (auto& x : b.contacts.forceNormal[2]) x = -x; // P1-P4 now tensile: broken against a.h5
        snapshot::writeSnapshot(path("b.h5"), b);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    clitest::Result fluidise(const std::string& args) const { return clitest::run(args, dir_.string()); }
    //! Names of the files in folder \p sub of the scratch folder.
    std::set<std::string> filesIn(const std::string& sub) const {
        std::set<std::string> out;
        for (const auto& e : fs::directory_iterator(dir_ / sub)) out.insert(e.path().filename().string());
        return out;
    }
    fs::path dir_;
};

// Reference: the file list of analysis/README.md; the hand network has 6 grains and 10
// contact rows; the .pvd lists each file once at its snapshot's time (0 and 1.5 s).
TEST_F(ExportCli, WritesViewsAndSeries) {
    const auto r = fluidise("export a.h5 b.h5 --reference a.h5 --layers 2 -o vtk/out");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(filesIn("vtk/out"), (std::set<std::string>{"a_particles.vtu", "a_contacts.vtu", "b_particles.vtu",
                                                          "b_contacts.vtu", "series.pvd"}));
    const std::string pv = clitest::slurp(path("vtk/out/b_particles.vtu"));
    EXPECT_THAT(pv, HasSubstr("<Piece NumberOfPoints=\"6\" NumberOfCells=\"6\">"));
    EXPECT_THAT(pv, HasSubstr("Name=\"broken_contacts\""));
    EXPECT_THAT(clitest::slurp(path("vtk/out/b_contacts.vtu")), HasSubstr("<Piece NumberOfPoints=\"20\" NumberOfCells=\"10\">"));
    const std::string pvd = clitest::slurp(path("vtk/out/series.pvd"));
    std::regex entry("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"(\\d)\" file=\"([^\"]+)\"/>");
    std::vector<std::string> got;
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it)
        got.push_back((*it)[1].str() + " " + (*it)[2].str() + " " + (*it)[3].str());
    EXPECT_EQ(got, (std::vector<std::string>{"0 0 a_particles.vtu", "0 1 a_contacts.vtu", "1.5 0 b_particles.vtu",
                                             "1.5 1 b_contacts.vtu"}));
}

// Reference: /fluid/field present -> NAME_fluid.vti on the lattice (extent 0..n-1, origin, spacing as stored).
TEST_F(ExportCli, FluidFieldBecomesImageData) {
    auto s = fixtures::makeHandNetwork();
    s.fluid.emplace();
    snapshot::FluidField f;
    f.origin = {0.25, 0.125, 0.0625};
    f.spacing = 0.5;
    f.size = {6, 2, 4};
    f.velocity.assign(3 * f.cells(), 0.f);
    f.pressure.assign(f.cells(), 1.f);
    f.solidFraction.assign(f.cells(), 0.5f);
    s.fluid->field = f;
    snapshot::writeSnapshot(path("f.h5"), s);
    const auto r = fluidise("export f.h5 -o out");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(filesIn("out"), (std::set<std::string>{"f_particles.vtu", "f_contacts.vtu", "f_fluid.vti", "series.pvd"}));
    const std::string vti = clitest::slurp(path("out/f_fluid.vti"));
    EXPECT_THAT(vti, HasSubstr("<ImageData WholeExtent=\"0 5 0 1 0 3\" Origin=\"0.25 0.125 0.0625\" Spacing=\"0.5 0.5 0.5\">"));
    EXPECT_THAT(clitest::slurp(path("out/series.pvd")), HasSubstr("part=\"2\" file=\"f_fluid.vti\""));
}

// Reference: the error contract of analysis/README.md: exit 1 naming the file, no output at all
// (the folder is not created; an existing folder keeps its files as they were, no temporaries).
TEST_F(ExportCli, BadInputLeavesNothing) {
    {
        const auto size = fs::file_size(path("b.h5"));
        fs::copy_file(path("b.h5"), path("cut.h5"));
        fs::resize_file(path("cut.h5"), size / 2);
    }
    auto r = fluidise("export a.h5 cut.h5 -o new/deeper");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("cut.h5"));
    EXPECT_FALSE(fs::exists(path("new")));

    fs::create_directories(path("old"));
    std::ofstream(path("old/series.pvd")) << "old";
    r = fluidise("export a.h5 cut.h5 -o old");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(filesIn("old"), std::set<std::string>{"series.pvd"});
    EXPECT_EQ(clitest::slurp(path("old/series.pvd")), "old");

    r = fluidise("export a.h5 --reference missing.h5 -o old");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("missing.h5"));
    std::ofstream(path("plain")) << "x";
    r = fluidise("export a.h5 -o plain");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("plain: exists and is not a folder"));
}

// Reference: the usage contract (exit 2, message naming the option).
TEST_F(ExportCli, UsageErrorsExitWith2) {
    auto r = fluidise("export a.h5");
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr("-o DIR"));
    r = fluidise("export -o out");
    EXPECT_EQ(r.code, 2);
    r = fluidise("export a.h5 --layers 0 -o out");
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr("layers"));
    r = fluidise("export a.h5 --axis w -o out");
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr("--axis: 'w'"));
    r = fluidise("export a.h5 --z-range 1 0 -o out");
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr("--z-range"));
    fs::create_directories(path("sub"));
    fs::copy_file(path("a.h5"), path("sub/a.h5"));
    r = fluidise("export a.h5 sub/a.h5 -o out");
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr("would both export as a_*"));
    EXPECT_FALSE(fs::exists(path("out")));
    r = fluidise("export --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_THAT(r.out, HasSubstr("series.pvd"));
}

} // namespace
