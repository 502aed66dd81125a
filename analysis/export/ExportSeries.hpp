// SPDX-License-Identifier: MIT
/*! \file ExportSeries.hpp
    \brief The ParaView files of a snapshot series (`fluidise export`, fluidise.views.export): for each
    NAME.h5 the views of SnapshotViews as NAME_particles.vtu, NAME_contacts.vtu, NAME_fluid.vti (with
    /fluid/field), and series.pvd listing them at their snapshots' times; all files or none. */
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "export/SnapshotViews.hpp"

namespace analysis {

//! The files written for one snapshot.
struct ExportedSnapshot {
    std::string snapshot, particles, contacts;
    std::optional<std::string> fluid; //!< only for a snapshot with /fluid/field
};

//! What exportSeries wrote, and its notes (snapshots sharing a time).
struct ExportedSeries {
    std::string series; //!< DIR/series.pvd
    std::vector<ExportedSnapshot> snapshots;
    std::vector<std::string> messages;
};

//! Writes the views of \p files into \p dir (created if missing), with the slabs of \p reference when
//! given. Throws std::invalid_argument on bad parameters or two inputs of the same NAME (bad usage),
//! SeriesError naming the file on an unreadable or inconsistent snapshot, OutputError naming the file
//! that cannot be written; on any error nothing in \p dir changes.
ExportedSeries exportSeries(const std::vector<std::string>& files, const std::string& dir,
                            const SnapshotViews::Params& params, const std::optional<std::string>& reference);

} // namespace analysis
