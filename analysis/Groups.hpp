// SPDX-License-Identifier: MIT
/*! \file Groups.hpp
    \brief The particle groups every metric reports: the layers 1..n_L and the whole bed. */
#pragma once

#include <cstdint>

#include "LayerBinning.hpp"

namespace analysis {

//! Calls fn(g, begin, end) for g = 0..n_L-1 (layer g+1) and g = n_L (the whole bed: all layers),
//! with [begin, end) the particle indices of the group.
template <class Fn> void forEachGroup(const LayerBinning& bins, Fn&& fn) {
    const int n = bins.numLayers();
    for (int l = 1; l <= n; ++l) fn(l - 1, bins.begin(l), bins.end(l));
    fn(n, bins.begin(1), bins.end(n));
}

} // namespace analysis
