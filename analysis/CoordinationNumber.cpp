// SPDX-License-Identifier: MIT
#include "CoordinationNumber.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "Groups.hpp"

namespace analysis {

double massBasedSize(const snapshot::Particles& particles, double q) {
    const std::size_t n = particles.size();
    if (n == 0) return std::numeric_limits<double>::quiet_NaN();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return particles.radius[a] < particles.radius[b]; });
    double total = 0.0;
    for (std::size_t p = 0; p < n; ++p) total += particles.massOf(p);
    double passing = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        passing += particles.massOf(order[k]);
        // all grains of this diameter are finer-or-equal: only test at the end of a run of equal sizes
        if (k + 1 < n && particles.radius[order[k + 1]] == particles.radius[order[k]]) continue;
        if (passing >= q * total * (1.0 - 1e-12)) return 2.0 * particles.radius[order[k]];
    }
    return 2.0 * particles.radius[order[n - 1]];
}

void CoordinationNumber::compute(const ContactNetwork& net, const LayerBinning& bins) {
    const auto& parts = net.snapshot().particles;
    d50_ = massBasedSize(parts, 0.50);
    d85_ = massBasedSize(parts, 0.85);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    groups_.assign(bins.numLayers() + 1, Result{});
    std::vector<std::size_t> hist;
    forEachGroup(bins, [&](int g, const std::uint32_t* b, const std::uint32_t* e) {
        Result& r = groups_[g];
        hist.assign(1, 0);
        std::size_t inc = 0, inc50 = 0, n50 = 0, inc85 = 0, n85 = 0, inside = 0;
        const int n = bins.numLayers();
        const auto& layerOf = bins.layerOf();
        for (const std::uint32_t* it = b; it != e; ++it) {
            const std::uint32_t nc = net.count(*it);
            for (const std::uint32_t* k = net.begin(*it); k != net.end(*it); ++k) {
                const std::uint32_t other = net.first(*k) == *it ? net.second(*k) : net.first(*k);
                const int lo = layerOf[other];
                if (g < n ? lo == g + 1 : lo > 0) ++inside; // group g < n is layer g + 1; g == n the bed
            }
            const double d = 2.0 * parts.radius[*it];
            inc += nc;
            if (d >= d50_) inc50 += nc, ++n50;
            if (d >= d85_) inc85 += nc, ++n85;
            if (nc >= hist.size()) hist.resize(nc + 1, 0);
            ++hist[nc];
        }
        r.Np = static_cast<std::size_t>(e - b);
        r.Nc = 0.5 * static_cast<double>(inc);
        r.Z = r.Np ? static_cast<double>(inc) / r.Np : nan;
        r.Zd50 = n50 ? static_cast<double>(inc50) / n50 : nan;
        r.Zd85 = n85 ? static_cast<double>(inc85) / n85 : nan;
        r.ZinLayer = r.Np ? static_cast<double>(inside) / r.Np : nan;
        r.Z50 = nan;
        r.cdf.clear();
        if (r.Np == 0) return;
        std::size_t cum = 0;
        for (std::size_t k = 0; k < hist.size(); ++k) {
            cum += hist[k];
            r.cdf.push_back(static_cast<double>(cum) / r.Np);
            if (std::isnan(r.Z50) && 2 * cum >= r.Np) r.Z50 = static_cast<double>(k);
        }
    });
}

} // namespace analysis
