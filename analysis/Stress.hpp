// SPDX-License-Identifier: MIT
/*! \file Stress.hpp
    \brief Love-Weber effective stress tensor per layer and the stress ratio K. */
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ContactNetwork.hpp"
#include "LayerBinning.hpp"

namespace analysis {

//! Love-Weber (Christoffersen, Mehrabadi & Nemat-Nasser 1981; docs/design.md, "Metric conventions") average stress of a group,
//! sigma_ab = -(1/V) sum over group particles p, over their contacts c, of (x_c - x_p)_a f_b with f
//! the force on p (normal + tangential) and x_c - x_p taken with the minimum image on periodic axes.
//! Compression is positive; V is the slab volume between the lateral walls (area x slab height; the
//! bed volume for the whole bed). The tensor is not symmetrised: a = branch, b = force component,
//! the order of LIGGGHTS's stress/atom. Wall contacts are excluded (docs/design.md, "Metric conventions"). K is the lateral
//! over axial ratio: K = (sigma_uu + sigma_vv) / (2 sigma_aa), a the layering axis (z: K = (xx+yy)/(2zz)).
class Stress {
public:
    struct Params {};
    struct Result {
        Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero(); //!< [Pa]
        double K = 0.0;                                   //!< [-]; NaN when sigma_aa = 0
    };

    explicit Stress(const Params& params = {}) : params_(params) {}
    void compute(const ContactNetwork& net, const LayerBinning& bins);

    const Result& getLayer(int layer) const { return groups_.at(layer - 1); } //!< layer 1..n_L
    const Result& getBed() const { return groups_.back(); }                   //!< whole bed

private:
    Params params_;
    std::vector<Result> groups_;
};

} // namespace analysis
