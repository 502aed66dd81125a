// SPDX-License-Identifier: MIT
/*! \file Validate.cpp
    \brief snapshot::validate: the invariants every snapshot read or written must satisfy. */
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include "snapshot/HugePages.hpp"
#include "snapshot/SnapshotIO.hpp"
#include "snapshot/SnapshotSchema.hpp"

namespace snapshot {

namespace {

namespace sc = schema;

[[noreturn]] void bad(const std::string& where, const std::string& object, const std::string& what) {
    throw SnapshotError(where + ": " + object + ": " + what);
}

std::string ds(const char* group, const char* name) { return std::string(group) + "/" + name; }

std::string at(const char* group, const char* name, std::size_t i) {
    return ds(group, name) + "[" + std::to_string(i) + "]";
}

bool finite3(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

template <class V>
void checkSize(const std::string& where, const V& v, std::size_t n, const char* group, const char* name,
               const char* ref) {
    if (v.size() != n)
        bad(where, ds(group, name),
            std::to_string(v.size()) + " rows, but " + ds(group, ref) + " has " + std::to_string(n));
}

void checkFinite3(const std::string& where, const std::vector<Vec3>& v, const char* group, const char* name) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!finite3(v[i])) bad(where, at(group, name, i), "non-finite value");
}

void checkPositive(const std::string& where, const std::vector<double>& v, const char* group, const char* name) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]) || !(v[i] > 0))
            bad(where, at(group, name, i), "must be finite and positive, is " + std::to_string(v[i]));
}

void validateDomain(const Snapshot& s, const std::string& where) {
    const std::string dom = sc::kDomain;
    if (!std::isfinite(s.time)) bad(where, std::string("attribute ") + sc::kAttrTime + " of /", "non-finite value");
    const Domain& d = s.domain;
    if (!finite3(d.boxMin)) bad(where, std::string("attribute ") + sc::kAttrBoxMin + " of " + dom, "non-finite value");
    if (!finite3(d.boxMax)) bad(where, std::string("attribute ") + sc::kAttrBoxMax + " of " + dom, "non-finite value");
    if (!finite3(d.gravity))
        bad(where, std::string("attribute ") + sc::kAttrGravity + " of " + dom, "non-finite value");
    for (int a = 0; a < 3; ++a)
        if (!(d.boxMin[a] < d.boxMax[a]))
            bad(where, std::string("attribute ") + sc::kAttrBoxMax + " of " + dom,
                "box_max must exceed box_min on every axis (axis " + std::to_string(a) + ")");
}

//! Row of each particle id: a dense table over [min id, max id] when that span is at most 4 N + 64
//! values (ids 0..N-1 or 1..N, as YADE and LIGGGHTS number them), else the (id, row) list sorted by id.
//! Built in one pass in row order, so the first repeated id found is the one the message names.
class IdIndex {
public:
    static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

    //! Indexes \p ids; returns the first row i whose id repeats an earlier one (its first row in
    //! \p firstRow), or ids.size() when all are unique. Negative ids must have been refused already.
    std::size_t build(const std::vector<std::int64_t>& ids, std::size_t& firstRow) {
        const std::size_t n = ids.size();
        if (n == 0) return 0;
        const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
        min_ = *lo;
        const std::uint64_t span = static_cast<std::uint64_t>(*hi - *lo);
        if (span <= 4 * static_cast<std::uint64_t>(n) + 64) {
            dense_.assign(span + 1, kNone);
            for (std::size_t i = 0; i < n; ++i) {
                std::uint32_t& slot = dense_[static_cast<std::size_t>(ids[i] - min_)];
                if (slot != kNone) {
                    firstRow = slot;
                    return i;
                }
                slot = static_cast<std::uint32_t>(i);
            }
            return n;
        }
        sorted_.resize(n);
        for (std::size_t i = 0; i < n; ++i) sorted_[i] = {ids[i], static_cast<std::uint32_t>(i)};
        std::sort(sorted_.begin(), sorted_.end());
        std::size_t later = n; // the smallest row repeating an earlier id: the row a row-order scan stops at
        for (std::size_t k = 1; k < n; ++k)
            if (sorted_[k].first == sorted_[k - 1].first && sorted_[k].second < later) {
                std::size_t f = k - 1; // rows of one id are sorted: the first of the run is its first row
                while (f > 0 && sorted_[f - 1].first == sorted_[k].first) --f;
                later = sorted_[k].second;
                firstRow = sorted_[f].second;
            }
        return later;
    }
    //! Row of \p id, or kNone.
    std::uint32_t find(std::int64_t id) const {
        if (!dense_.empty()) {
            if (id < min_ || static_cast<std::uint64_t>(id - min_) >= dense_.size()) return kNone;
            return dense_[static_cast<std::size_t>(id - min_)];
        }
        const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(id, std::uint32_t{0}));
        return it != sorted_.end() && it->first == id ? it->second : kNone;
    }

private:
    std::int64_t min_ = 0;
    std::vector<std::uint32_t> dense_;
    std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_;
};

IdIndex validateParticles(const Particles& p, const std::string& where) {
    const char* g = sc::kParticles;
    const std::size_t n = p.size();
    checkSize(where, p.position, n, g, sc::kPosition, sc::kId);
    checkSize(where, p.radius, n, g, sc::kRadius, sc::kId);
    checkSize(where, p.velocity, n, g, sc::kVelocity, sc::kId);
    checkSize(where, p.angularVelocity, n, g, sc::kAngularVelocity, sc::kId);
    if (n > 0) {
        if (!p.density.empty() && !p.mass.empty()) bad(where, ds(g, sc::kMass), "both density and mass given; keep one");
        if (p.density.empty() && p.mass.empty()) bad(where, ds(g, sc::kDensity), "neither density nor mass given");
        if (!p.mass.empty()) checkSize(where, p.mass, n, g, sc::kMass, sc::kId);
        else checkSize(where, p.density, n, g, sc::kDensity, sc::kId);
    } else if (!p.density.empty() || !p.mass.empty()) {
        bad(where, ds(g, sc::kDensity), "density/mass given for zero particles");
    }
    if (n > std::size_t{IdIndex::kNone}) bad(where, ds(g, sc::kId), "more than 2^32 - 1 particles");
    checkFinite3(where, p.position, g, sc::kPosition);
    checkFinite3(where, p.velocity, g, sc::kVelocity);
    checkFinite3(where, p.angularVelocity, g, sc::kAngularVelocity);
    checkPositive(where, p.radius, g, sc::kRadius);
    checkPositive(where, p.density, g, sc::kDensity);
    checkPositive(where, p.mass, g, sc::kMass);
    // the first bad row in row order: a negative id, or an id repeating an earlier row's
    std::size_t negative = n;
    for (std::size_t i = 0; i < n && negative == n; ++i)
        if (p.id[i] < 0) negative = i;
    IdIndex index;
    std::size_t first = 0;
    const std::size_t repeated = negative < n ? n : index.build(p.id, first);
    if (negative < n) bad(where, at(g, sc::kId, negative), "negative particle id " + std::to_string(p.id[negative]));
    if (repeated < n)
        bad(where, at(g, sc::kId, repeated),
            "duplicate particle id " + std::to_string(p.id[repeated]) + " (also at row " + std::to_string(first) + ")");
    return index;
}

//! The first row (in row order) repeating an earlier particle pair, among the rows \p lo, \p hi
//! (the pair's two particle rows, lo < hi; lo = IdIndex::kNone for rows that are not particle pairs);
//! its earlier row in \p firstRow. Returns lo.size() when no pair repeats. Buckets the rows by lo
//! (counting sort, in row order) and compares each row with the earlier rows of its bucket.
std::size_t firstRepeatedPair(const std::vector<std::uint32_t>& lo, const std::vector<std::uint32_t>& hi,
                              std::size_t particles, std::size_t& firstRow) {
    const std::size_t m = lo.size();
    std::vector<std::uint32_t> offsets(particles + 1, 0);
    for (std::size_t k = 0; k < m; ++k)
        if (lo[k] != IdIndex::kNone) ++offsets[lo[k] + 1];
    for (std::size_t p = 0; p < particles; ++p) offsets[p + 1] += offsets[p];
    std::vector<std::uint32_t> rows;
    reserveHuge(rows, offsets[particles]);
    rows.resize(offsets[particles]);
    {
        std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
        for (std::size_t k = 0; k < m; ++k)
            if (lo[k] != IdIndex::kNone) rows[fill[lo[k]]++] = static_cast<std::uint32_t>(k);
    }
    std::size_t later = m;
    for (std::size_t p = 0; p < particles; ++p) {
        std::uint32_t* b = rows.data() + offsets[p];
        std::uint32_t* e = rows.data() + offsets[p + 1];
        if (e - b < 2) continue;
        if (e - b > 32) // a grain with many contacts: sort by (partner, row) instead of comparing all pairs
            std::sort(b, e, [&](std::uint32_t x, std::uint32_t y) { return std::make_pair(hi[x], x) < std::make_pair(hi[y], y); });
        for (std::uint32_t* j = b + 1; j < e; ++j) {
            if (*j >= later) continue;
            for (std::uint32_t* i = (e - b > 32 ? j - 1 : b); i < j; ++i) {
                if (hi[*i] != hi[*j]) continue;
                if (e - b > 32) // sorted: the first of the run of equal partners is the earliest row
                    while (i > b && hi[*(i - 1)] == hi[*j]) --i;
                later = *j;
                firstRow = *i;
                break;
            }
        }
    }
    return later;
}

void validateContacts(const Contacts& c, const IdIndex& index, std::size_t particles, const std::string& where) {
    const char* g = sc::kContacts;
    const std::size_t m = c.size();
    checkSize(where, c.id2, m, g, sc::kId2, sc::kId1);
    checkSize(where, c.point, m, g, sc::kPoint, sc::kId1);
    checkSize(where, c.normal, m, g, sc::kNormal, sc::kId1);
    checkSize(where, c.forceNormal, m, g, sc::kForceNormal, sc::kId1);
    checkSize(where, c.forceTangential, m, g, sc::kForceTangential, sc::kId1);
    checkSize(where, c.friction, m, g, sc::kFriction, sc::kId1);
    checkFinite3(where, c.point, g, sc::kPoint);
    checkFinite3(where, c.normal, g, sc::kNormal);
    checkFinite3(where, c.forceNormal, g, sc::kForceNormal);
    checkFinite3(where, c.forceTangential, g, sc::kForceTangential);
    // Row checks in row order up to the first bad row; the rows before it are indexed for the
    // duplicate search, whose first hit is reported when it comes before that row (the order a
    // row-by-row scan would find them in).
    std::vector<std::uint32_t> lo, hi;
    reserveHuge(lo, m);
    reserveHuge(hi, m);
    lo.assign(m, IdIndex::kNone);
    hi.assign(m, IdIndex::kNone);
    std::map<std::tuple<std::int64_t, double, double, double>, std::size_t> walls;
    std::size_t wallRepeat = m, wallFirst = 0;
    std::size_t k = 0;
    for (; k < m; ++k) {
        const std::int64_t a = c.id1[k], b = c.id2[k];
        const std::uint32_t ia = index.find(a);
        if (ia == IdIndex::kNone) break;
        const std::uint32_t ib = b == Contacts::kWallId ? IdIndex::kNone : index.find(b);
        if (b != Contacts::kWallId && ib == IdIndex::kNone) break;
        if (a == b) break;
        const Vec3& n = c.normal[k];
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(std::fabs(len - 1.0) <= kUnitNormalTolerance)) break;
        if (!std::isfinite(c.friction[k]) || c.friction[k] < 0) break;
        if (b == Contacts::kWallId) {
            const Vec3& p = c.point[k];
            const auto [it, fresh] = walls.emplace(std::make_tuple(a, p[0], p[1], p[2]), k);
            if (!fresh && wallRepeat == m) {
                wallRepeat = k;
                wallFirst = it->second;
            }
        } else {
            lo[k] = std::min(ia, ib);
            hi[k] = std::max(ia, ib);
        }
    }
    std::size_t pairFirst = 0;
    const std::size_t pairRepeat = firstRepeatedPair(lo, hi, particles, pairFirst);
    const std::size_t repeat = std::min(wallRepeat, pairRepeat);
    if (repeat < k) {
        const std::size_t first = repeat == wallRepeat ? wallFirst : pairFirst;
        bad(where, std::string(g) + "[" + std::to_string(repeat) + "]",
            "duplicate contact (" + std::to_string(c.id1[repeat]) + ", " + std::to_string(c.id2[repeat]) +
                ") already at row " + std::to_string(first));
    }
    if (k == m) return;
    const std::int64_t a = c.id1[k], b = c.id2[k];
    if (index.find(a) == IdIndex::kNone) bad(where, at(g, sc::kId1, k), "id " + std::to_string(a) + " names no particle");
    if (b != Contacts::kWallId && index.find(b) == IdIndex::kNone)
        bad(where, at(g, sc::kId2, k), "id " + std::to_string(b) + " names no particle (nor is it -1, a wall)");
    if (a == b) bad(where, at(g, sc::kId2, k), "contact of particle " + std::to_string(a) + " with itself");
    const Vec3& n = c.normal[k];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(std::fabs(len - 1.0) <= kUnitNormalTolerance))
        bad(where, at(g, sc::kNormal, k),
            "not a unit vector (|n| = " + std::to_string(len) + ", tolerance " + std::to_string(kUnitNormalTolerance) +
                ")");
    bad(where, at(g, sc::kFriction, k), "must be finite and >= 0");
}

void validateField(const FluidField& f, const std::string& where) {
    const std::string g = sc::kFieldPath;
    const auto attr = [&](const char* name) { return std::string("attribute ") + name + " of " + g; };
    const auto item = [&](const char* name, std::size_t i) { return g + "/" + name + "[" + std::to_string(i) + "]"; };
    for (int a = 0; a < 3; ++a)
        if (f.size[a] < 1 || f.size[a] > kMaxFieldExtent)
            bad(where, attr(sc::kAttrSize), "each of nx, ny, nz must be in [1, " + std::to_string(kMaxFieldExtent) + "]");
    if (f.size[0] * f.size[1] > kMaxFieldCells / f.size[2])
        bad(where, attr(sc::kAttrSize), "more than " + std::to_string(kMaxFieldCells) + " cells");
    if (!finite3(f.origin)) bad(where, attr(sc::kAttrOrigin), "non-finite value");
    if (!std::isfinite(f.spacing) || !(f.spacing > 0)) bad(where, attr(sc::kAttrSpacing), "must be finite and positive");
    const std::size_t n = f.cells();
    const auto sized = [&](const std::vector<float>& v, std::size_t want, const char* name) {
        if (v.size() != want)
            bad(where, g + "/" + name,
                std::to_string(v.size()) + " values, but size gives " + std::to_string(want));
    };
    sized(f.velocity, 3 * n, sc::kFieldVelocity);
    sized(f.pressure, n, sc::kFieldPressure);
    sized(f.solidFraction, n, sc::kFieldSolidFraction);
    for (std::size_t i = 0; i < 3 * n; ++i)
        if (!std::isfinite(f.velocity[i])) bad(where, item(sc::kFieldVelocity, i / 3), "non-finite value");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(f.pressure[i])) bad(where, item(sc::kFieldPressure, i), "non-finite value");
        if (!std::isfinite(f.solidFraction[i]) || f.solidFraction[i] < 0)
            bad(where, item(sc::kFieldSolidFraction, i), "must be finite and >= 0");
    }
}

void validateFluid(const Fluid& f, const std::string& where) {
    const char* g = sc::kFluid;
    const std::size_t k = f.profileZ.size();
    checkSize(where, f.pressure, k, g, sc::kPressure, sc::kProfileZ);
    checkSize(where, f.dischargeVelocity, k, g, sc::kDischargeVelocity, sc::kProfileZ);
    for (std::size_t i = 0; i < k; ++i) {
        if (!std::isfinite(f.profileZ[i])) bad(where, at(g, sc::kProfileZ, i), "non-finite value");
        if (i > 0 && !(f.profileZ[i] > f.profileZ[i - 1])) bad(where, at(g, sc::kProfileZ, i), "not increasing");
        if (!std::isfinite(f.pressure[i])) bad(where, at(g, sc::kPressure, i), "non-finite value");
        if (!std::isfinite(f.dischargeVelocity[i])) bad(where, at(g, sc::kDischargeVelocity, i), "non-finite value");
    }
    const auto attr = [&](const char* name) { return std::string("attribute ") + name + " of " + g; };
    if (!std::isfinite(f.rhoF) || !(f.rhoF > 0)) bad(where, attr(sc::kAttrRhoF), "must be finite and positive");
    if (!std::isfinite(f.nuF) || !(f.nuF > 0)) bad(where, attr(sc::kAttrNuF), "must be finite and positive");
    if (!std::isfinite(f.inletPressure)) bad(where, attr(sc::kAttrInletPressure), "non-finite value");
    if (!std::isfinite(f.outletPressure)) bad(where, attr(sc::kAttrOutletPressure), "non-finite value");
    if (!std::isfinite(f.dx) || f.dx < 0) bad(where, attr(sc::kAttrDx), "must be finite and >= 0");
    if (!std::isfinite(f.dt) || f.dt < 0) bad(where, attr(sc::kAttrDt), "must be finite and >= 0");
    if (f.field) validateField(*f.field, where);
}

} // namespace

void validate(const Snapshot& snap, const std::string& where) {
    validateDomain(snap, where);
    const IdIndex index = validateParticles(snap.particles, where);
    validateContacts(snap.contacts, index, snap.particles.size(), where);
    if (snap.fluid) validateFluid(*snap.fluid, where);
}

} // namespace snapshot
