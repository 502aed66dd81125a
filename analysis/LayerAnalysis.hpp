// SPDX-License-Identifier: MIT
/*! \file LayerAnalysis.hpp
    \brief Runs the requested metrics on one snapshot over one shared ContactNetwork and LayerBinning
    and fills a SnapshotRow of the LayerTable. Used by `fluidise analyse` and the benchmark. */
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "ContactNetwork.hpp"
#include "LayerBinning.hpp"
#include "LayerTable.hpp"
#include "snapshot/Snapshot.hpp"

namespace analysis {

//! Which metrics to compute (`--metrics z,ms,si,r,br,stress,void,ihyd`).
struct MetricSet {
    bool z = true, ms = true, si = true, r = true, br = true, stress = true, voids = true, ihyd = true;
    //! Parses a comma-separated list; throws std::invalid_argument naming an unknown metric.
    static MetricSet parse(const std::string& list);
    static MetricSet none() { return {false, false, false, false, false, false, false, false}; }
};

//! Analysis of a series against an optional reference. Metrics whose inputs are absent (br without a
//! reference, ihyd without /fluid or along another axis than z) are skipped and left absent.
class LayerAnalysis {
public:
    struct Params {
        LayerBinning::Params layers;
        double slideTolerance = 1e-3;   //!< sliding when Si >= 1 - tolerance
        int histogramBins = 20;         //!< Si histogram bins over [0, 1)
        MetricSet metrics;
    };

    explicit LayerAnalysis(const Params& params);
    ~LayerAnalysis();
    LayerAnalysis(const LayerAnalysis&) = delete;
    LayerAnalysis& operator=(const LayerAnalysis&) = delete;

    //! Uses \p ref (kept by reference: it must outlive this object) as the reference: its slab bounds
    //! are reused for every snapshot and B_R is computed against it.
    void setReference(const snapshot::Snapshot& ref);
    bool hasReference() const { return ref_ != nullptr; }
    //! The reference's layer bounds (only with a reference).
    const LayerBounds& referenceBounds() const;

    //! Analyses one snapshot. Throws std::invalid_argument on inconsistent input (message says what).
    SnapshotRow compute(const snapshot::Snapshot& snap, const std::string& file) const;
    //! Checks that \p row (e.g. read back with LayerTable::readJson) has the layers compute() gives:
    //! the same axis, layer count and numbering, and, when the bounds do not depend on the snapshot
    //! (a reference, or floor and top both given), the same bounds within 1e-9 of the bed height.
    //! Throws std::invalid_argument naming the layer and both values.
    void checkLayers(const SnapshotRow& row) const;

private:
    struct Reference;
    Params params_;
    std::unique_ptr<Reference> ref_;
};

} // namespace analysis
