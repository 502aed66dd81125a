// SPDX-License-Identifier: MIT
// `fluidise export SNAPSHOT... -o DIR [layer options]`: ParaView views (VTK XML) of a snapshot series.
#include <iostream>
#include <optional>

#include <boost/program_options.hpp>

#include "CliSupport.hpp"
#include "SeriesAnalysis.hpp"
#include "export/ExportSeries.hpp"

namespace po = boost::program_options;

namespace cli {

namespace {

// The layer options are those of `fluidise analyse` (CliSupport: same names, defaults and meaning).
po::options_description exportOptions() {
    po::options_description d(
        "usage: fluidise export SNAPSHOT... -o DIR [options]\n"
        "VTK XML views that ParaView opens without plugins: for each snapshot NAME.h5,\n"
        "DIR/NAME_particles.vtu (grains: radius, velocity, n_c, stable, layer[, broken_contacts]),\n"
        "DIR/NAME_contacts.vtu (one line per contact: f_n, |f_t|, Si, sliding, strong, network, wall),\n"
        "DIR/NAME_fluid.vti when the snapshot has /fluid/field (velocity, excess pressure, solid fraction),\n"
        "and DIR/series.pvd listing them at their simulated times. All files are written or none.\n"
        "Layers and metrics follow `fluidise analyse` (analysis/README.md).\noptions");
    d.add_options()("help,h", "this help")
        ("output,o", po::value<std::string>(), "output folder (created if missing)")
        ("reference", po::value<std::string>(), "reference snapshot: its slab bounds are reused and broken_contacts is counted against it");
    addLayerOptions(d);
    d.add_options()("slide-tol", po::value<double>()->default_value(1e-3), "a contact slides when Si >= 1 - tol");
    return d;
}

analysis::SnapshotViews::Params paramsFrom(const po::variables_map& vm) {
    analysis::SnapshotViews::Params p;
    p.layers = layerParams(vm);
    p.slideTolerance = vm["slide-tol"].as<double>();
    return p;
}

} // namespace

int runExport(int argc, char** argv) {
    return guarded("export", [&] {
        const auto args = foldMultiValues(argc, argv, {{"--z-range", 2}});
        const auto desc = exportOptions();
        po::variables_map vm;
        if (!parseCommandLine(args, desc, "snapshot", vm)) return kExitOk;
        if (!vm.count("snapshot")) throw UsageError("no SNAPSHOT given");
        if (!vm.count("output")) throw UsageError("-o DIR is required");
        const auto files = vm["snapshot"].as<std::vector<std::string>>();
        const std::string dir = vm["output"].as<std::string>();

        const auto params = paramsFrom(vm);
        try {
            analysis::SnapshotViews check(params); // bad layer or sliding options: bad usage
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
        std::optional<std::string> reference;
        if (vm.count("reference")) reference = vm["reference"].as<std::string>();
        analysis::ExportedSeries done;
        try {
            done = analysis::exportSeries(files, dir, params, reference);
        } catch (const analysis::SeriesError& e) {
            throw InputError(e.what());
        } catch (const analysis::OutputError& e) {
            throw InputError(e.what());
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
        for (const auto& m : done.messages) std::cerr << "fluidise export: " << m << '\n';
        return kExitOk;
    });
}

} // namespace cli
