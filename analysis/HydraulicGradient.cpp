// SPDX-License-Identifier: MIT
#include "HydraulicGradient.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace analysis {

double interpolateProfile(const std::vector<double>& x, const std::vector<double>& y, double x0) {
    if (x.empty() || x.size() != y.size()) throw std::invalid_argument("fluid profile: empty or mismatched");
    if (x0 <= x.front()) return y.front();
    if (x0 >= x.back()) return y.back();
    const std::size_t k = std::upper_bound(x.begin(), x.end(), x0) - x.begin(); // x[k-1] <= x0 < x[k]
    const double t = (x0 - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + t * (y[k] - y[k - 1]);
}

void HydraulicGradient::compute(const snapshot::Snapshot& snap, const LayerBinning& bins) {
    if (!snap.fluid) throw std::invalid_argument("i_hyd: the snapshot has no /fluid profile");
    const auto& B = bins.bounds();
    if (B.axis != 2) throw std::invalid_argument("i_hyd: the fluid profile is along z; use --axis z");
    const auto& g = snap.domain.gravity;
    const double gmag = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(gmag > 0.0)) throw std::invalid_argument("i_hyd: gravity is zero");
    const auto& fl = *snap.fluid;
    const int n = B.n;
    groups_.assign(n + 1, Result{});
    auto fill = [&](Result& r, double lo, double hi) {
        r.pBottom = interpolateProfile(fl.profileZ, fl.pressure, lo);
        r.pTop = interpolateProfile(fl.profileZ, fl.pressure, hi);
        r.iHyd = (r.pBottom - r.pTop) / (fl.rhoF * gmag * (hi - lo));
    };
    for (int l = 1; l <= n; ++l) fill(groups_[l - 1], B.zMin(l), B.zMax(l));
    fill(groups_[n], B.lo, B.hi);
}

} // namespace analysis
