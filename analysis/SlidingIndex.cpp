// SPDX-License-Identifier: MIT
#include "SlidingIndex.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "Groups.hpp"
#include "snapshot/HugePages.hpp"

namespace analysis {

SlidingIndex::SlidingIndex(const Params& params) : params_(params) {
    if (!(params.tolerance >= 0.0 && params.tolerance < 1.0))
        throw std::invalid_argument("slide-tol: must be in [0, 1)");
    if (params.bins < 1) throw std::invalid_argument("sliding index: need at least 1 histogram bin");
}

void SlidingIndex::compute(const ContactNetwork& net, const LayerBinning& bins) {
    const auto& mu = net.snapshot().contacts.friction;
    const std::size_t m = net.numContacts();
    snapshot::reserveHuge(si_, m);
    si_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
        const double limit = mu[net.source(k)] * net.normalForce(k);
        si_[k] = limit > 0.0 ? net.tangentialForce(k) / limit : 1.0;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double threshold = 1.0 - params_.tolerance;
    groups_.assign(bins.numLayers() + 1, Result{});
    forEachGroup(bins, [&](int g, const std::uint32_t* b, const std::uint32_t* e) {
        Result& r = groups_[g];
        r.histogram.assign(params_.bins, 0);
        double sumFn = 0.0, sumSi = 0.0, maxSi = 0.0;
        for (const std::uint32_t* it = b; it != e; ++it)
            for (const std::uint32_t* k = net.begin(*it); k != net.end(*it); ++k) {
                const double si = si_[*k];
                ++r.incidences;
                r.sliding += si >= threshold;
                sumFn += net.normalForce(*k);
                sumSi += si;
                maxSi = std::max(maxSi, si);
                const int bin = std::min(params_.bins - 1, static_cast<int>(si * params_.bins));
                ++r.histogram[bin];
            }
        if (r.incidences == 0) {
            r.Sc = r.SiMean = r.SiMax = r.ScStrong = r.ScWeak = r.meanFn = nan;
            return;
        }
        const double meanFn = sumFn / r.incidences;
        r.meanFn = meanFn;
        std::size_t strongSliding = 0, weakSliding = 0;
        for (const std::uint32_t* it = b; it != e; ++it)
            for (const std::uint32_t* k = net.begin(*it); k != net.end(*it); ++k) {
                const bool sliding = si_[*k] >= threshold;
                if (net.normalForce(*k) > meanFn) ++r.strong, strongSliding += sliding;
                else ++r.weak, weakSliding += sliding;
            }
        r.Sc = static_cast<double>(r.sliding) / r.incidences;
        r.SiMean = sumSi / r.incidences;
        r.SiMax = maxSi;
        r.ScStrong = r.strong ? static_cast<double>(strongSliding) / r.strong : nan;
        r.ScWeak = r.weak ? static_cast<double>(weakSliding) / r.weak : nan;
    });
}

} // namespace analysis
