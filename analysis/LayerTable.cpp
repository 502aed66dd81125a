// SPDX-License-Identifier: MIT
#include "LayerTable.hpp"

#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

namespace analysis {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

void put(Json& j, const char* key, const std::optional<double>& v) {
    if (v) j[key] = number(*v);
}

Json rowJson(const LayerRow& r, bool isBed) {
    Json j;
    if (!isBed) j["layer"] = r.layer;
    j["z_min"] = r.zMin;
    j["z_max"] = r.zMax;
    j["N_p"] = r.Np;
    put(j, "d_max", r.dMax);
    put(j, "N_c", r.Nc);
    put(j, "Z", r.Z);
    put(j, "Z_d50", r.Zd50);
    put(j, "Z_d85", r.Zd85);
    put(j, "Z50", r.Z50);
    put(j, "Z_in_layer", r.ZinLayer);
    if (r.Zcdf) j["Z_cdf"] = *r.Zcdf;
    put(j, "Ms", r.Ms);
    put(j, "Sc", r.Sc);
    if (r.sliding) {
        const auto& s = *r.sliding;
        j["Si_mean"] = number(s.SiMean);
        j["Si_max"] = number(s.SiMax);
        j["N_strong"] = s.strong;
        j["N_weak"] = s.weak;
        j["Sc_strong"] = number(s.ScStrong);
        j["Sc_weak"] = number(s.ScWeak);
        j["Si_hist"] = s.histogram;
    }
    put(j, "R", r.R);
    put(j, "B_R", r.BR);
    if (r.sigma) {
        const auto& s = *r.sigma;
        j["sigma"] = Json{{"xx", number(s[0])}, {"yy", number(s[1])}, {"zz", number(s[2])},
                          {"xy", number(s[3])}, {"xz", number(s[4])}, {"yz", number(s[5])}};
    }
    put(j, "K", r.K);
    put(j, "e", r.e);
    put(j, "i_hyd", r.iHyd);
    return j;
}

Json crossingJson(const std::optional<Crossing>& c) {
    if (!c) return nullptr;
    Json j;
    j["stage"] = c->stage;
    j["file"] = c->file;
    j["stage_interp"] = number(c->stageInterp);
    j["time"] = number(c->time);
    if (c->iHyd) j["i_hyd"] = number(*c->iHyd);
    if (c->sigmaRatio) j["sigma_ratio"] = number(*c->sigmaRatio);
    return j;
}

Json onsetJson(const GroupOnset& o) {
    Json j;
    if (o.layer > 0) j["layer"] = o.layer;
    j["R"] = crossingJson(o.R);
    j["Ms"] = crossingJson(o.Ms);
    j["sigma_ratio"] = crossingJson(o.sigma);
    if (o.trend) {
        Json t;
        t["stage"] = o.trend->stage;
        t["file"] = o.trend->file;
        t["i_cr"] = o.trend->iCr ? number(*o.trend->iCr) : Json(nullptr);
        t["points"] = o.trend->points;
        j["trend"] = std::move(t);
    } else {
        j["trend"] = nullptr;
    }
    return j;
}

//! A CSV column: its name and how to read it from a row (empty optional = absent).
struct Column {
    const char* name;
    std::function<std::optional<double>(const SnapshotRow&, const LayerRow&)> get;
};

std::vector<Column> allColumns() {
    auto f = [](std::optional<double> LayerRow::*m) {
        return [m](const SnapshotRow&, const LayerRow& r) { return r.*m; };
    };
    auto sl = [](double SlidingRow::*m) {
        return [m](const SnapshotRow&, const LayerRow& r) {
            return r.sliding ? std::optional<double>((*r.sliding).*m) : std::nullopt;
        };
    };
    auto cnt = [](std::size_t SlidingRow::*m) {
        return [m](const SnapshotRow&, const LayerRow& r) {
            return r.sliding ? std::optional<double>(static_cast<double>((*r.sliding).*m)) : std::nullopt;
        };
    };
    auto sg = [](int c) {
        return [c](const SnapshotRow&, const LayerRow& r) {
            return r.sigma ? std::optional<double>((*r.sigma)[c]) : std::nullopt;
        };
    };
    auto bedOnly = [](std::optional<double> SnapshotRow::*m) {
        return [m](const SnapshotRow& s, const LayerRow& r) { return r.layer == 0 ? s.*m : std::nullopt; };
    };
    return {{"d_max", f(&LayerRow::dMax)}, {"N_c", f(&LayerRow::Nc)},       {"Z", f(&LayerRow::Z)},
            {"Z_d50", f(&LayerRow::Zd50)},   {"Z_d85", f(&LayerRow::Zd85)},
            {"Z50", f(&LayerRow::Z50)},      {"Z_in_layer", f(&LayerRow::ZinLayer)},      {"d50", bedOnly(&SnapshotRow::d50)},
            {"d85", bedOnly(&SnapshotRow::d85)}, {"Ms", f(&LayerRow::Ms)},
            {"Sc", f(&LayerRow::Sc)},        {"Si_mean", sl(&SlidingRow::SiMean)},
            {"Si_max", sl(&SlidingRow::SiMax)}, {"N_strong", cnt(&SlidingRow::strong)},
            {"N_weak", cnt(&SlidingRow::weak)}, {"Sc_strong", sl(&SlidingRow::ScStrong)},
            {"Sc_weak", sl(&SlidingRow::ScWeak)}, {"R", f(&LayerRow::R)},
            {"B_R", f(&LayerRow::BR)},       {"sigma_xx", sg(0)},
            {"sigma_yy", sg(1)},             {"sigma_zz", sg(2)},
            {"sigma_xy", sg(3)},             {"sigma_xz", sg(4)},
            {"sigma_yz", sg(5)},             {"K", f(&LayerRow::K)},
            {"e", f(&LayerRow::e)},          {"S2", bedOnly(&SnapshotRow::S2)},
            {"i_hyd", f(&LayerRow::iHyd)}};
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace

void LayerTable::writeCsv(std::ostream& os) const {
    // keep the columns present in any row
    std::vector<Column> cols;
    for (auto& c : allColumns()) {
        bool present = false;
        for (const auto& s : snapshots) {
            present = present || c.get(s, s.bed).has_value();
            for (const auto& l : s.layers) present = present || c.get(s, l).has_value();
        }
        if (present) cols.push_back(std::move(c));
    }
    os << "file,time,layer,z_min,z_max,N_p";
    for (const auto& c : cols) os << ',' << c.name;
    os << '\n';
    std::ostringstream num;
    num << std::setprecision(std::numeric_limits<double>::max_digits10);
    auto fmt = [&](double v) {
        if (!std::isfinite(v)) return std::string();
        num.str("");
        num << v;
        return num.str();
    };
    for (const auto& s : snapshots) {
        auto line = [&](const LayerRow& r) {
            os << csvField(s.file) << ',' << fmt(s.time) << ',' << (r.layer == 0 ? std::string("bed") : std::to_string(r.layer))
               << ',' << fmt(r.zMin) << ',' << fmt(r.zMax) << ',' << r.Np;
            for (const auto& c : cols) {
                const auto v = c.get(s, r);
                os << ',' << (v ? fmt(*v) : std::string());
            }
            os << '\n';
        };
        for (const auto& l : s.layers) line(l);
        line(s.bed);
    }
}

void LayerTable::writeJson(std::ostream& os) const {
    Json root;
    root["schema"] = 1;
    root["snapshots"] = Json::array();
    for (const auto& s : snapshots) {
        Json js;
        js["file"] = s.file;
        js["time"] = number(s.time);
        js["axis"] = std::string(1, static_cast<char>('x' + s.axis));
        Json bed = rowJson(s.bed, true);
        if (s.d50) bed["d50"] = number(*s.d50);
        if (s.d85) bed["d85"] = number(*s.d85);
        if (s.S2) bed["S2"] = number(*s.S2);
        js["bed"] = std::move(bed);
        js["layers"] = Json::array();
        for (const auto& l : s.layers) js["layers"].push_back(rowJson(l, false));
        root["snapshots"].push_back(std::move(js));
    }
    if (critical) {
        Json c;
        const auto& p = critical->getParams();
        c["thresholds"] = Json{{"R", p.R}, {"Ms", p.Ms}, {"sigma_ratio", p.sigmaRatio},
                             {"trend_fit_below", p.fitBelow}};
        c["bed"] = onsetJson(critical->getBed());
        c["layers"] = Json::array();
        for (const auto& o : critical->getLayers()) c["layers"].push_back(onsetJson(o));
        root["critical"] = std::move(c);
    }
    os << root.dump(2) << '\n';
}

} // namespace analysis
