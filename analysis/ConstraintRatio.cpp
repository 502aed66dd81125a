// SPDX-License-Identifier: MIT
#include "ConstraintRatio.hpp"

namespace analysis {

void ConstraintRatio::compute(const ContactNetwork&, const LayerBinning& bins, const CoordinationNumber& z,
                              const SlidingIndex& si) {
    const int n = bins.numLayers();
    groups_.assign(n + 1, Result{});
    for (int g = 0; g <= n; ++g) {
        const auto& zr = g < n ? z.getLayer(g + 1) : z.getBed();
        const auto& sr = g < n ? si.getLayer(g + 1) : si.getBed();
        // a group without contacts has Sc undefined but no constraints at all: R = 0
        const double sc = sr.incidences ? sr.Sc : 0.0;
        groups_[g].R = zr.Z * (3.0 - 2.0 * sc) / 12.0;
    }
}

} // namespace analysis
