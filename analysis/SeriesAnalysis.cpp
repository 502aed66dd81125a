// SPDX-License-Identifier: MIT
#include "SeriesAnalysis.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "snapshot/SnapshotIO.hpp"

namespace analysis {

snapshot::Snapshot loadSnapshot(const std::string& path) {
    try {
        return snapshot::readSnapshot(path);
    } catch (const snapshot::SnapshotError& e) {
        throw SeriesError(e.what());
    }
}

std::string thinSlabWarning(const SnapshotRow& row) {
    std::ostringstream m;
    int thin = 0;
    double worst = 0.0, h = 0.0;
    std::string list;
    for (const auto& l : row.layers) {
        if (!l.dMax || !(l.zMax - l.zMin < 2 * *l.dMax)) continue;
        h = l.zMax - l.zMin;
        worst = std::max(worst, *l.dMax);
        list += (thin++ ? "," : "") + std::to_string(l.layer);
    }
    if (!thin) return "";
    m.precision(4);
    m << thin << " of " << row.layers.size() << " slabs (layers " << list << ") are " << h * 1e3
      << " mm thick, thinner than 2 d_max = " << 2 * worst * 1e3 << " mm of their grains (d_max " << worst * 1e3
      << " mm; the REV rule of Haq et al. 2023, section 3.2: use fewer --layers or --exclude-bottom)";
    return m.str();
}

SeriesAnalysis::SeriesAnalysis(const Params& params) : params_(params), analysis_(params.analysis) {}

SeriesAnalysis::~SeriesAnalysis() = default;

void SeriesAnalysis::setReference(const std::string& file) { setReference(loadSnapshot(file), file); }

void SeriesAnalysis::setReference(const snapshot::Snapshot& ref, const std::string& name) {
    ref_ = ref; // LayerAnalysis keeps a reference to it: ref_ is not reassigned after this
    try {
        analysis_.setReference(*ref_);
        if (params_.critical) {
            auto sp = params_.analysis;
            sp.metrics = MetricSet::none();
            sp.metrics.stress = true;
            refRow_ = LayerAnalysis(sp).compute(*ref_, name);
        }
    } catch (const std::invalid_argument& e) {
        throw SeriesError(name + ": " + e.what());
    }
}

void SeriesAnalysis::setPrior(const std::string& jsonFile) {
    std::ifstream is(jsonFile, std::ios::binary);
    if (!is) throw SeriesError(jsonFile + ": cannot open: " + std::strerror(errno));
    try {
        for (auto& row : LayerTable::readJson(is, jsonFile).snapshots) prior_.emplace(row.file, std::move(row));
    } catch (const std::invalid_argument& e) {
        throw SeriesError(e.what());
    }
    priorFile_ = jsonFile;
}

void SeriesAnalysis::add(const std::string& file) {
    if (const auto it = prior_.find(file); it != prior_.end()) {
        if (table_.snapshots.empty() && !ref_ && params_.explicitMetrics && params_.analysis.metrics.br)
            note("note: B_R needs --reference; omitted");
        try {
            analysis_.checkLayers(it->second);
        } catch (const std::invalid_argument& e) {
            throw SeriesError(priorFile_ + ": snapshot " + file + ": " + e.what());
        }
        addRow(it->second, file);
        return;
    }
    add(loadSnapshot(file), file);
}

void SeriesAnalysis::add(const snapshot::Snapshot& snap, const std::string& name) {
    const auto& p = params_.analysis;
    if (table_.snapshots.empty() && !ref_ && params_.explicitMetrics && p.metrics.br)
        note("note: B_R needs --reference; omitted");
    if (params_.explicitMetrics && p.metrics.ihyd && !snap.fluid) note("note: " + name + " has no /fluid; i_hyd omitted");
    if (params_.explicitMetrics && p.metrics.ihyd && snap.fluid && p.layers.axis != 2)
        note("note: i_hyd needs --axis z; omitted");
    try {
        addRow(analysis_.compute(snap, name), name);
    } catch (const std::invalid_argument& e) {
        throw SeriesError(name + ": " + e.what());
    }
}

void SeriesAnalysis::addRow(SnapshotRow row, const std::string& name) {
    table_.snapshots.push_back(std::move(row));
    const std::string w = thinSlabWarning(table_.snapshots.back());
    if (!w.empty() && w == lastWarning_) ++repeated_;
    else if (!w.empty()) note("warning: " + name + ": " + w);
    lastWarning_ = w;
}

LayerTable SeriesAnalysis::finish() {
    if (table_.snapshots.empty() && !ref_ && params_.explicitMetrics && params_.analysis.metrics.br)
        note("note: B_R needs --reference; omitted");
    if (repeated_) note("warning: the same slabs in " + std::to_string(repeated_) + " more snapshot(s)");
    repeated_ = 0;
    LayerTable out = table_;
    if (params_.critical) {
        std::vector<double> sigma0;
        const int axis = params_.analysis.layers.axis;
        if (refRow_ && refRow_->bed.sigma) {
            for (const auto& l : refRow_->layers) sigma0.push_back((*l.sigma)[axis]);
            sigma0.push_back((*refRow_->bed.sigma)[axis]);
        }
        out.critical.emplace();
        out.critical->compute(out.snapshots, sigma0);
    }
    return out;
}

} // namespace analysis
