// SPDX-License-Identifier: MIT
// The `fluidise` executable: exit codes (0 ok, 2 bad usage, 1 bad input), messages naming the file or
// parameter at fault, atomic outputs, and the JSON/CSV it writes for a hand-made snapshot.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "Fixtures.hpp"
#include "RunCli.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace fs = std::filesystem;
using clitest::run;
using Json = nlohmann::json;

namespace {

//! A scratch folder with the hand network as hand.h5 and three "stages" with weakening forces.
class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("fluidise-cli-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
        snapshot::writeSnapshot(path("hand.h5"), fixtures::makeHandNetwork());
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    clitest::Result fluidise(const std::string& args) const { return run(args, dir_.string()); }
    fs::path dir_;
};

} // namespace

// Reference: the exit-code contract of analysis/README.md (0 / 2 / 1).
TEST_F(Cli, UsageErrorsExitWith2) {
    EXPECT_EQ(fluidise("").code, 2);
    EXPECT_EQ(fluidise("frobnicate").code, 2);
    EXPECT_EQ(fluidise("analyse").code, 2);                          // no snapshot
    auto r = fluidise("analyse hand.h5 --layers 0");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("layers"), std::string::npos) << r.err;    // names the parameter
    r = fluidise("analyse hand.h5 --axis w");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--axis"), std::string::npos) << r.err;
    r = fluidise("analyse hand.h5 --metrics z,bogus");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
    EXPECT_EQ(fluidise("analyse hand.h5 --format xml").code, 2);
    EXPECT_EQ(fluidise("analyse hand.h5 --z-range 1").code, 2);     // needs two values
    EXPECT_EQ(fluidise("analyse hand.h5 --z-range 2 1").code, 2);   // top below floor
    EXPECT_EQ(fluidise("analyse hand.h5 --slide-tol 2").code, 2);
    EXPECT_EQ(fluidise("analyse hand.h5 --layers ten").code, 2);
    EXPECT_EQ(fluidise("analyse hand.h5 --no-such-option").code, 2);
    EXPECT_EQ(fluidise("info").code, 2);
    EXPECT_EQ(fluidise("convert").code, 2);
    EXPECT_EQ(fluidise("convert yade a b -o x.h5 --friction 0.3 --box 0 1 0 1 0 1").code, 2);
    r = fluidise("convert liggghts a.dump b.dump -o x.h5 --box 0 1 0 1 0 1"); // no --friction
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--friction"), std::string::npos) << r.err;
    EXPECT_EQ(fluidise("convert liggghts a.dump b.dump -o x.h5 --friction 0.3").code, 2); // no box
    EXPECT_EQ(fluidise("convert liggghts a.dump b.dump -o x.h5 --friction 0.3 --box 0 1 0 1 0 1 --walls-stl w.stl").code, 2);
    EXPECT_EQ(fluidise("convert liggghts a.dump b.dump -o x.h5 --friction 0.3 --box 0 1 0 1").code, 2);
}

// Reference: --help on every subcommand prints its usage on stdout and exits 0.
TEST_F(Cli, HelpOnEverySubcommand) {
    for (const char* cmd : {"--help", "analyse --help", "info --help", "convert --help"}) {
        const auto r = fluidise(cmd);
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_NE(r.out.find("usage: fluidise"), std::string::npos) << cmd << ": " << r.out;
    }
}

// Reference: a missing or malformed input is bad input (exit 1) and the message names the file; a
// failed run leaves no output file behind and an existing one untouched (atomic write).
TEST_F(Cli, BadInputExitsWith1AndWritesNothing) {
    auto r = fluidise("analyse missing.h5 -o out.csv");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("missing.h5"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.csv")));
    {
        std::ofstream junk(path("junk.h5"));
        junk << "this is not an HDF5 file\n";
        std::ofstream old(path("keep.json"));
        old << "old";
    }
    r = fluidise("analyse hand.h5 junk.h5 -o keep.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("junk.h5"), std::string::npos) << r.err;
    EXPECT_EQ(clitest::slurp(path("keep.json")), "old");
    for (const auto& e : fs::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
    r = fluidise("info junk.h5");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("junk.h5"), std::string::npos) << r.err;
    r = fluidise("convert liggghts nothere.dump nothere2.dump -o x.h5 --friction 0.3 --box -1 1 -1 1 0 1");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("nothere"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("x.h5")));
    // the bed top from --z-range below every grain: an empty bed is an input problem, not a crash
    r = fluidise("analyse hand.h5 --z-range 5 6 --metrics z");
    EXPECT_EQ(r.code, 0) << r.err; // empty layers are reported (N_p 0, undefined metrics empty)
}

// Reference: the hand network's answers (HandNetworkTest): Z = 7/3, Sc = 3/7, R = 5/12 per layer;
// JSON keys of analysis/README.md; B_R appears with --reference (0 % against itself); CSV has n_L + 1 rows.
TEST_F(Cli, AnalyseWritesJsonAndCsv) {
    auto r = fluidise("analyse hand.h5 --layers 2 -o out.json");
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = Json::parse(clitest::slurp(path("out.json")));
    EXPECT_EQ(j["schema"], 1);
    const auto& l1 = j["snapshots"][0]["layers"][0];
    EXPECT_EQ(l1["layer"], 1);
    EXPECT_DOUBLE_EQ(l1["Z"].get<double>(), 7.0 / 3.0);
    EXPECT_DOUBLE_EQ(l1["Sc"].get<double>(), 3.0 / 7.0);
    EXPECT_DOUBLE_EQ(l1["R"].get<double>(), 5.0 / 12.0);
    EXPECT_FALSE(l1.contains("B_R"));
    EXPECT_FALSE(l1.contains("i_hyd"));

    r = fluidise("analyse hand.h5 --layers 2 --reference hand.h5 --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(Json::parse(r.out)["snapshots"][0]["bed"]["B_R"], 0.0);

    r = fluidise("analyse hand.h5 hand.h5 --layers 2 --metrics z,r -o out.csv");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream is(clitest::slurp(path("out.csv")));
    int lines = 0;
    for (std::string line; std::getline(is, line);) ++lines;
    EXPECT_EQ(lines, 1 + 2 * 3); // header + 2 snapshots x (2 layers + bed)
}

// Reference: a three-stage series whose forces drop to 0.5 and 0.01 of the first stage's: the bed's
// sigma'/sigma'0 = 1, 0.5, 0.01 falls below 0.05 between stages 1 and 2 at t = 0.45/0.49
// (stage_interp 1 + 0.45/0.49). Tolerance 1e-9: the stress is a sum of products of the stored doubles.
TEST_F(Cli, CriticalOnsetOfASeries) {
    const double scale[3] = {1.0, 0.5, 0.01};
    for (int k = 0; k < 3; ++k) {
        auto s = fixtures::makeHandNetwork();
        for (auto& f : s.contacts.forceNormal)
            for (auto& v : f) v *= scale[k];
        for (auto& f : s.contacts.forceTangential)
            for (auto& v : f) v *= scale[k];
        s.time = k;
        snapshot::writeSnapshot(path("stage" + std::to_string(k) + ".h5"), s);
    }
    const auto r = fluidise("analyse stage0.h5 stage1.h5 stage2.h5 --layers 2 --critical");
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = Json::parse(r.out);
    ASSERT_TRUE(j.contains("critical"));
    const auto& bed = j["critical"]["bed"];
    ASSERT_FALSE(bed["sigma_ratio"].is_null());
    EXPECT_EQ(bed["sigma_ratio"]["stage"], 2);
    EXPECT_EQ(bed["sigma_ratio"]["file"], "stage2.h5");
    EXPECT_NEAR(bed["sigma_ratio"]["stage_interp"].get<double>(), 1.0 + 0.45 / 0.49, 1e-9);
    EXPECT_EQ(bed["R"]["stage"], 0); // R = 5/12 throughout: below 1 from the first stage on
    EXPECT_EQ(bed["R"]["stage_interp"], 0.0);
    EXPECT_EQ(j["critical"]["layers"].size(), 2u);
    EXPECT_EQ(fluidise("analyse stage0.h5 --critical --format csv").code, 2);
}

// Reference: info prints the counts of the hand network (6 particles, 10 contacts of which 1 wall,
// 7 compressive particle-particle) and exits 0.
TEST_F(Cli, InfoPrintsCounts) {
    const auto r = fluidise("info hand.h5");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("particles: 6"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wall 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("compressive particle-particle 7"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fluid: absent"), std::string::npos) << r.out;
}

// Reference: the REV rule of Haq et al. (2023, section 3.2), every slab at least 2 d_max thick. A
// simple-cubic bed of 8 layers of unit spheres (d_max = 1, bed top 8) cut into 8 slabs of 1 (< 2 d_max)
// warns on stderr, naming the thickness and d_max, and still exits 0 with its output; 4 slabs of exactly
// 2 d_max do not warn. A series repeats the warning once, then counts the repeats.
TEST_F(Cli, ThinSlabsWarnTheRevRule) {
    snapshot::writeSnapshot(path("sc.h5"), fixtures::makeLattice(fixtures::Lattice::SC, 3, 8, 0.5, false));
    auto r = fluidise("analyse sc.h5 --layers 8 -o thin.json");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(path("thin.json")));
    EXPECT_NE(r.err.find("warning: sc.h5: 8 of 8 slabs"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1000 mm thick, thinner than 2 d_max = 2000 mm"), std::string::npos) << r.err;
    r = fluidise("analyse sc.h5 --layers 4 -o thick.json");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    const Json j = Json::parse(clitest::slurp(path("thick.json")));
    EXPECT_DOUBLE_EQ(j["snapshots"][0]["layers"][0]["d_max"].get<double>(), 1.0); // largest grain of the slab
    r = fluidise("analyse sc.h5 sc.h5 sc.h5 --layers 8 -o series.json");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("the same slabs in 2 more snapshot(s)"), std::string::npos) << r.err;
}
