// SPDX-License-Identifier: MIT
#include "export/ExportSeries.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "SeriesAnalysis.hpp"
#include "export/StagedFiles.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace analysis {

namespace {

//! NAME of NAME.h5 (the file name without its last extension).
std::string stemOf(const std::string& file) { return std::filesystem::path(file).stem().string(); }

} // namespace

ExportedSeries exportSeries(const std::vector<std::string>& files, const std::string& dir,
                            const SnapshotViews::Params& params, const std::optional<std::string>& reference) {
    std::map<std::string, std::string> byName; // NAME -> file: the views of two inputs must not collide
    for (const auto& f : files) {
        const auto [it, fresh] = byName.emplace(stemOf(f), f);
        if (!fresh)
            throw std::invalid_argument("'" + f + "' and '" + it->second + "' would both export as " + it->first + "_*");
    }
    SnapshotViews views(params);
    std::optional<snapshot::Snapshot> ref;
    if (reference) {
        ref = loadSnapshot(*reference);
        try {
            views.setReference(*ref);
        } catch (const std::invalid_argument& e) {
            throw SeriesError(*reference + ": " + e.what());
        }
    }

    ExportedSeries done;
    StagedFiles out;
    out.createFolder(dir);
    const auto inDir = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
    std::vector<vtk::CollectionEntry> series;
    std::map<double, std::string> times;
    for (const auto& f : files) {
        const snapshot::Snapshot snap = loadSnapshot(f);
        try {
            views.compute(snap);
        } catch (const std::invalid_argument& e) {
            throw SeriesError(f + ": " + e.what());
        }
        const std::string name = stemOf(f);
        const std::string pv = name + "_particles.vtu", cv = name + "_contacts.vtu", fv = name + "_fluid.vti";
        out.stage(inDir(pv), [&](std::ostream& os) { vtk::writeUnstructuredGrid(os, views.getParticles()); });
        out.stage(inDir(cv), [&](std::ostream& os) { vtk::writeUnstructuredGrid(os, views.getContacts()); });
        series.push_back({snap.time, 0, pv});
        series.push_back({snap.time, 1, cv});
        ExportedSnapshot e{f, inDir(pv), inDir(cv), std::nullopt};
        if (views.getFluid()) {
            out.stage(inDir(fv), [&](std::ostream& os) { vtk::writeImageData(os, *views.getFluid()); });
            series.push_back({snap.time, 2, fv});
            e.fluid = inDir(fv);
        }
        done.snapshots.push_back(std::move(e));
        if (const auto [it, fresh] = times.emplace(snap.time, f); !fresh) {
            std::ostringstream m;
            m << "warning: " << f << " and " << it->second << " share the time " << snap.time
              << " s: ParaView shows them as one step of series.pvd";
            done.messages.push_back(m.str());
        }
    }
    out.stage(inDir("series.pvd"), [&](std::ostream& os) { vtk::writeCollection(os, series); });
    out.commit();
    done.series = inDir("series.pvd");
    done.messages.push_back("wrote " + std::to_string(series.size() + 1) + " files to " + dir);
    return done;
}

} // namespace analysis
