// SPDX-License-Identifier: MIT
/*! \file VoidRatio.hpp
    \brief Void ratio per layer with exact spherical-cap volumes, and its homogeneity S^2. */
#pragma once

#include <vector>

#include "LayerBinning.hpp"
#include "snapshot/Snapshot.hpp"

namespace analysis {

//! e = (V - Vs) / Vs (docs/design.md, "Metric conventions") with V the slab volume between the lateral walls and Vs the exact
//! volume of the spheres inside the slab: a sphere crossing a slab face contributes the segment between
//! the two faces, from the cap volume pi h^2 (3r - h) / 3 of a cap of height h. Spheres are taken as
//! lying inside the lateral walls (no caps against them); on a periodic lateral axis this is exact.
//! Homogeneity S^2 = sum_k (e_k - e_avg)^2 / (n_L - 1), e_avg the mean of the layers' e_k (0 for n_L = 1).
class VoidRatio {
public:
    struct Params {};
    struct Result {
        double solidVolume = 0.0; //!< Vs [m^3]
        double e = 0.0;           //!< [-]; infinite for a slab without solid
    };

    explicit VoidRatio(const Params& params = {}) : params_(params) {}
    void compute(const snapshot::Snapshot& snap, const LayerBinning& bins);

    double getS2() const { return s2_; }                                      //!< S^2 over the layers
    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed

private:
    Params params_;
    double s2_ = 0.0;
    std::vector<Result> groups_;
};

//! Volume of the part of a sphere (centre c, radius r, along one axis) between the planes a <= b [m^3].
double sphereSliceVolume(double c, double r, double a, double b);

} // namespace analysis
