// SPDX-License-Identifier: MIT
/*! \file BedTop.hpp
    \brief The one definition of a granular bed's top (docs/design.md, "Layers" of "Metric conventions"): the
    highest particle top, max over the particles of x_axis + r. Used by the analysis's layer binning,
    and, through the Python module, by the coupled column (seepage region, bed height, porosity). */
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "snapshot/Snapshot.hpp"

namespace snapshot {

//! max_p (position[p][axis] + radius[p]) [m]; -infinity for no particles. \p position and \p radius
//! have the same length; axis is 0, 1 or 2.
inline double bedTop(const std::vector<Vec3>& position, const std::vector<double>& radius, int axis = 2) {
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < position.size(); ++p) top = std::max(top, position[p][axis] + radius[p]);
    return top;
}

} // namespace snapshot
