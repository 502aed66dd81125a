// SPDX-License-Identifier: MIT
// `fluidise export SNAPSHOT... -o DIR [layer options]`: ParaView views (VTK XML) of a snapshot series.
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include <boost/program_options.hpp>

#include "CliSupport.hpp"
#include "export/SnapshotViews.hpp"
#include "snapshot/SnapshotIO.hpp"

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

snapshot::Snapshot load(const std::string& path) {
    try {
        return snapshot::readSnapshot(path);
    } catch (const snapshot::SnapshotError& e) {
        throw InputError(e.what());
    }
}

analysis::SnapshotViews::Params paramsFrom(const po::variables_map& vm) {
    analysis::SnapshotViews::Params p;
    p.layers = layerParams(vm);
    p.slideTolerance = vm["slide-tol"].as<double>();
    return p;
}

//! NAME of NAME.h5 (the file name without its last extension).
std::string stemOf(const std::string& file) { return std::filesystem::path(file).stem().string(); }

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

        std::map<std::string, std::string> byName; // NAME -> file: the views of two inputs must not collide
        for (const auto& f : files) {
            const auto [it, fresh] = byName.emplace(stemOf(f), f);
            if (!fresh) throw UsageError("'" + f + "' and '" + it->second + "' would both export as " + it->first + "_*");
        }

        std::unique_ptr<analysis::SnapshotViews> views;
        try {
            views = std::make_unique<analysis::SnapshotViews>(paramsFrom(vm));
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
        std::optional<snapshot::Snapshot> ref;
        if (vm.count("reference")) {
            const std::string rf = vm["reference"].as<std::string>();
            ref = load(rf);
            try {
                views->setReference(*ref);
            } catch (const std::invalid_argument& e) {
                throw InputError(rf + ": " + e.what());
            }
        }

        StagedFiles out;
        out.createFolder(dir);
        const auto inDir = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
        std::vector<analysis::vtk::CollectionEntry> series;
        std::map<double, std::string> times;
        for (const auto& f : files) {
            const snapshot::Snapshot snap = load(f);
            try {
                views->compute(snap);
            } catch (const std::invalid_argument& e) {
                throw InputError(f + ": " + e.what());
            }
            const std::string name = stemOf(f);
            const std::string pv = name + "_particles.vtu", cv = name + "_contacts.vtu", fv = name + "_fluid.vti";
            out.stage(inDir(pv), [&](std::ostream& os) { analysis::vtk::writeUnstructuredGrid(os, views->getParticles()); });
            out.stage(inDir(cv), [&](std::ostream& os) { analysis::vtk::writeUnstructuredGrid(os, views->getContacts()); });
            series.push_back({snap.time, 0, pv});
            series.push_back({snap.time, 1, cv});
            if (views->getFluid()) {
                out.stage(inDir(fv), [&](std::ostream& os) { analysis::vtk::writeImageData(os, *views->getFluid()); });
                series.push_back({snap.time, 2, fv});
            }
            if (const auto [it, fresh] = times.emplace(snap.time, f); !fresh)
                std::cerr << "fluidise export: warning: " << f << " and " << it->second << " share the time " << snap.time
                          << " s: ParaView shows them as one step of series.pvd\n";
        }
        out.stage(inDir("series.pvd"), [&](std::ostream& os) { analysis::vtk::writeCollection(os, series); });
        out.commit();
        std::cerr << "fluidise export: wrote " << series.size() + 1 << " files to " << dir << '\n';
        return kExitOk;
    });
}

} // namespace cli
