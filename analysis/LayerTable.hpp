// SPDX-License-Identifier: MIT
/*! \file LayerTable.hpp
    \brief The result table of `fluidise analyse`: one row per (snapshot, layer) plus a whole-bed row,
    with its CSV and JSON writers and the JSON reader (keys documented in analysis/README.md). */
#pragma once

#include <array>
#include <cstddef>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "CriticalOnset.hpp"

namespace analysis {

//! Sliding statistics beyond Sc (JSON keys Si_mean, Si_max, N_strong, N_weak, Sc_strong, Sc_weak, Si_hist).
struct SlidingRow {
    double SiMean = 0.0, SiMax = 0.0;
    std::size_t strong = 0, weak = 0;
    double ScStrong = 0.0, ScWeak = 0.0;
    std::vector<std::size_t> histogram; //!< incidences per bin of width 1/size over [0, 1)
};

//! Metrics of one group (a layer, or the bed). Absent metrics are empty optionals (absent keys).
struct LayerRow {
    int layer = 0;               //!< 1..n_L from the top; 0 for the whole bed
    double zMin = 0.0, zMax = 0.0; //!< group bounds along the layering axis [m]
    std::size_t Np = 0;
    std::optional<double> dMax;  //!< largest grain diameter of the group [m] (empty group: absent)
    std::optional<double> Nc, Z, Zd50, Zd85, Z50, ZinLayer, Ms, Sc, R, BR, K, e, iHyd;
    std::optional<std::vector<double>> Zcdf;
    std::optional<SlidingRow> sliding;
    std::optional<std::array<double, 6>> sigma; //!< xx yy zz xy xz yz [Pa], compression positive
};

//! All groups of one snapshot.
struct SnapshotRow {
    std::string file;
    double time = 0.0;
    int axis = 2;                     //!< layering axis (0 x, 1 y, 2 z)
    LayerRow bed;
    std::vector<LayerRow> layers;     //!< layer 1 first
    std::optional<double> d50, d85;   //!< mass-based sizes [m] (with the Z metric)
    std::optional<double> S2;         //!< void-ratio homogeneity (with the void metric)
};

//! The table of a series of snapshots, with the optional onset analysis.
struct LayerTable {
    std::vector<SnapshotRow> snapshots;
    std::optional<CriticalOnset> critical;

    //! CSV: a header, then for each snapshot its layers (1..n_L) and a row with layer = "bed". Columns
    //! are those of the metrics present in any row; undefined values (empty layer) are empty fields.
    void writeCsv(std::ostream& os) const;
    //! JSON: {"schema": 1, "snapshots": [...], "critical": {...}}; NaN and infinite values are null.
    void writeJson(std::ostream& os) const;
    //! The inverse of writeJson for the snapshot rows: absent keys give empty optionals, null gives
    //! NaN. "critical" is not read (it is derived from the rows: recompute it with CriticalOnset).
    //! Throws std::invalid_argument naming \p sourceName, the place in the document and what is wrong
    //! (not JSON, schema other than 1, a missing required key, a value of the wrong type).
    static LayerTable readJson(std::istream& is, const std::string& sourceName);
};

} // namespace analysis
