// SPDX-License-Identifier: MIT
/*! \file BrokenContacts.hpp
    \brief Percentage of a reference snapshot's contacts that are broken in the current one, B_R. */
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ContactNetwork.hpp"
#include "LayerBinning.hpp"

namespace analysis {

//! B_R = 100 * broken / reference incidences (docs/design.md, "Metric conventions"; Haq et al. 2023). The reference incidences of
//! a group are the reference contacts counted once per incident particle that lies in the group in the
//! reference snapshot (binned with the reference's own layers); an incidence is broken when the pair of
//! particle ids has no contact in the current network (a particle missing from the current snapshot
//! breaks its contacts). Contacts are those of ContactNetwork (compressive, particle-particle).
class BrokenContacts {
public:
    struct Params {};
    struct Result {
        std::size_t referenceIncidences = 0; //!< reference contacts x incident group particles
        std::size_t broken = 0;              //!< of which the pair is no longer in contact
        double BR = 0.0;                     //!< percent (NaN when the reference has none)
    };

    explicit BrokenContacts(const Params& params = {}) : params_(params) {}
    //! \p current: the network of the analysed snapshot; \p referenceBins and \p reference: the layers
    //! and the network of the reference snapshot.
    void compute(const ContactNetwork& current, const LayerBinning& referenceBins, const ContactNetwork& reference);

    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed
    //! Per particle index of the current network: how many of the reference's contacts of that particle
    //! (every reference contact, in a layer or not) are broken now; 0 for a particle absent from the reference.
    const std::vector<std::uint32_t>& getBrokenOf() const { return brokenOf_; }

private:
    Params params_;
    std::vector<Result> groups_;
    std::vector<std::uint32_t> brokenOf_;
};

} // namespace analysis
