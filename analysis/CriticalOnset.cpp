// SPDX-License-Identifier: MIT
#include "CriticalOnset.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "LayerTable.hpp"

namespace analysis {

namespace {

const LayerRow& group(const SnapshotRow& s, std::size_t g) { return g < s.layers.size() ? s.layers[g] : s.bed; }

//! First downward crossing of \p thr by v (NaN entries are skipped as unknown).
std::optional<Crossing> findCrossing(const std::vector<SnapshotRow>& series, std::size_t g,
                                     const std::vector<std::optional<double>>& v,
                                     const std::vector<std::optional<double>>& ratio, double thr) {
    std::optional<std::size_t> prev; // last index with a value >= thr
    for (std::size_t s = 0; s < series.size(); ++s) {
        if (!v[s] || std::isnan(*v[s])) continue;
        if (*v[s] >= thr) {
            prev = s;
            continue;
        }
        Crossing c;
        c.stage = static_cast<int>(s);
        c.file = series[s].file;
        double t = 0.0;
        std::size_t a = s;
        if (prev) { // interpolate from the last snapshot above (across missing values, if any)
            a = *prev;
            t = (*v[a] - thr) / (*v[a] - *v[s]);
        }
        auto lerp = [&](double x0, double x1) { return x0 + t * (x1 - x0); };
        c.stageInterp = lerp(static_cast<double>(a), static_cast<double>(s));
        c.time = lerp(series[a].time, series[s].time);
        const auto& ga = group(series[a], g);
        const auto& gs = group(series[s], g);
        if (ga.iHyd && gs.iHyd) c.iHyd = lerp(*ga.iHyd, *gs.iHyd);
        if (ratio[a] && ratio[s]) c.sigmaRatio = lerp(*ratio[a], *ratio[s]);
        return c;
    }
    return std::nullopt;
}

std::optional<TrendOnset> findTrend(const std::vector<SnapshotRow>& series, std::size_t g,
                                    const std::vector<std::optional<double>>& ratio, double fitBelow,
                                    std::size_t failed) {
    auto valid = [&](std::size_t s) { return ratio[s] && std::isfinite(*ratio[s]); };
    std::optional<std::size_t> kMin;
    for (std::size_t s = 1; s < std::min(failed, series.size()); ++s)
        if (valid(s) && (!kMin || *ratio[s] < *ratio[*kMin])) kMin = s;
    if (!kMin) return std::nullopt; // no snapshot before the failure (or none with a stress)
    TrendOnset t;
    t.stage = static_cast<int>(*kMin);
    t.file = series[*kMin].file;
    std::vector<std::pair<double, double>> pts; // (i_hyd, ratio)
    for (std::size_t s = 1; s <= *kMin; ++s) {
        const auto& ih = group(series[s], g).iHyd;
        if (ratio[s] && std::isfinite(*ratio[s]) && *ratio[s] < fitBelow && ih && std::isfinite(*ih))
            pts.emplace_back(*ih, *ratio[s]);
    }
    t.points = static_cast<int>(pts.size());
    if (pts.size() >= 2) {
        double mx = 0, my = 0;
        for (const auto& p : pts) mx += p.first, my += p.second;
        mx /= double(pts.size());
        my /= double(pts.size());
        double sxx = 0, sxy = 0;
        for (const auto& p : pts) sxx += (p.first - mx) * (p.first - mx), sxy += (p.first - mx) * (p.second - my);
        const double slope = sxx > 0 ? sxy / sxx : 0.0;
        if (slope < 0) t.iCr = mx - my / slope;
    }
    return t;
}

} // namespace

void CriticalOnset::compute(const std::vector<SnapshotRow>& series, std::vector<double> sigma0) {
    layers_.clear();
    bed_ = GroupOnset{};
    if (series.empty()) return;
    const std::size_t n = series.front().layers.size();
    for (const auto& s : series)
        if (s.layers.size() != n) throw std::invalid_argument("critical: snapshots have different layer counts");
    if (sigma0.empty() && series.front().bed.sigma) {
        const int ax = series.front().axis;
        for (std::size_t g = 0; g <= n; ++g) {
            const auto& sg = group(series.front(), g).sigma;
            sigma0.push_back(sg ? (*sg)[ax] : std::nan(""));
        }
    }
    // The first failed snapshot: the bottom layer (on the floor) below the stress threshold, i.e. the bed
    // has lifted off the floor. A lifted bed pressed against a top sieve keeps stress in its upper part,
    // so the whole bed's ratio does not tell.
    std::size_t failed = series.size();
    for (std::size_t s = 1; s < series.size() && failed == series.size(); ++s) {
        const auto& b = series[s].layers.empty() ? series[s].bed : series[s].layers.back();
        const double s0 = sigma0.empty() ? std::nan("") : sigma0[n ? n - 1 : n];
        if (b.sigma && s0 != 0.0 && std::isfinite(s0) && (*b.sigma)[series[s].axis] / s0 < params_.sigmaRatio) failed = s;
    }
    for (std::size_t g = 0; g <= n; ++g) {
        std::vector<std::optional<double>> R, Ms, ratio;
        for (const auto& s : series) {
            const auto& row = group(s, g);
            R.push_back(row.R);
            Ms.push_back(row.Ms);
            if (row.sigma && g < sigma0.size() && sigma0[g] != 0.0 && std::isfinite(sigma0[g]))
                ratio.push_back((*row.sigma)[s.axis] / sigma0[g]);
            else
                ratio.emplace_back();
        }
        GroupOnset o;
        o.layer = g < n ? static_cast<int>(g) + 1 : 0;
        o.R = findCrossing(series, g, R, ratio, params_.R);
        o.Ms = findCrossing(series, g, Ms, ratio, params_.Ms);
        o.sigma = findCrossing(series, g, ratio, ratio, params_.sigmaRatio);
        o.trend = findTrend(series, g, ratio, params_.fitBelow, failed);
        if (g < n) layers_.push_back(std::move(o));
        else bed_ = std::move(o);
    }
}

} // namespace analysis
