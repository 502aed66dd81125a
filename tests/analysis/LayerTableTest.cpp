// SPDX-License-Identifier: MIT
// LayerAnalysis + LayerTable: JSON structure (issue #2 section 5) and CSV layout; absent metrics are
// absent keys / columns.
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "Fixtures.hpp"
#include "LayerAnalysis.hpp"

using namespace analysis;
using Json = nlohmann::json;

namespace {
LayerTable analyse(const snapshot::Snapshot& s, MetricSet m, const snapshot::Snapshot* ref = nullptr) {
    LayerAnalysis::Params p;
    p.layers.layers = 2;
    p.metrics = m;
    LayerAnalysis a(p);
    if (ref) a.setReference(*ref);
    LayerTable t;
    t.snapshots.push_back(a.compute(s, "hand.h5"));
    return t;
}
} // namespace

// Reference: the JSON structure of issue #2 section 5, layer 1 on top; values are the hand network's
// (HandNetworkTest): Z 7/3, N_c 3.5. Keys of absent inputs (B_R without reference, i_hyd without
// /fluid) are absent.
TEST(LayerTable, JsonStructure) {
    const auto s = fixtures::makeHandNetwork();
    std::ostringstream os;
    analyse(s, MetricSet{}).writeJson(os);
    const Json j = Json::parse(os.str());
    EXPECT_EQ(j["schema"], 1);
    ASSERT_EQ(j["snapshots"].size(), 1u);
    const auto& snap = j["snapshots"][0];
    EXPECT_EQ(snap["file"], "hand.h5");
    EXPECT_EQ(snap["time"], 0.0);
    ASSERT_EQ(snap["layers"].size(), 2u);
    const auto& l1 = snap["layers"][0];
    EXPECT_EQ(l1["layer"], 1);
    EXPECT_EQ(l1["z_min"], 1.0);
    EXPECT_EQ(l1["z_max"], 2.0);
    EXPECT_EQ(l1["N_p"], 3);
    EXPECT_EQ(l1["N_c"], 3.5);
    EXPECT_DOUBLE_EQ(l1["Z"].get<double>(), 7.0 / 3.0);
    for (const char* key : {"Z_d50", "Z_d85", "Z50", "Ms", "Sc", "R", "K", "e", "Si_hist", "Z_cdf"})
        EXPECT_TRUE(l1.contains(key)) << key;
    for (const char* key : {"xx", "yy", "zz", "xy", "xz", "yz"}) EXPECT_TRUE(l1["sigma"].contains(key)) << key;
    EXPECT_FALSE(l1.contains("B_R"));
    EXPECT_FALSE(l1.contains("i_hyd"));
    EXPECT_EQ(snap["layers"][1]["layer"], 2);
    const auto& bed = snap["bed"];
    EXPECT_EQ(bed["N_c"], 7.0);
    EXPECT_TRUE(bed.contains("S2"));
    EXPECT_TRUE(bed.contains("d50"));
    EXPECT_FALSE(j.contains("critical"));
}

// Reference: only the requested metrics are computed; B_R appears with a reference (0 % against
// itself), i_hyd with /fluid.
TEST(LayerTable, OnlyRequestedAndAvailableMetrics) {
    auto s = fixtures::makeHandNetwork();
    snapshot::Fluid f;
    f.profileZ = {0.0, 2.0};
    f.pressure = {1000.0 * 9.81 * 2.0, 0.0};
    f.dischargeVelocity = {0.0, 0.0};
    s.fluid = f;
    std::ostringstream os;
    analyse(s, MetricSet::parse("ms,br,ihyd"), &s).writeJson(os);
    const Json l1 = Json::parse(os.str())["snapshots"][0]["layers"][0];
    EXPECT_TRUE(l1.contains("Ms"));
    EXPECT_EQ(l1["B_R"], 0.0);
    EXPECT_NEAR(l1["i_hyd"].get<double>(), 1.0, 1e-12); // linear profile, i = 1
    for (const char* key : {"Z", "Sc", "R", "sigma", "e", "N_c"}) EXPECT_FALSE(l1.contains(key)) << key;
    EXPECT_THROW(MetricSet::parse("z,bogus"), std::invalid_argument);
}

// Reference: CSV = header + n_L layer rows + one "bed" row per snapshot; columns only for computed
// metrics; the first columns are file,time,layer,z_min,z_max,N_p,d_max (the hand network's spheres: d = 1).
TEST(LayerTable, CsvLayout) {
    const auto s = fixtures::makeHandNetwork();
    std::ostringstream os;
    analyse(s, MetricSet::parse("z,stress")).writeCsv(os);
    std::istringstream is(os.str());
    std::vector<std::string> lines;
    for (std::string line; std::getline(is, line);) lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].rfind("file,time,layer,z_min,z_max,N_p,d_max,N_c,Z,Z_d50,Z_d85,Z50,Z_in_layer,d50,d85,sigma_xx", 0), 0u)
        << lines[0];
    EXPECT_EQ(lines[0].find("Ms"), std::string::npos);
    EXPECT_EQ(lines[1].rfind("hand.h5,0,1,1,2,3,1,3.5,", 0), 0u) << lines[1];
    EXPECT_EQ(lines[3].rfind("hand.h5,0,bed,0,2,6,1,7,", 0), 0u) << lines[3];
}
