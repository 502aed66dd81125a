// SPDX-License-Identifier: MIT
#include "CoordinationNumber.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "Groups.hpp"

namespace analysis {

std::vector<double> massBasedSizes(const snapshot::Particles& particles, const std::vector<double>& qs) {
    const std::size_t n = particles.size();
    std::vector<double> out(qs.size(), std::numeric_limits<double>::quiet_NaN());
    if (n == 0) return out;
    // (radius, mass) sorted by radius: one sort for every q, and a sequential scan
    std::vector<std::pair<double, double>> grains(n);
    double total = 0.0;
    for (std::size_t p = 0; p < n; ++p) {
        grains[p] = {particles.radius[p], particles.massOf(p)};
        total += grains[p].second;
    }
    std::sort(grains.begin(), grains.end(),
              [](const std::pair<double, double>& a, const std::pair<double, double>& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < qs.size(); ++i) {
        double passing = 0.0;
        out[i] = 2.0 * grains[n - 1].first;
        for (std::size_t k = 0; k < n; ++k) {
            passing += grains[k].second;
            // all grains of this diameter are finer-or-equal: only test at the end of a run of equal sizes
            if (k + 1 < n && grains[k + 1].first == grains[k].first) continue;
            if (passing >= qs[i] * total * (1.0 - 1e-12)) {
                out[i] = 2.0 * grains[k].first;
                break;
            }
        }
    }
    return out;
}

double massBasedSize(const snapshot::Particles& particles, double q) { return massBasedSizes(particles, {q})[0]; }

void CoordinationNumber::compute(const ContactNetwork& net, const LayerBinning& bins) {
    const auto& parts = net.snapshot().particles;
    const std::vector<double> d = massBasedSizes(parts, {0.50, 0.85});
    d50_ = d[0];
    d85_ = d[1];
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
