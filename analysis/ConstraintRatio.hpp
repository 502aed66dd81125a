// SPDX-License-Identifier: MIT
/*! \file ConstraintRatio.hpp
    \brief Constraint ratio R per layer: contact constraints over particle degrees of freedom. */
#pragma once

#include <vector>

#include "CoordinationNumber.hpp"
#include "SlidingIndex.hpp"

namespace analysis {

//! R = N_c (3 - 2 S_c) / (6 N_p) = Z (3 - 2 S_c) / 12 (Haq et al. 2023, constraint ratio): a
//! non-sliding contact gives 3 constraints, a sliding one 1, against 6 degrees of freedom per grain;
//! R = 1 marks the onset of fluidisation. Uses the Z and Sc of the same groups.
class ConstraintRatio {
public:
    struct Params {};
    struct Result {
        double R = 0.0; //!< NaN when Z or Sc is undefined
    };

    explicit ConstraintRatio(const Params& params = {}) : params_(params) {}
    void compute(const ContactNetwork& net, const LayerBinning& bins, const CoordinationNumber& z,
                 const SlidingIndex& si);

    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed

private:
    Params params_;
    std::vector<Result> groups_;
};

} // namespace analysis
