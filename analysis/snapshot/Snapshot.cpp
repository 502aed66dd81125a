// SPDX-License-Identifier: MIT
#include "snapshot/Snapshot.hpp"

#include <cmath>

namespace snapshot {

double Particles::massOf(std::size_t i) const {
    if (!mass.empty()) return mass[i];
    const double r = radius[i];
    return density[i] * 4.0 / 3.0 * M_PI * r * r * r;
}

void Contacts::add(std::int64_t a, std::int64_t b, const Vec3& p, const Vec3& n, const Vec3& fn, const Vec3& ft,
                   double mu) {
    id1.push_back(a);
    id2.push_back(b);
    point.push_back(p);
    normal.push_back(n);
    forceNormal.push_back(fn);
    forceTangential.push_back(ft);
    friction.push_back(mu);
}

void Contacts::reserve(std::size_t m) {
    id1.reserve(m);
    id2.reserve(m);
    point.reserve(m);
    normal.reserve(m);
    forceNormal.reserve(m);
    forceTangential.reserve(m);
    friction.reserve(m);
}

} // namespace snapshot
