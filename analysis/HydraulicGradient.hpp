// SPDX-License-Identifier: MIT
/*! \file HydraulicGradient.hpp
    \brief Local hydraulic gradient per layer from the /fluid excess-pressure profile. */
#pragma once

#include <vector>

#include "LayerBinning.hpp"
#include "snapshot/Snapshot.hpp"

namespace analysis {

//! i_hyd = (p_bottom - p_top) / (rho_f g h) (docs/design.md, "Metric conventions") with p the excess pore pressure of /fluid
//! interpolated linearly in profile_z at the slab's lower and upper faces (held constant beyond the
//! profile's ends), g = |gravity| and h the slab height; for the whole bed it is the overall gradient
//! i_o between the bed's floor and top. Needs the layering axis along z.
class HydraulicGradient {
public:
    struct Params {};
    struct Result {
        double pBottom = 0.0, pTop = 0.0; //!< excess pressure at the faces [Pa]
        double iHyd = 0.0;                //!< [-]
    };

    explicit HydraulicGradient(const Params& params = {}) : params_(params) {}
    //! Throws std::invalid_argument when the snapshot has no fluid profile, the axis is not z, or
    //! gravity is zero.
    void compute(const snapshot::Snapshot& snap, const LayerBinning& bins);

    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed (i_o)

private:
    Params params_;
    std::vector<Result> groups_;
};

//! Linear interpolation of y(x) at x0 (x increasing), constant beyond the ends.
double interpolateProfile(const std::vector<double>& x, const std::vector<double>& y, double x0);

} // namespace analysis
