// SPDX-License-Identifier: MIT
#include "StableFraction.hpp"

#include <limits>

#include "Groups.hpp"

namespace analysis {

void StableFraction::compute(const ContactNetwork& net, const LayerBinning& bins) {
    groups_.assign(bins.numLayers() + 1, Result{});
    forEachGroup(bins, [&](int g, const std::uint32_t* b, const std::uint32_t* e) {
        std::size_t stable = 0;
        for (const std::uint32_t* it = b; it != e; ++it) stable += isStable(net, *it);
        groups_[g].stable = stable;
        groups_[g].Ms = b != e ? static_cast<double>(stable) / static_cast<double>(e - b)
                               : std::numeric_limits<double>::quiet_NaN();
    });
}

} // namespace analysis
