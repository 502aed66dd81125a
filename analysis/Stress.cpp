// SPDX-License-Identifier: MIT
#include "Stress.hpp"

#include <limits>


namespace analysis {

void Stress::compute(const ContactNetwork& net, const LayerBinning& bins) {
    const int n = bins.numLayers();
    const int ax = bins.bounds().axis, u = (ax + 1) % 3, v = (ax + 2) % 3;
    groups_.assign(n + 1, Result{});
    // the bed is the union of the layers: sum the layers' moments instead of a second pass
    Eigen::Matrix3d bedMoment = Eigen::Matrix3d::Zero();
    for (int l = 1; l <= n; ++l) {
        Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
        for (const std::uint32_t* it = bins.begin(l); it != bins.end(l); ++it)
            for (const std::uint32_t* k = net.begin(*it); k != net.end(*it); ++k) {
                const auto b = net.branch(*k, *it);
                const auto f = net.forceOn(*k, *it);
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) moment(i, j) += b[i] * f[j];
            }
        groups_[l - 1].sigma = -moment / bins.volume();
        bedMoment += moment;
    }
    groups_[n].sigma = -bedMoment / bins.bedVolume();
    for (auto& r : groups_) {
        const double axial = r.sigma(ax, ax);
        r.K = axial != 0.0 ? (r.sigma(u, u) + r.sigma(v, v)) / (2.0 * axial) : std::numeric_limits<double>::quiet_NaN();
    }
}

} // namespace analysis
