// SPDX-License-Identifier: MIT
#include "VoidRatio.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace analysis {

namespace {
//! Volume of the cap of a sphere of radius r below the plane at height t above its lowest point.
double capBelow(double r, double t) {
    const double h = std::clamp(t, 0.0, 2.0 * r);
    return M_PI * h * h * (3.0 * r - h) / 3.0;
}
} // namespace

double sphereSliceVolume(double c, double r, double a, double b) {
    return capBelow(r, b - (c - r)) - capBelow(r, a - (c - r));
}

void VoidRatio::compute(const snapshot::Snapshot& snap, const LayerBinning& bins) {
    const auto& B = bins.bounds();
    const int n = B.n;
    const double h = B.height();
    groups_.assign(n + 1, Result{});
    const auto& pos = snap.particles.position;
    const auto& rad = snap.particles.radius;
    for (std::size_t p = 0; p < pos.size(); ++p) {
        const double c = pos[p][B.axis], r = rad[p];
        if (c + r <= B.lo || c - r >= B.hi) continue;
        // slabs from the bottom touched by [c - r, c + r]
        // +-1 slab guards against rounding at the faces (a slab touched at a face contributes 0)
        const double sLo = std::clamp(std::floor((c - r - B.lo) / h) - 1.0, 0.0, n - 1.0);
        const double sHi = std::clamp(std::floor((c + r - B.lo) / h) + 1.0, 0.0, n - 1.0);
        const int first = static_cast<int>(sLo), last = static_cast<int>(sHi);
        for (int s = first; s <= last; ++s) {
            const int layer = n - s;
            groups_[layer - 1].solidVolume += sphereSliceVolume(c, r, B.zMin(layer), B.zMax(layer));
        }
        groups_[n].solidVolume += sphereSliceVolume(c, r, B.lo, B.hi);
    }
    const double inf = std::numeric_limits<double>::infinity();
    double mean = 0.0;
    for (int g = 0; g <= n; ++g) {
        const double V = g < n ? bins.volume() : bins.bedVolume();
        auto& r = groups_[g];
        r.e = r.solidVolume > 0.0 ? (V - r.solidVolume) / r.solidVolume : inf;
        if (g < n) mean += r.e / n;
    }
    s2_ = 0.0;
    if (n > 1) {
        for (int g = 0; g < n; ++g) s2_ += (groups_[g].e - mean) * (groups_[g].e - mean);
        s2_ /= (n - 1);
    }
}

} // namespace analysis
