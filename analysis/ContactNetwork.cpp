// SPDX-License-Identifier: MIT
#include "ContactNetwork.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "snapshot/HugePages.hpp"

namespace analysis {

snapshot::Vec3 minimumImage(const snapshot::Vec3& a, const snapshot::Vec3& b, const snapshot::Domain& domain) {
    snapshot::Vec3 d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    for (int ax = 0; ax < 3; ++ax) {
        if (!domain.periodic[ax]) continue;
        const double L = domain.boxMax[ax] - domain.boxMin[ax];
        d[ax] -= L * std::round(d[ax] / L);
    }
    return d;
}

double compressiveNormalForce(const snapshot::Contacts& contacts, std::size_t c) {
    const auto& F = contacts.forceNormal[c];
    const auto& nv = contacts.normal[c];
    return -(F[0] * nv[0] + F[1] * nv[1] + F[2] * nv[2]);
}

ContactNetwork::ContactNetwork(const snapshot::Snapshot& snap) : snap_(&snap) {
    const auto& parts = snap.particles;
    const auto& cts = snap.contacts;
    const std::size_t n = parts.size();
    if (n >= std::numeric_limits<std::uint32_t>::max() || 2 * cts.size() >= std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument("contact network: more than 2^32 particles or incidences");

    // id -> index lookup
    if (n > 0) {
        const auto [mn, mx] = std::minmax_element(parts.id.begin(), parts.id.end());
        idMin_ = *mn;
        const auto span = static_cast<std::uint64_t>(*mx) - static_cast<std::uint64_t>(*mn);
        if (span < 4 * static_cast<std::uint64_t>(n) + 16) {
            dense_.assign(span + 1, -1);
            for (std::size_t p = 0; p < n; ++p) dense_[parts.id[p] - idMin_] = static_cast<std::int32_t>(p);
        } else {
            sorted_.resize(n);
            for (std::size_t p = 0; p < n; ++p) sorted_[p] = {parts.id[p], static_cast<std::uint32_t>(p)};
            std::sort(sorted_.begin(), sorted_.end());
        }
    }

    // keep particle-particle contacts with a compressive normal force
    const std::size_t m = cts.size();
    snapshot::reserveHuge(i_, m); // fresh arrays of 4-24 MB per million contacts: huge pages
    snapshot::reserveHuge(j_, m);
    snapshot::reserveHuge(source_, m);
    snapshot::reserveHuge(fn_, m);
    snapshot::reserveHuge(ft_, m);
    snapshot::reserveHuge(offsets_, n + 1);
    offsets_.assign(n + 1, 0);
    for (std::size_t c = 0; c < m; ++c) {
        if (cts.id2[c] == snapshot::Contacts::kWallId) {
            ++numWall_;
            continue;
        }
        const double fn = compressiveNormalForce(cts, c);
        if (!(fn > 0.0)) continue;
        const std::int64_t a = indexOf(cts.id1[c]);
        const std::int64_t b = indexOf(cts.id2[c]);
        if (a < 0 || b < 0)
            throw std::invalid_argument("contact network: contact " + std::to_string(c) + " names unknown particle id " +
                                        std::to_string(a < 0 ? cts.id1[c] : cts.id2[c]));
        const auto& T = cts.forceTangential[c];
        i_.push_back(static_cast<std::uint32_t>(a));
        j_.push_back(static_cast<std::uint32_t>(b));
        source_.push_back(static_cast<std::uint32_t>(c));
        fn_.push_back(fn);
        ft_.push_back(std::sqrt(T[0] * T[0] + T[1] * T[1] + T[2] * T[2]));
        ++offsets_[a + 1];
        ++offsets_[b + 1];
    }
    for (std::size_t p = 0; p < n; ++p) offsets_[p + 1] += offsets_[p];
    snapshot::reserveHuge(incident_, offsets_[n]);
    incident_.resize(offsets_[n]);
    std::vector<std::uint32_t> fill;
    snapshot::reserveHuge(fill, n);
    fill.assign(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t k = 0; k < i_.size(); ++k) {
        incident_[fill[i_[k]]++] = static_cast<std::uint32_t>(k);
        incident_[fill[j_[k]]++] = static_cast<std::uint32_t>(k);
    }
}

std::int64_t ContactNetwork::indexOf(std::int64_t id) const {
    if (!dense_.empty()) {
        if (id < idMin_ || static_cast<std::uint64_t>(id - idMin_) >= dense_.size()) return -1;
        return dense_[id - idMin_];
    }
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(id, std::uint32_t{0}));
    if (it == sorted_.end() || it->first != id) return -1;
    return it->second;
}

bool ContactNetwork::connected(std::size_t a, std::size_t b) const {
    for (const std::uint32_t* k = begin(a); k != end(a); ++k)
        if ((i_[*k] == a && j_[*k] == b) || (i_[*k] == b && j_[*k] == a)) return true;
    return false;
}

snapshot::Vec3 ContactNetwork::forceOn(std::size_t k, std::size_t p) const {
    const std::size_t c = source_[k];
    const auto& F = snap_->contacts.forceNormal[c];
    const auto& T = snap_->contacts.forceTangential[c];
    const double s = (p == i_[k]) ? 1.0 : -1.0; // forces are stored on id1; id2 feels the opposite
    return {s * (F[0] + T[0]), s * (F[1] + T[1]), s * (F[2] + T[2])};
}

snapshot::Vec3 ContactNetwork::branch(std::size_t k, std::size_t p) const {
    return minimumImage(snap_->contacts.point[source_[k]], snap_->particles.position[p], snap_->domain);
}

} // namespace analysis
