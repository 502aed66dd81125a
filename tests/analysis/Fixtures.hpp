// SPDX-License-Identifier: MIT
/*! \file Fixtures.hpp
    \brief Snapshots built in code for the analysis tests: cubic lattices of touching spheres and a
    small hand-made network with known answers. */
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "snapshot/Snapshot.hpp"

namespace fixtures {

enum class Lattice { SC, BCC, FCC };

//! Lattice constant a of touching spheres of radius r: sc 2r, bcc 4r/sqrt(3), fcc 2 sqrt(2) r.
inline double latticeConstant(Lattice l, double r) {
    switch (l) {
    case Lattice::SC: return 2.0 * r;
    case Lattice::BCC: return 4.0 * r / std::sqrt(3.0);
    default: return 2.0 * std::sqrt(2.0) * r;
    }
}

//! Particles per cubic cell: 1, 2, 4.
inline int basisSize(Lattice l) { return l == Lattice::SC ? 1 : (l == Lattice::BCC ? 2 : 4); }

//! Appends a contact (fn > 0 compressive along the centre line, tangential force ft on id1).
inline void addContact(snapshot::Snapshot& s, std::int64_t id1, std::int64_t id2, const snapshot::Vec3& point,
                       const snapshot::Vec3& normal, double fn, const snapshot::Vec3& ft, double mu) {
    s.contacts.add(id1, id2, point, normal, {-fn * normal[0], -fn * normal[1], -fn * normal[2]}, ft, mu);
}

inline void addParticle(snapshot::Snapshot& s, std::int64_t id, const snapshot::Vec3& x, double r) {
    auto& p = s.particles;
    p.id.push_back(id);
    p.position.push_back(x);
    p.radius.push_back(r);
    p.velocity.push_back({0, 0, 0});
    p.angularVelocity.push_back({0, 0, 0});
    p.density.push_back(2650.0);
}

//! n x n x nz cubic cells of touching spheres of radius r; the lowest spheres touch the floor z = 0.
//! Lateral axes are periodic with cell bounds [0, n a) when \p periodicXY, else walls at 0 and n a
//! (sc only: its spheres then fill the box, centres at (i + 1/2) a). Every pair at distance 2r gets a
//! contact of normal force fn(normal) (a function of the unit normal from id1 to id2, id1 < id2),
//! tangential force ft(normal) on id1, friction mu, contact point at the touching point.
template <class Fn, class Ft>
snapshot::Snapshot makeLattice(Lattice type, int n, int nz, double r, bool periodicXY, Fn fn, Ft ft, double mu = 0.5) {
    static const double basis[3][4][3] = {{{0, 0, 0}},
                                          {{0, 0, 0}, {0.5, 0.5, 0.5}},
                                          {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}};
    const int t = static_cast<int>(type);
    const double a = latticeConstant(type, r);
    snapshot::Snapshot s;
    s.source = "synthetic";
    const double off = periodicXY ? 0.25 * a : 0.5 * a; // lateral offset of the basis origin
    s.domain.boxMin = {0, 0, 0};
    s.domain.boxMax = {n * a, n * a, nz * a + r};
    s.domain.periodic = {periodicXY, periodicXY, false};
    std::int64_t id = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                for (int b = 0; b < basisSize(type); ++b)
                    addParticle(s, id++,
                                {(i + basis[t][b][0]) * a + off, (j + basis[t][b][1]) * a + off,
                                 (k + basis[t][b][2]) * a + r},
                                r);
    const auto& pos = s.particles.position;
    const double L = n * a;
    for (std::size_t p = 0; p < pos.size(); ++p)
        for (std::size_t q = p + 1; q < pos.size(); ++q) {
            snapshot::Vec3 d{pos[q][0] - pos[p][0], pos[q][1] - pos[p][1], pos[q][2] - pos[p][2]};
            if (periodicXY)
                for (int ax = 0; ax < 2; ++ax) d[ax] -= L * std::round(d[ax] / L);
            const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            if (std::abs(dist - 2.0 * r) > 1e-9 * r) continue;
            const snapshot::Vec3 nrm{d[0] / dist, d[1] / dist, d[2] / dist};
            const snapshot::Vec3 cp{pos[p][0] + r * nrm[0], pos[p][1] + r * nrm[1], pos[p][2] + r * nrm[2]};
            addContact(s, s.particles.id[p], s.particles.id[q], cp, nrm, fn(nrm), ft(nrm), mu);
        }
    return s;
}

//! The same with a uniform normal force F and no tangential force.
inline snapshot::Snapshot makeLattice(Lattice type, int n, int nz, double r, bool periodicXY, double F = 1.0) {
    return makeLattice(
        type, n, nz, r, periodicXY, [F](const snapshot::Vec3&) { return F; },
        [](const snapshot::Vec3&) { return snapshot::Vec3{0, 0, 0}; });
}

//! Six unit spheres (r = 0.5) in two rows: bottom P0..P2 at z = 0.5, top P3..P5 at z = 1.5 (ids 10..15),
//! box [0,3]x[0,1]x[0,2]; mu = 0.5. Kept contacts (fn, Si): c0 P0-P1 (1, 1.0), c1 P1-P2 (2, 0.12),
//! c2 P1-P4 (3, 0.33), c3 P3-P4 (1, 0.9995), c4 P4-P5 (4, 0), c8 P1-P3 (2, 1.0), c9 P4-P2 (1, 0);
//! dropped: c5 P0-P3 tensile, c6 P2-wall, c7 P0-P4 zero normal force.
//! n_c = 1, 4, 2, 2, 4, 1.
inline snapshot::Snapshot makeHandNetwork() {
    snapshot::Snapshot s;
    s.source = "synthetic";
    s.domain.boxMin = {0, 0, 0};
    s.domain.boxMax = {3, 1, 2};
    for (int k = 0; k < 6; ++k) addParticle(s, 10 + k, {0.5 + k % 3, 0.5, k < 3 ? 0.5 : 1.5}, 0.5);
    const double mu = 0.5;
    auto contact = [&](int a, int b, double fn, double si) {
        const auto& xa = s.particles.position[a];
        const auto& xb = s.particles.position[b];
        snapshot::Vec3 d{xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
        const double L = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const snapshot::Vec3 nrm{d[0] / L, d[1] / L, d[2] / L};
        // a tangential direction perpendicular to the normal (all normals lie in the x-z plane)
        const snapshot::Vec3 tan{0, 1, 0};
        const double ft = si * mu * std::abs(fn);
        addContact(s, 10 + a, b < 0 ? -1 : 10 + b, {xa[0] + 0.5 * nrm[0], xa[1], xa[2] + 0.5 * nrm[2]}, nrm, fn,
                   {ft * tan[0], ft * tan[1], ft * tan[2]}, mu);
    };
    contact(0, 1, 1.0, 1.0);    // c0 sliding
    contact(1, 2, 2.0, 0.12);   // c1
    contact(1, 4, 3.0, 0.33);   // c2
    contact(3, 4, 1.0, 0.9995); // c3 sliding at tolerance 1e-3, not at 1e-4
    contact(4, 5, 4.0, 0.0);    // c4
    contact(0, 3, -1.0, 0.0);   // c5 tensile: dropped
    // c6: wall contact of P2 (normal -z): dropped
    addContact(s, 12, snapshot::Contacts::kWallId, {2.5, 0.5, 0.0}, {0, 0, -1}, 5.0, {0, 0, 0}, mu);
    contact(0, 4, 0.0, 0.0);    // c7 zero normal force: dropped
    contact(1, 3, 2.0, 1.0);    // c8 sliding
    contact(4, 2, 1.0, 0.0);    // c9
    return s;
}

} // namespace fixtures
