// SPDX-License-Identifier: MIT
/*! \file CoordinationNumber.hpp
    \brief Mean coordination number per layer, for all grains and for d >= d50, d >= d85. */
#pragma once

#include <cstddef>
#include <vector>

#include "ContactNetwork.hpp"
#include "LayerBinning.hpp"

namespace analysis {

//! Z = sum over the group's particles of n_c(p) / N_p = 2 N_c / N_p (docs/design.md, "Metric conventions"; Haq et al. 2023),
//! where n_c(p) counts p's contacts with any particle, inside the group or not. N_c is therefore half
//! the incidences of the group's particles (a contact across a slab face counts 1/2). Z_d50 and Z_d85
//! are the same mean over the group's particles of diameter d >= d50 resp. d >= d85, with d50, d85 the
//! mass-based sizes of the whole sample: the smallest diameter d such that the grains of diameter <= d
//! hold at least 50 % (85 %) of the mass. cdf[k] is the fraction of the group's particles with
//! n_c <= k (k = 0..max n_c) and Z50 its median, the smallest k with cdf[k] >= 1/2. ZinLayer is the
//! other counting convention: the mean number of contacts with particles of the same group only (a
//! layer's particles with that layer's; the bed's with the bed's), i.e. the contacts across a slab face
//! are not counted.
class CoordinationNumber {
public:
    struct Params {};
    struct Result {
        std::size_t Np = 0;      //!< particles in the group
        double Nc = 0.0;         //!< half the incidences
        double Z = 0.0;          //!< mean n_c (NaN for an empty group)
        double Zd50 = 0.0;       //!< mean n_c of grains with d >= d50 (NaN if none)
        double Zd85 = 0.0;       //!< mean n_c of grains with d >= d85 (NaN if none)
        double Z50 = 0.0;        //!< median n_c (NaN for an empty group)
        double ZinLayer = 0.0;   //!< mean number of contacts inside the group (NaN for an empty group)
        std::vector<double> cdf; //!< cumulative distribution of n_c
    };

    explicit CoordinationNumber(const Params& params = {}) : params_(params) {}
    void compute(const ContactNetwork& net, const LayerBinning& bins);

    double getD50() const { return d50_; } //!< mass-based d50 of the whole sample [m]
    double getD85() const { return d85_; } //!< mass-based d85 of the whole sample [m]
    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed

private:
    Params params_;
    double d50_ = 0.0, d85_ = 0.0;
    std::vector<Result> groups_; //!< layers 1..n_L, then the bed
};

//! Mass-based size d_q of a sample: smallest diameter with mass fraction of grains of diameter <= d_q
//! at least q (0 < q <= 1) [m].
double massBasedSize(const snapshot::Particles& particles, double q);
//! massBasedSize for each of \p qs, from one sort of the sample.
std::vector<double> massBasedSizes(const snapshot::Particles& particles, const std::vector<double>& qs);

} // namespace analysis
