// SPDX-License-Identifier: MIT
// `fluidise analyse SNAPSHOT... [options]`: the per-layer table of a snapshot series (rows of
// snapshots analysed before may come from that run's JSON, --prior).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <boost/program_options.hpp>

#include "CliSupport.hpp"
#include "LayerAnalysis.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace po = boost::program_options;

namespace cli {

namespace {

po::options_description analyseOptions() {
    po::options_description d(
        "usage: fluidise analyse SNAPSHOT... [options]\n"
        "Per-layer micromechanics of HDF5 snapshots (one table row per snapshot and layer, plus a\n"
        "whole-bed row); several snapshots form a series (e.g. one per gradient stage).\n"
        "Layer 1 is the top slab. Conventions, columns and JSON keys: analysis/README.md.\noptions");
    d.add_options()("help,h", "this help")
        ("reference", po::value<std::string>(), "reference snapshot: its slab bounds are reused and B_R is computed against it");
    addLayerOptions(d);
    d.add_options()
        ("slide-tol", po::value<double>()->default_value(1e-3), "a contact slides when Si >= 1 - tol")
        ("hist-bins", po::value<int>()->default_value(20), "bins of the Si histogram over [0, 1)")
        ("metrics", po::value<std::string>(), "comma list of z,ms,si,r,br,stress,void,ihyd (default: all the inputs allow)")
        ("format", po::value<std::string>(), "csv or json (default: json if -o ends in .json, else csv)")
        ("output,o", po::value<std::string>(), "output file (written atomically; default stdout)")
        ("critical", "onset per layer: where R falls through 1, Ms through 0.75, sigma'/sigma'0 below 0.05 (JSON)")
        ("prior", po::value<std::string>(),
         "JSON of an earlier `analyse --format json`: a SNAPSHOT equal to the \"file\" of one of its rows takes "
         "that row instead of being read (the file may be gone). The row's axis, layer count and (with "
         "--reference or both --z-range values) bounds must match; --metrics, --slide-tol and --hist-bins "
         "must be those it was made with (not checked)");
    return d;
}

//! The REV rule of Haq et al. (2023, section 3.2): every analysed slab is thicker than 2 d_max of its
//! grains. Returns the warning for the slabs of \p row that break it ("" when none does).
std::string thinSlabWarning(const analysis::SnapshotRow& row) {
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

//! The rows of a JSON written by `analyse --format json`, by their "file" (the first row of each).
std::map<std::string, analysis::SnapshotRow> loadPrior(const std::string& path) {
    std::ifstream is(path, std::ios::binary);
    if (!is) throw InputError(path + ": cannot open: " + std::strerror(errno));
    std::map<std::string, analysis::SnapshotRow> rows;
    try {
        for (auto& row : analysis::LayerTable::readJson(is, path).snapshots) rows.emplace(row.file, std::move(row));
    } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
    }
    return rows;
}

snapshot::Snapshot load(const std::string& path) {
    try {
        return snapshot::readSnapshot(path);
    } catch (const snapshot::SnapshotError& e) {
        throw InputError(e.what());
    }
}

} // namespace

int runAnalyse(int argc, char** argv) {
    return guarded("analyse", [&] {
        const auto args = foldMultiValues(argc, argv, {{"--z-range", 2}});
        const auto desc = analyseOptions();
        po::variables_map vm;
        if (!parseCommandLine(args, desc, "snapshot", vm)) return kExitOk;
        if (!vm.count("snapshot")) throw UsageError("no SNAPSHOT given");
        const auto files = vm["snapshot"].as<std::vector<std::string>>();

        analysis::LayerAnalysis::Params p;
        p.layers = layerParams(vm);
        p.slideTolerance = vm["slide-tol"].as<double>();
        p.histogramBins = vm["hist-bins"].as<int>();
        const bool explicitMetrics = vm.count("metrics") > 0;
        if (explicitMetrics) {
            try {
                p.metrics = analysis::MetricSet::parse(vm["metrics"].as<std::string>());
            } catch (const std::invalid_argument& e) {
                throw UsageError(e.what());
            }
        }
        const bool critical = vm.count("critical") > 0;
        std::string format;
        const std::string out = vm.count("output") ? vm["output"].as<std::string>() : "";
        const bool jsonName = out.size() > 5 && out.compare(out.size() - 5, 5, ".json") == 0;
        if (vm.count("format")) format = vm["format"].as<std::string>();
        else format = (jsonName || critical) ? "json" : "csv";
        if (format != "csv" && format != "json") throw UsageError("--format: '" + format + "' is not csv or json");
        if (critical && format != "json") throw UsageError("--critical is reported in JSON: use --format json");

        std::unique_ptr<analysis::LayerAnalysis> la;
        try {
            la = std::make_unique<analysis::LayerAnalysis>(p);
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }

        std::map<std::string, analysis::SnapshotRow> prior;
        const std::string priorFile = vm.count("prior") ? vm["prior"].as<std::string>() : "";
        if (vm.count("prior")) prior = loadPrior(priorFile);

        std::optional<snapshot::Snapshot> ref;
        std::optional<analysis::SnapshotRow> refRow;
        if (vm.count("reference")) {
            const std::string rf = vm["reference"].as<std::string>();
            ref = load(rf);
            try {
                la->setReference(*ref);
                if (critical) {
                    auto sp = p;
                    sp.metrics = analysis::MetricSet::none();
                    sp.metrics.stress = true;
                    refRow = analysis::LayerAnalysis(sp).compute(*ref, rf);
                }
            } catch (const std::invalid_argument& e) {
                throw InputError(rf + ": " + e.what());
            }
        } else if (explicitMetrics && p.metrics.br) {
            std::cerr << "fluidise analyse: note: B_R needs --reference; omitted\n";
        }

        analysis::LayerTable table;
        std::string lastWarning;
        int repeated = 0;
        for (const auto& f : files) {
            if (const auto it = prior.find(f); it != prior.end()) {
                try {
                    la->checkLayers(it->second);
                } catch (const std::invalid_argument& e) {
                    throw InputError(priorFile + ": snapshot " + f + ": " + e.what());
                }
                table.snapshots.push_back(it->second);
            } else {
                const auto snap = load(f);
                if (explicitMetrics && p.metrics.ihyd && !snap.fluid)
                    std::cerr << "fluidise analyse: note: " << f << " has no /fluid; i_hyd omitted\n";
                if (explicitMetrics && p.metrics.ihyd && snap.fluid && p.layers.axis != 2)
                    std::cerr << "fluidise analyse: note: i_hyd needs --axis z; omitted\n";
                try {
                    table.snapshots.push_back(la->compute(snap, f));
                } catch (const std::invalid_argument& e) {
                    throw InputError(f + ": " + e.what());
                }
            }
            const std::string w = thinSlabWarning(table.snapshots.back());
            if (!w.empty() && w == lastWarning) ++repeated;
            else if (!w.empty()) std::cerr << "fluidise analyse: warning: " << f << ": " << w << "\n";
            lastWarning = w;
        }
        if (repeated)
            std::cerr << "fluidise analyse: warning: the same slabs in " << repeated << " more snapshot(s)\n";
        if (critical) {
            std::vector<double> sigma0;
            if (refRow && refRow->bed.sigma) {
                for (const auto& l : refRow->layers) sigma0.push_back((*l.sigma)[p.layers.axis]);
                sigma0.push_back((*refRow->bed.sigma)[p.layers.axis]);
            }
            table.critical.emplace();
            table.critical->compute(table.snapshots, sigma0);
        }
        auto write = [&](std::ostream& os) {
            if (format == "json") table.writeJson(os);
            else table.writeCsv(os);
        };
        if (out.empty()) write(std::cout);
        else writeAtomically(out, write);
        return kExitOk;
    });
}

} // namespace cli
