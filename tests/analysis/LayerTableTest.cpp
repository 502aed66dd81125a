// SPDX-License-Identifier: MIT
// LayerAnalysis + LayerTable: JSON structure (analysis/README.md, "JSON output") and CSV layout; absent metrics are
// absent keys / columns; the JSON reader as the writer's inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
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

// Reference: the JSON structure of analysis/README.md, "JSON output", layer 1 on top; values are the hand network's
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

namespace {
//! The hand network with a linear /fluid pressure profile over its 2 m (i = 1) and no discharge.
snapshot::Snapshot handNetworkWithFluid() {
    auto s = fixtures::makeHandNetwork();
    snapshot::Fluid f;
    f.profileZ = {0.0, 2.0};
    f.pressure = {1000.0 * 9.81 * 2.0, 0.0};
    f.dischargeVelocity = {0.0, 0.0};
    s.fluid = f;
    return s;
}
} // namespace

// Reference: only the requested metrics are computed; B_R appears with a reference (0 % against
// itself), i_hyd with /fluid.
TEST(LayerTable, OnlyRequestedAndAvailableMetrics) {
    const auto s = handNetworkWithFluid();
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

namespace {
//! A table with every kind of field: all metrics with a reference and /fluid (sliding rows, sigma,
//! Z_cdf, B_R, i_hyd, d50/d85/S2), NaN values (written as null), an empty layer (no d_max) and a
//! second snapshot along x with only some metrics (absent keys).
LayerTable fullTable() {
    auto s = handNetworkWithFluid();
    s.time = 0.125;
    LayerTable t = analyse(s, MetricSet{}, &s);
    auto& l2 = t.snapshots[0].layers[1];
    l2.e = std::nan("");
    l2.Zcdf->push_back(std::nan(""));
    l2.sliding->ScWeak = std::nan("");
    (*l2.sigma)[3] = std::numeric_limits<double>::infinity();
    t.snapshots[0].S2 = std::nan("");
    LayerAnalysis::Params p;
    p.layers.layers = 3;
    p.layers.axis = 0;
    p.metrics = MetricSet::parse("z,si");
    SnapshotRow x = LayerAnalysis(p).compute(s, "along x.h5");
    x.layers[2].Np = 0;
    x.layers[2].dMax.reset();
    x.time = std::nan("");
    t.snapshots.push_back(x);
    return t;
}
} // namespace

// Reference: readJson is the inverse of writeJson: write, read, write gives the same bytes (nlohmann
// writes doubles as shortest round-trip strings and parses them back exactly, so exact equality is
// the right expectation); null reads as NaN, absent keys as empty optionals.
TEST(LayerTable, JsonRoundTrip) {
    std::ostringstream first, second;
    fullTable().writeJson(first);
    std::istringstream is(first.str());
    const LayerTable back = LayerTable::readJson(is, "series.json");
    back.writeJson(second);
    EXPECT_EQ(second.str(), first.str());
    ASSERT_EQ(back.snapshots.size(), 2u);
    const auto& l2 = back.snapshots[0].layers[1];
    EXPECT_TRUE(std::isnan(*l2.e));
    EXPECT_TRUE(std::isnan(l2.Zcdf->back()));
    EXPECT_TRUE(std::isnan((*l2.sigma)[3])); // infinity is written as null too
    EXPECT_TRUE(l2.BR && l2.iHyd && back.snapshots[0].d50);
    const auto& x = back.snapshots[1];
    EXPECT_EQ(x.axis, 0);
    EXPECT_TRUE(std::isnan(x.time));
    EXPECT_FALSE(x.layers[2].dMax);
    EXPECT_FALSE(x.layers[0].Ms || x.layers[0].sigma || x.layers[0].R || x.S2);
    EXPECT_TRUE(x.layers[0].sliding && x.layers[0].Zcdf && x.d50);
    std::ostringstream csv1, csv2;
    fullTable().writeCsv(csv1);
    back.writeCsv(csv2);
    EXPECT_EQ(csv2.str(), csv1.str());
}

// Reference: bad documents are std::invalid_argument naming the source and what is wrong, never a crash.
TEST(LayerTable, ReadJsonRejectsBadInput) {
    std::ostringstream good;
    fullTable().writeJson(good);
    auto edited = [&](const std::function<void(Json&)>& edit) {
        Json j = Json::parse(good.str());
        edit(j);
        return j.dump();
    };
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"not json at all", "not JSON"},
        {"", "not JSON"},
        {"{\"schema\": 1e400, \"snapshots\": []}", "not JSON (number overflow"},
        {"[1, 2]", "expected an object"},
        {"{\"snapshots\": []}", "missing key \"schema\""},
        {edited([](Json& j) { j["schema"] = 2; }), "schema: 2 is not supported"},
        {edited([](Json& j) { j.erase("snapshots"); }), "missing key \"snapshots\""},
        {edited([](Json& j) { j["snapshots"] = 3; }), "snapshots: expected an array, got number"},
        {edited([](Json& j) { j["snapshots"][0]["file"] = 3; }), "snapshots[0].file: expected a string"},
        {edited([](Json& j) { j["snapshots"][1].erase("layers"); }), "snapshots[1]: missing key \"layers\""},
        {edited([](Json& j) { j["snapshots"][0]["axis"] = "w"; }), "snapshots[0].axis: 'w' is not x, y or z"},
        {edited([](Json& j) { j["snapshots"][0]["layers"][1].erase("z_min"); }),
         "snapshots[0].layers[1]: missing key \"z_min\""},
        {edited([](Json& j) { j["snapshots"][0]["layers"][0]["N_p"] = -1; }),
         "snapshots[0].layers[0].N_p: expected a non-negative integer"},
        {edited([](Json& j) { j["snapshots"][0]["layers"][0]["Z"] = "4"; }),
         "snapshots[0].layers[0].Z: expected a number or null, got string"},
        {edited([](Json& j) { j["snapshots"][0]["layers"][0]["layer"] = 0; }), "layer number 0 out of range"},
        {edited([](Json& j) { j["snapshots"][0]["bed"].erase("N_weak"); }), "snapshots[0].bed: missing key \"N_weak\""},
        {edited([](Json& j) { j["snapshots"][0]["bed"]["Si_hist"][0] = 0.5; }), "snapshots[0].bed.Si_hist[]"},
        {edited([](Json& j) { j["snapshots"][0]["bed"]["sigma"].erase("yz"); }),
         "snapshots[0].bed.sigma: missing key \"yz\""},
    };
    for (const auto& [text, message] : cases) {
        std::istringstream is(text);
        try {
            LayerTable::readJson(is, "prior.json");
            ADD_FAILURE() << "accepted: " << text.substr(0, 80);
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind("prior.json: ", 0), 0u) << what;
            EXPECT_NE(what.find(message), std::string::npos) << what;
        }
    }
}

// Reference: a row of the same analysis passes checkLayers; bounds off by 1e-12 of the bed height
// (2 m) pass, 1e-6 fail naming the layer; another axis or layer count fails; without a reference or
// a given floor and top only axis and count are checked.
TEST(LayerAnalysis, CheckLayersOfAPriorRow) {
    const auto s = fixtures::makeHandNetwork();
    LayerAnalysis::Params p;
    p.layers.layers = 2;
    LayerAnalysis a(p);
    a.setReference(s);
    const SnapshotRow row = a.compute(s, "hand.h5");
    EXPECT_NO_THROW(a.checkLayers(row));
    auto moved = row;
    moved.layers[1].zMax += 2e-12;
    EXPECT_NO_THROW(a.checkLayers(moved));
    moved.layers[1].zMax += 2e-6;
    try {
        a.checkLayers(moved);
        ADD_FAILURE() << "accepted moved bounds";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()).rfind("layer 2: bounds [0, 1.000002", 0), 0u) << e.what();
    }
    auto bed = row;
    bed.bed.zMin = -0.5;
    EXPECT_THROW(a.checkLayers(bed), std::invalid_argument);
    auto axis = row;
    axis.axis = 0;
    EXPECT_THROW(a.checkLayers(axis), std::invalid_argument);
    auto fewer = row;
    fewer.layers.pop_back();
    EXPECT_THROW(a.checkLayers(fewer), std::invalid_argument);
    EXPECT_NO_THROW(LayerAnalysis(p).checkLayers(moved)); // bounds from each snapshot: not checked
    p.layers.floor = 0.0;
    p.layers.top = 2.0;
    EXPECT_THROW(LayerAnalysis(p).checkLayers(moved), std::invalid_argument);
    EXPECT_NO_THROW(LayerAnalysis(p).checkLayers(row));
}
