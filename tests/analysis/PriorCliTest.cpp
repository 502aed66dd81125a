// SPDX-License-Identifier: MIT
// `fluidise analyse --prior SERIES.json`: rows of snapshots whose files are gone come from an earlier
// run's JSON; the outputs are those of a run that read every snapshot; bad priors are bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "Fixtures.hpp"
#include "RunCli.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Json = nlohmann::json;

namespace {

//! A scratch folder with four stages of the hand network: forces 1, 0.6, 0.3, 0.01 of the first
//! stage's, the top row raised by 0.05 per stage (the bed expands: its own bounds differ from the
//! reference's) and a linear /fluid profile of gradient 0.5, 0.8, 1.0, 1.2 (i_hyd, the trend onset).
class PriorCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("fluidise-prior-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const double scale[4] = {1.0, 0.6, 0.3, 0.01}, gradient[4] = {0.5, 0.8, 1.0, 1.2};
        for (int k = 0; k < 4; ++k) {
            auto s = fixtures::makeHandNetwork();
            for (auto* f : {&s.contacts.forceNormal, &s.contacts.forceTangential})
                for (auto& v : *f)
                    for (auto& x : v) x *= scale[k];
            for (std::size_t p = 3; p < 6; ++p) s.particles.position[p][2] += 0.05 * k;
            snapshot::Fluid fl;
            fl.profileZ = {0.0, 2.0};
            fl.pressure = {1000.0 * 9.81 * 2.0 * gradient[k], 0.0};
            fl.dischargeVelocity = {0.0, 0.0};
            s.fluid = fl;
            s.time = 0.5 * k;
            snapshot::writeSnapshot(path(stage(k)), s);
        }
    }
    void TearDown() override { fs::remove_all(dir_); }
    static std::string stage(int k) { return "stage" + std::to_string(k) + ".h5"; }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    clitest::Result fluidise(const std::string& args) const { return clitest::run(args, dir_.string()); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    fs::path dir_;
};

const std::string kSeries = "analyse stage0.h5 stage1.h5 stage2.h5 stage3.h5 --layers 2 --reference stage0.h5";

} // namespace

// Reference: the outputs of a run that read all four snapshots. nlohmann writes doubles as shortest
// round-trip strings and reads them back exactly, and the CSV prints the same doubles, so the outputs
// with --prior must be byte-identical (including the --critical onset and the REV warnings on stderr).
TEST_F(PriorCli, GoneSnapshotsFromThePriorGiveTheSameOutputs) {
    const auto full = fluidise(kSeries + " --critical -o series.json");
    ASSERT_EQ(full.code, 0) << full.err;
    ASSERT_EQ(fluidise(kSeries + " -o series.csv").code, 0);
    const std::string json = clitest::slurp(path("series.json")), csv = clitest::slurp(path("series.csv"));
    const Json bed = Json::parse(json)["critical"]["bed"];
    ASSERT_FALSE(bed["sigma_ratio"].is_null()); // the onset is in the series: the comparison means something
    ASSERT_FALSE(bed["trend"].is_null());

    fs::remove(path("stage1.h5"));
    fs::remove(path("stage2.h5"));
    EXPECT_EQ(fluidise(kSeries + " --critical -o again.json").code, 1); // they are really gone
    const auto prior = fluidise(kSeries + " --critical --prior series.json -o again.json");
    ASSERT_EQ(prior.code, 0) << prior.err;
    EXPECT_EQ(clitest::slurp(path("again.json")), json);
    EXPECT_EQ(prior.err, full.err);
    ASSERT_EQ(fluidise(kSeries + " --prior series.json -o again.csv").code, 0);
    EXPECT_EQ(clitest::slurp(path("again.csv")), csv);

    // the prior may be the output: the series grows by one stage per run
    ASSERT_EQ(fluidise(kSeries + " --critical --prior series.json -o series.json").code, 0);
    EXPECT_EQ(clitest::slurp(path("series.json")), json);
}

// Reference: the error contract of the CLI (exit 1 = bad input, the message names the file and, for
// a mismatch, the snapshot and the layer).
TEST_F(PriorCli, BadPriorsAreBadInput) {
    write("junk.json", "this is not JSON\n");
    auto r = fluidise(kSeries + " --prior junk.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("junk.json: not JSON"));

    write("empty.json", "{\"schema\": 1}\n");
    r = fluidise(kSeries + " --prior empty.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("empty.json: missing key \"snapshots\""));

    r = fluidise(kSeries + " --prior nothere.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("nothere.json: cannot open"));

    // made against another reference (stage3's bed is 0.15 higher): other slab bounds
    ASSERT_EQ(fluidise("analyse stage0.h5 stage1.h5 --layers 2 --reference stage3.h5 -o other.json").code, 0);
    r = fluidise(kSeries + " --prior other.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("other.json: snapshot stage0.h5: layer 1: bounds [1.075, 2.15] m, not the "
                                 "reference's [1, 2] m"));
    r = fluidise("analyse stage0.h5 --layers 3 --reference stage0.h5 --prior other.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("other.json: snapshot stage0.h5: 2 layers, not 3"));
    r = fluidise(kSeries + " --axis x --prior other.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("other.json: snapshot stage0.h5: layered along z, not along x"));

    // a snapshot in neither the prior nor on disk: the snapshot reader's error
    ASSERT_EQ(fluidise(kSeries + " -o series.json").code, 0);
    r = fluidise(kSeries + " stage9.h5 --prior series.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.err, HasSubstr("stage9.h5"));
    EXPECT_THAT(r.err, HasSubstr("cannot open"));
}
