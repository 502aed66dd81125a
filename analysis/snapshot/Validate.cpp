// SPDX-License-Identifier: MIT
/*! \file Validate.cpp
    \brief snapshot::validate: the invariants every snapshot read or written must satisfy. */
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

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

std::unordered_map<std::int64_t, std::size_t> validateParticles(const Particles& p, const std::string& where) {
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
    checkFinite3(where, p.position, g, sc::kPosition);
    checkFinite3(where, p.velocity, g, sc::kVelocity);
    checkFinite3(where, p.angularVelocity, g, sc::kAngularVelocity);
    checkPositive(where, p.radius, g, sc::kRadius);
    checkPositive(where, p.density, g, sc::kDensity);
    checkPositive(where, p.mass, g, sc::kMass);
    std::unordered_map<std::int64_t, std::size_t> index;
    index.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (p.id[i] < 0) bad(where, at(g, sc::kId, i), "negative particle id " + std::to_string(p.id[i]));
        const auto [it, fresh] = index.emplace(p.id[i], i);
        if (!fresh)
            bad(where, at(g, sc::kId, i),
                "duplicate particle id " + std::to_string(p.id[i]) + " (also at row " + std::to_string(it->second) + ")");
    }
    return index;
}

struct PairHash {
    std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& k) const {
        return std::hash<std::int64_t>()(k.first) * 1000003u ^ std::hash<std::int64_t>()(k.second);
    }
};

void validateContacts(const Contacts& c, const std::unordered_map<std::int64_t, std::size_t>& index,
                      const std::string& where) {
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
    std::unordered_map<std::pair<std::int64_t, std::int64_t>, std::size_t, PairHash> pairs;
    std::map<std::tuple<std::int64_t, double, double, double>, std::size_t> walls;
    pairs.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
        const std::int64_t a = c.id1[k], b = c.id2[k];
        if (!index.count(a)) bad(where, at(g, sc::kId1, k), "id " + std::to_string(a) + " names no particle");
        if (b != Contacts::kWallId && !index.count(b))
            bad(where, at(g, sc::kId2, k), "id " + std::to_string(b) + " names no particle (nor is it -1, a wall)");
        if (a == b) bad(where, at(g, sc::kId2, k), "contact of particle " + std::to_string(a) + " with itself");
        const Vec3& n = c.normal[k];
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(std::fabs(len - 1.0) <= kUnitNormalTolerance))
            bad(where, at(g, sc::kNormal, k),
                "not a unit vector (|n| = " + std::to_string(len) + ", tolerance " +
                    std::to_string(kUnitNormalTolerance) + ")");
        if (!std::isfinite(c.friction[k]) || c.friction[k] < 0)
            bad(where, at(g, sc::kFriction, k), "must be finite and >= 0");
        std::size_t first = 0;
        bool duplicate = false;
        if (b == Contacts::kWallId) {
            const Vec3& p = c.point[k];
            const auto [it, fresh] = walls.emplace(std::make_tuple(a, p[0], p[1], p[2]), k);
            duplicate = !fresh;
            first = it->second;
        } else {
            const auto [it, fresh] = pairs.emplace(std::make_pair(std::min(a, b), std::max(a, b)), k);
            duplicate = !fresh;
            first = it->second;
        }
        if (duplicate)
            bad(where, std::string(g) + "[" + std::to_string(k) + "]",
                "duplicate contact (" + std::to_string(a) + ", " + std::to_string(b) + ") already at row " +
                    std::to_string(first));
    }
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
    const auto index = validateParticles(snap.particles, where);
    validateContacts(snap.contacts, index, where);
    if (snap.fluid) validateFluid(*snap.fluid, where);
}

} // namespace snapshot
