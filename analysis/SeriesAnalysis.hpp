// SPDX-License-Identifier: MIT
/*! \file SeriesAnalysis.hpp
    \brief The per-layer table of a snapshot series, as `fluidise analyse` makes it: an optional
    reference, rows taken from an earlier run's JSON (prior), the REV warnings and the onset analysis.
    The one implementation behind the command line and the Python API (fluidise.analysis). */
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "LayerAnalysis.hpp"
#include "LayerTable.hpp"
#include "snapshot/Snapshot.hpp"

namespace analysis {

//! Bad input of a series (an unreadable or inconsistent snapshot, reference or prior file); the message
//! names the file (and, from the readers, the dataset or the place in the JSON).
class SeriesError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! Reads and validates snapshot \p path; a snapshot::SnapshotError becomes a SeriesError with its message.
snapshot::Snapshot loadSnapshot(const std::string& path);

//! Builds a LayerTable snapshot by snapshot (add), then finish() adds the onset analysis when asked.
//! Notes and warnings (what `fluidise analyse` prints on stderr, without its "fluidise analyse: "
//! prefix) are collected in messages(), in the order they arise.
class SeriesAnalysis {
public:
    struct Params {
        LayerAnalysis::Params analysis;
        //! The metric set was chosen by the user: note the metrics whose inputs are absent (B_R
        //! without a reference, i_hyd without /fluid or along x or y).
        bool explicitMetrics = false;
        bool critical = false; //!< finish() computes the onset (CriticalOnset)
    };

    //! Throws std::invalid_argument on bad layer or sliding parameters (the message names the option).
    explicit SeriesAnalysis(const Params& params);
    ~SeriesAnalysis();
    SeriesAnalysis(const SeriesAnalysis&) = delete;
    SeriesAnalysis& operator=(const SeriesAnalysis&) = delete;

    //! Reads \p file as the reference (slab bounds and B_R). Throws SeriesError naming the file.
    void setReference(const std::string& file);
    //! Uses \p ref, named \p name in messages (copied: the caller may drop it).
    void setReference(const snapshot::Snapshot& ref, const std::string& name);
    //! Rows of an earlier `analyse --format json` (LayerTable::writeJson): a snapshot added by a name
    //! equal to a row's "file" (the first such row) takes that row instead of being read. Throws
    //! SeriesError naming \p jsonFile.
    void setPrior(const std::string& jsonFile);

    //! Analyses snapshot file \p file (or takes its prior row). Throws SeriesError naming the file.
    void add(const std::string& file);
    //! Analyses \p snap, named \p name in the table's "file" and in messages (a prior row of that name
    //! is not used: the snapshot is given).
    void add(const snapshot::Snapshot& snap, const std::string& name);

    //! The table of the snapshots added so far (with "critical" when asked for).
    LayerTable finish();

    const std::vector<std::string>& messages() const { return messages_; } //!< notes and warnings so far

private:
    void note(const std::string& m) { messages_.push_back(m); }
    void addRow(SnapshotRow row, const std::string& name);

    Params params_;
    LayerAnalysis analysis_;
    std::optional<snapshot::Snapshot> ref_;
    std::optional<SnapshotRow> refRow_; //!< the reference's stresses (onset analysis)
    std::string priorFile_;
    std::map<std::string, SnapshotRow> prior_;
    LayerTable table_;
    std::string lastWarning_;
    int repeated_ = 0;
    std::vector<std::string> messages_;
};

//! The REV rule of Haq et al. (2023, section 3.2): every analysed slab is thicker than 2 d_max of its
//! grains. Returns the warning for the slabs of \p row that break it ("" when none does).
std::string thinSlabWarning(const SnapshotRow& row);

} // namespace analysis
