// SPDX-License-Identifier: MIT
/*! \file SlidingIndex.hpp
    \brief Sliding index of every contact and its layer statistics (Sc, histogram, strong/weak). */
#pragma once

#include <cstddef>
#include <vector>

#include "ContactNetwork.hpp"
#include "LayerBinning.hpp"

namespace analysis {

//! Si = |f_t| / (mu f_n) per contact (Haq et al. 2023; docs/design.md, "Metric conventions"), the mobilised fraction of Coulomb
//! friction; a contact slides when Si >= 1 - tolerance. A frictionless contact (mu = 0) is at its
//! Coulomb limit by definition: Si = 1, sliding. Layer statistics count each contact once per
//! incident particle of the group (as Z does): Sc = sliding incidences / incidences. Strong contacts
//! have f_n above the group's mean f_n over its incidences, weak ones the rest. The histogram has
//! `bins` equal bins over [0, 1); Si >= 1 falls in the last bin.
class SlidingIndex {
public:
    struct Params {
        double tolerance = 1e-3; //!< sliding when Si >= 1 - tolerance
        int bins = 20;           //!< histogram bins over [0, 1)
    };
    struct Result {
        std::size_t incidences = 0;           //!< contacts counted once per group particle
        std::size_t sliding = 0;              //!< sliding incidences
        double Sc = 0.0;                      //!< sliding / incidences (NaN when none)
        double SiMean = 0.0, SiMax = 0.0;     //!< over the incidences (NaN when none)
        double meanFn = 0.0;                  //!< mean f_n over the incidences, the strong/weak threshold [N] (NaN when none)
        std::size_t strong = 0, weak = 0;     //!< incidences with f_n above / not above the mean
        double ScStrong = 0.0, ScWeak = 0.0;  //!< sliding fraction of the strong / weak incidences
        std::vector<std::size_t> histogram;   //!< incidences per Si bin
    };

    //! Throws std::invalid_argument on a tolerance outside [0, 1) or bins < 1.
    SlidingIndex() : SlidingIndex(Params{}) {}
    explicit SlidingIndex(const Params& params);
    void compute(const ContactNetwork& net, const LayerBinning& bins);

    const Params& getParams() const { return params_; }
    const std::vector<double>& getSi() const { return si_; }           //!< Si per kept contact
    bool isSliding(std::size_t k) const { return si_[k] >= 1.0 - params_.tolerance; } //!< contact k slides
    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed

private:
    Params params_;
    std::vector<double> si_;
    std::vector<Result> groups_;
};

} // namespace analysis
