// SPDX-License-Identifier: MIT
#include "LayerTable.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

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

//! Reads writeJson's document back; every error names the source, the place in the document
//! (e.g. "snapshots[2].layers[0].z_min") and what is wrong.
class JsonReader {
public:
    explicit JsonReader(const std::string& source) : source_(source) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw std::invalid_argument(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
    }
    const Json& need(const Json& obj, const std::string& where, const char* key) const {
        const auto it = obj.find(key);
        if (it == obj.end()) fail(where, std::string("missing key \"") + key + "\"");
        return *it;
    }
    void expect(bool ok, const Json& v, const std::string& where, const char* what) const {
        if (!ok) fail(where, std::string("expected ") + what + ", got " + v.type_name());
    }
    const Json& object(const Json& v, const std::string& where) const {
        expect(v.is_object(), v, where, "an object");
        return v;
    }
    const Json& array(const Json& v, const std::string& where) const {
        expect(v.is_array(), v, where, "an array");
        return v;
    }
    //! A number; null is NaN (number() writes NaN and infinities as null).
    double real(const Json& v, const std::string& where) const {
        if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
        expect(v.is_number(), v, where, "a number or null");
        return v.get<double>();
    }
    std::size_t count(const Json& v, const std::string& where) const {
        expect(v.is_number_unsigned(), v, where, "a non-negative integer");
        return v.get<std::size_t>();
    }
    std::string string(const Json& v, const std::string& where) const {
        expect(v.is_string(), v, where, "a string");
        return v.get<std::string>();
    }
    double real(const Json& obj, const std::string& where, const char* key) const {
        return real(need(obj, where, key), where + "." + key);
    }
    std::size_t count(const Json& obj, const std::string& where, const char* key) const {
        return count(need(obj, where, key), where + "." + key);
    }
    void optional(const Json& obj, const std::string& where, const char* key, std::optional<double>& out) const {
        if (obj.contains(key)) out = real(obj, where, key);
    }

    //! The inverse of rowJson.
    LayerRow row(const Json& j, const std::string& where, bool isBed) const {
        object(j, where);
        LayerRow r;
        if (!isBed) {
            const std::size_t layer = count(j, where, "layer");
            if (layer < 1 || layer > static_cast<std::size_t>(std::numeric_limits<int>::max()))
                fail(where + ".layer", "layer number " + std::to_string(layer) + " out of range");
            r.layer = static_cast<int>(layer);
        }
        r.zMin = real(j, where, "z_min");
        r.zMax = real(j, where, "z_max");
        r.Np = count(j, where, "N_p");
        optional(j, where, "d_max", r.dMax);
        optional(j, where, "N_c", r.Nc);
        optional(j, where, "Z", r.Z);
        optional(j, where, "Z_d50", r.Zd50);
        optional(j, where, "Z_d85", r.Zd85);
        optional(j, where, "Z50", r.Z50);
        optional(j, where, "Z_in_layer", r.ZinLayer);
        if (j.contains("Z_cdf")) {
            const std::string w = where + ".Z_cdf";
            r.Zcdf.emplace();
            for (const auto& v : array(j["Z_cdf"], w)) r.Zcdf->push_back(real(v, w + "[]"));
        }
        optional(j, where, "Ms", r.Ms);
        optional(j, where, "Sc", r.Sc);
        static const char* const slidingKeys[] = {"Si_mean",   "Si_max",  "N_strong", "N_weak",
                                                  "Sc_strong", "Sc_weak", "Si_hist"};
        if (std::any_of(std::begin(slidingKeys), std::end(slidingKeys), [&](const char* k) { return j.contains(k); })) {
            SlidingRow s; // written together: all seven keys or none
            s.SiMean = real(j, where, "Si_mean");
            s.SiMax = real(j, where, "Si_max");
            s.strong = count(j, where, "N_strong");
            s.weak = count(j, where, "N_weak");
            s.ScStrong = real(j, where, "Sc_strong");
            s.ScWeak = real(j, where, "Sc_weak");
            const std::string w = where + ".Si_hist";
            for (const auto& v : array(need(j, where, "Si_hist"), w)) s.histogram.push_back(count(v, w + "[]"));
            r.sliding = std::move(s);
        }
        optional(j, where, "R", r.R);
        optional(j, where, "B_R", r.BR);
        if (j.contains("sigma")) {
            const std::string w = where + ".sigma";
            const Json& s = object(j["sigma"], w);
            r.sigma = std::array<double, 6>{real(s, w, "xx"), real(s, w, "yy"), real(s, w, "zz"),
                                            real(s, w, "xy"), real(s, w, "xz"), real(s, w, "yz")};
        }
        optional(j, where, "K", r.K);
        optional(j, where, "e", r.e);
        optional(j, where, "i_hyd", r.iHyd);
        return r;
    }

    SnapshotRow snapshot(const Json& j, const std::string& where) const {
        object(j, where);
        SnapshotRow s;
        s.file = string(need(j, where, "file"), where + ".file");
        s.time = real(j, where, "time");
        const std::string axis = string(need(j, where, "axis"), where + ".axis");
        if (axis != "x" && axis != "y" && axis != "z") fail(where + ".axis", "'" + axis + "' is not x, y or z");
        s.axis = axis[0] - 'x';
        const Json& bed = need(j, where, "bed");
        s.bed = row(bed, where + ".bed", true);
        optional(bed, where + ".bed", "d50", s.d50);
        optional(bed, where + ".bed", "d85", s.d85);
        optional(bed, where + ".bed", "S2", s.S2);
        const std::string wl = where + ".layers";
        const Json& layers = array(need(j, where, "layers"), wl);
        for (std::size_t k = 0; k < layers.size(); ++k)
            s.layers.push_back(row(layers[k], wl + "[" + std::to_string(k) + "]", false));
        return s;
    }

private:
    const std::string& source_;
};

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

LayerTable LayerTable::readJson(std::istream& is, const std::string& sourceName) {
    const JsonReader in(sourceName);
    Json root;
    try {
        root = Json::parse(is);
    } catch (const Json::exception& e) { // parse_error, or out_of_range for a number beyond double
        const std::string what = e.what(); // "[json.exception.parse_error.101] parse error at ..."
        const auto tag = what.find("] ");
        throw std::invalid_argument(sourceName + ": not JSON (" + (tag == std::string::npos ? what : what.substr(tag + 2)) +
                                    ")");
    }
    in.object(root, "");
    const Json& schema = in.need(root, "", "schema");
    if (!schema.is_number_unsigned() || schema.get<std::size_t>() != 1)
        in.fail("schema", schema.dump() + " is not supported (expected 1)");
    LayerTable t;
    const Json& snaps = in.array(in.need(root, "", "snapshots"), "snapshots");
    for (std::size_t k = 0; k < snaps.size(); ++k)
        t.snapshots.push_back(in.snapshot(snaps[k], "snapshots[" + std::to_string(k) + "]"));
    return t;
}

} // namespace analysis
