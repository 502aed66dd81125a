// SPDX-License-Identifier: MIT
/*! \file StableFraction.hpp
    \brief Fraction of mechanically stable grains per layer, Ms. */
#pragma once

#include <cstddef>
#include <vector>

#include "ContactNetwork.hpp"
#include "LayerBinning.hpp"

namespace analysis {

//! Ms = (group particles with n_c >= 4) / N_p (docs/design.md, "Metric conventions"; Haq et al. 2023: a grain needs at least four
//! contacts to be stable in 3D; Ms ~ 0.75 at the onset of fluidisation).
class StableFraction {
public:
    struct Params {
        unsigned minContacts = 4; //!< n_c threshold of a stable grain
    };
    struct Result {
        std::size_t stable = 0; //!< grains with n_c >= minContacts
        double Ms = 0.0;        //!< stable / N_p (NaN for an empty group)
    };

    StableFraction() : StableFraction(Params{}) {}
    explicit StableFraction(const Params& params) : params_(params) {}
    void compute(const ContactNetwork& net, const LayerBinning& bins);
    //! True when particle index p of \p net is stable (n_c >= minContacts).
    bool isStable(const ContactNetwork& net, std::size_t p) const { return net.count(p) >= params_.minContacts; }

    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed

private:
    Params params_;
    std::vector<Result> groups_;
};

} // namespace analysis
