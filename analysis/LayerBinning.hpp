// SPDX-License-Identifier: MIT
/*! \file LayerBinning.hpp
    \brief Particles -> horizontal slabs (docs/design.md, "Layers" of "Metric conventions"). */
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "snapshot/Snapshot.hpp"

namespace analysis {

//! Slab bounds along one axis: [lo, hi] split into n equal slabs; the region [floor, lo) below is the
//! excluded bottom boundary slab (empty when lo == floor).
struct LayerBounds {
    int axis = 2;       //!< 0, 1, 2 = x, y, z
    int n = 10;         //!< number of slabs n_L
    double floor = 0.0; //!< z0 [m]
    double lo = 0.0;    //!< bottom of the lowest counted slab, z0 + excluded height [m]
    double hi = 0.0;    //!< bed top [m]
    double area = 0.0;  //!< cross-section between the lateral walls [m^2]

    double height() const { return (hi - lo) / n; } //!< slab height h [m]
    //! Lower face of layer number l (1 = top ... n = bottom) [m].
    double zMin(int layer) const { return lo + (n - layer) * height(); }
    //! Upper face of layer number l [m]; the top layer ends exactly at hi.
    double zMax(int layer) const { return layer == 1 ? hi : lo + (n - layer + 1) * height(); }
};

//! Splits the bed between z0 (the box floor, or a given height) and the top (max of z + r, or a given
//! height) into n_L equal slabs numbered 1 at the top to n_L at the bottom (Haq et al. 2023's numbering).
//! A particle belongs to the slab holding its centre; slabs are half-open [zMin, zMax) except the top
//! one, closed at the top, so a centre exactly on an inner face goes to the slab above it. Particles
//! below lo (the excluded bottom slab) or above the top belong to no layer. In a series the bounds of
//! the reference snapshot are reused, so layers do not move as the bed expands.
class LayerBinning {
public:
    struct Params {
        int layers = 10;                     //!< n_L >= 1
        int axis = 2;                        //!< layering axis (0 x, 1 y, 2 z); gravity is along it
        std::optional<double> floor;         //!< z0 [m]; default box_min along axis
        std::optional<double> top;           //!< bed top [m]; default max(z + r)
        double excludeBottom = 0.0;          //!< height of the excluded bottom slab [m], >= 0
    };

    //! Throws std::invalid_argument on n_L < 1, an axis outside 0..2 or a negative exclusion.
    explicit LayerBinning(const Params& params);

    //! Bounds for a snapshot from the parameters. Throws std::invalid_argument when the bed is empty.
    LayerBounds boundsFor(const snapshot::Snapshot& snap) const;
    //! Bins the particles with bounds from boundsFor(snap).
    void compute(const snapshot::Snapshot& snap);
    //! Bins the particles with given bounds (e.g. those of a reference snapshot).
    void compute(const snapshot::Snapshot& snap, const LayerBounds& bounds);

    const LayerBounds& bounds() const { return bounds_; }             //!< slab bounds
    int numLayers() const { return bounds_.n; }                        //!< n_L
    //! Layer number of each particle, 1..n_L, or 0 for none.
    const std::vector<std::int32_t>& layerOf() const { return layerOf_; }
    //! Particle indices of layer l (1..n_L), as a [begin, end) range.
    const std::uint32_t* begin(int layer) const { return members_.data() + offsets_[layer - 1]; }
    const std::uint32_t* end(int layer) const { return members_.data() + offsets_[layer]; }
    std::size_t size(int layer) const { return offsets_[layer] - offsets_[layer - 1]; } //!< N_p of layer l
    std::size_t bedSize() const { return members_.size(); } //!< N_p of the bed (all layers)
    double volume() const { return bounds_.area * bounds_.height(); } //!< slab volume [m^3]
    double bedVolume() const { return bounds_.area * (bounds_.hi - bounds_.lo); } //!< [m^3]

private:
    Params params_;
    LayerBounds bounds_;
    std::vector<std::int32_t> layerOf_;
    std::vector<std::uint32_t> offsets_; //!< n_L + 1
    std::vector<std::uint32_t> members_; //!< particle indices grouped by layer 1..n_L
};

} // namespace analysis
