// SPDX-License-Identifier: MIT
#include "LayerBinning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "snapshot/BedTop.hpp"
#include "snapshot/HugePages.hpp"

namespace analysis {

LayerBinning::LayerBinning(const Params& params) : params_(params) {
    if (params.layers < 1) throw std::invalid_argument("layers: need at least 1 slab");
    if (params.axis < 0 || params.axis > 2) throw std::invalid_argument("axis: must be x, y or z");
    if (!(params.excludeBottom >= 0.0)) throw std::invalid_argument("exclude-bottom: height must be >= 0");
}

LayerBounds LayerBinning::boundsFor(const snapshot::Snapshot& snap) const {
    LayerBounds b;
    b.axis = params_.axis;
    b.n = params_.layers;
    const auto& dom = snap.domain;
    b.floor = params_.floor ? *params_.floor : dom.boxMin[b.axis];
    if (params_.top) {
        b.hi = *params_.top;
    } else {
        if (snap.particles.size() == 0) throw std::invalid_argument("layers: no particles to find the bed top");
        b.hi = snapshot::bedTop(snap.particles.position, snap.particles.radius, b.axis);
    }
    b.lo = b.floor + params_.excludeBottom;
    if (!(b.hi > b.lo))
        throw std::invalid_argument("layers: bed top " + std::to_string(b.hi) + " m is not above the bed floor " +
                                    std::to_string(b.lo) + " m");
    const int u = (b.axis + 1) % 3, v = (b.axis + 2) % 3;
    b.area = (dom.boxMax[u] - dom.boxMin[u]) * (dom.boxMax[v] - dom.boxMin[v]);
    if (!(b.area > 0.0)) throw std::invalid_argument("layers: the box has no lateral extent");
    return b;
}

void LayerBinning::compute(const snapshot::Snapshot& snap) { compute(snap, boundsFor(snap)); }

void LayerBinning::compute(const snapshot::Snapshot& snap, const LayerBounds& bounds) {
    bounds_ = bounds;
    const int n = bounds.n;
    const std::size_t np = snap.particles.size();
    const auto& pos = snap.particles.position;
    snapshot::reserveHuge(layerOf_, np);
    layerOf_.assign(np, 0);
    offsets_.assign(n + 1, 0);
    for (std::size_t p = 0; p < np; ++p) {
        const double z = pos[p][bounds.axis];
        if (z < bounds.lo || z > bounds.hi) continue;
        // slab counted from the bottom, then corrected against the exact faces (rounding at a face)
        int fromBottom = std::min(n - 1, static_cast<int>((z - bounds.lo) / bounds.height()));
        int layer = n - fromBottom;
        if (z < bounds.zMin(layer) && layer < n) ++layer;
        else if (layer > 1 && z >= bounds.zMax(layer)) --layer;
        layerOf_[p] = layer;
        ++offsets_[layer];
    }
    for (int l = 0; l < n; ++l) offsets_[l + 1] += offsets_[l];
    snapshot::reserveHuge(members_, offsets_[n]);
    members_.resize(offsets_[n]);
    std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t p = 0; p < np; ++p)
        if (layerOf_[p] > 0) members_[fill[layerOf_[p] - 1]++] = static_cast<std::uint32_t>(p);
}

} // namespace analysis
