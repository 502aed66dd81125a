// SPDX-License-Identifier: MIT
// `fluidise analyse SNAPSHOT... [options]`: the per-layer table of a snapshot series (rows of
// snapshots analysed before may come from that run's JSON, --prior).
#include <iostream>
#include <memory>
#include <string>

#include <boost/program_options.hpp>

#include "CliSupport.hpp"
#include "LayerAnalysis.hpp"
#include "SeriesAnalysis.hpp"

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

        analysis::SeriesAnalysis::Params sp;
        sp.analysis = p;
        sp.explicitMetrics = explicitMetrics;
        sp.critical = critical;
        std::unique_ptr<analysis::SeriesAnalysis> series;
        try {
            series = std::make_unique<analysis::SeriesAnalysis>(sp);
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
        std::size_t printed = 0;
        auto flush = [&] { // the notes and warnings as they arise
            for (const auto& m = series->messages(); printed < m.size(); ++printed)
                std::cerr << "fluidise analyse: " << m[printed] << "\n";
        };
        try {
            if (vm.count("prior")) series->setPrior(vm["prior"].as<std::string>());
            if (vm.count("reference")) series->setReference(vm["reference"].as<std::string>());
            for (const auto& f : files) {
                series->add(f);
                flush();
            }
        } catch (const analysis::SeriesError& e) {
            flush();
            throw InputError(e.what());
        }
        const analysis::LayerTable table = series->finish();
        flush();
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
