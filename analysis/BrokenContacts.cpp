// SPDX-License-Identifier: MIT
#include "BrokenContacts.hpp"

#include <limits>

namespace analysis {

void BrokenContacts::compute(const ContactNetwork& current, const LayerBinning& referenceBins,
                             const ContactNetwork& reference) {
    const int n = referenceBins.numLayers();
    groups_.assign(n + 1, Result{});
    const auto& refIds = reference.snapshot().particles.id;
    const auto& layerOf = referenceBins.layerOf();
    brokenOf_.assign(current.numParticles(), 0);
    for (std::size_t k = 0; k < reference.numContacts(); ++k) {
        const std::uint32_t a = reference.first(k), b = reference.second(k);
        const int la = layerOf[a], lb = layerOf[b];
        const std::int64_t ca = current.indexOf(refIds[a]);
        const std::int64_t cb = current.indexOf(refIds[b]);
        const bool broken = ca < 0 || cb < 0 || !current.connected(ca, cb);
        if (broken) {
            if (ca >= 0) ++brokenOf_[ca];
            if (cb >= 0) ++brokenOf_[cb];
        }
        for (const int l : {la, lb}) {
            if (l == 0) continue;
            ++groups_[l - 1].referenceIncidences;
            groups_[l - 1].broken += broken;
            ++groups_[n].referenceIncidences;
            groups_[n].broken += broken;
        }
    }
    for (auto& r : groups_)
        r.BR = r.referenceIncidences ? 100.0 * static_cast<double>(r.broken) / r.referenceIncidences
                                     : std::numeric_limits<double>::quiet_NaN();
}

} // namespace analysis
