// SPDX-License-Identifier: MIT
#include "ArrayInput.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "ContactNetwork.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace analysis {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

template <class T>
std::string shapeOf(const ArrayArg<T>& a) {
    return a.cols == 0 ? "(" + std::to_string(a.rows) + ",)"
                       : "(" + std::to_string(a.rows) + "," + std::to_string(a.cols) + ")";
}

//! Checks that \p a has \p rows rows (any count when rows is npos) of \p cols columns (0: one-dimensional).
template <class T>
void expectShape(const ArrayArg<T>& a, const char* name, std::size_t rows, std::size_t cols, const char* want) {
    const bool ok = a.cols == cols && (rows == std::string::npos || a.rows == rows);
    if (!ok) fail(std::string(name) + ": shape " + shapeOf(a) + ", expected " + want);
}

std::string row(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

void expectFinite(const ArrayArg<double>& a, const char* name) {
    const std::size_t w = a.cols == 0 ? 1 : a.cols;
    for (std::size_t k = 0; k < a.rows * w; ++k)
        if (!std::isfinite(a.data[k])) fail(row(name, k / w) + ": non-finite value (" + std::to_string(a.data[k]) + ")");
}

void expectPositive(const ArrayArg<double>& a, const char* name) {
    for (std::size_t k = 0; k < a.rows; ++k)
        if (!std::isfinite(a.data[k]) || !(a.data[k] > 0))
            fail(row(name, k) + ": must be finite and positive, is " + std::to_string(a.data[k]));
}

std::vector<snapshot::Vec3> vectors(const ArrayArg<double>& a, std::size_t n) {
    std::vector<snapshot::Vec3> out(n, snapshot::Vec3{0, 0, 0});
    if (a.given())
        for (std::size_t i = 0; i < n; ++i) out[i] = {a.data[3 * i], a.data[3 * i + 1], a.data[3 * i + 2]};
    return out;
}

//! An (n,3) optional vector argument: absent, or finite of shape (n,3).
void optionalVectors(const ArrayArg<double>& a, const char* name, std::size_t n, const char* want) {
    if (!a.given()) return;
    expectShape(a, name, n, 3, want);
    expectFinite(a, name);
}

//! A per-row scalar given as (n,) or (1,) (the same value for all rows).
std::vector<double> perRow(const ArrayArg<double>& a, const char* name, std::size_t n, const char* want) {
    if (a.cols != 0 || (a.rows != n && a.rows != 1)) fail(std::string(name) + ": shape " + shapeOf(a) + ", expected " + want);
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = a.data[a.rows == 1 ? 0 : i];
    return out;
}

double norm(const snapshot::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

} // namespace

snapshot::Snapshot snapshotFromArrays(const ArrayInput& in) {
    snapshot::Snapshot s;
    s.source = in.source;
    s.time = in.time;
    s.domain.periodic = in.periodic;
    s.domain.gravity = in.gravity;

    // particles
    if (!in.position.given()) fail("position: required, (N,3) [m]");
    expectShape(in.position, "position", std::string::npos, 3, "(N,3)");
    const std::size_t n = in.position.rows;
    const std::string nv = "(" + std::to_string(n) + ",3)", ns = "(" + std::to_string(n) + ",)";
    if (!in.radius.given()) fail("radius: required, (N,) [m]");
    expectShape(in.radius, "radius", n, 0, ns.c_str());
    expectFinite(in.position, "position");
    expectPositive(in.radius, "radius");
    auto& P = s.particles;
    P.position = vectors(in.position, n);
    P.radius.assign(in.radius.data, in.radius.data + n);
    if (in.id.given()) {
        expectShape(in.id, "id", n, 0, ns.c_str());
        P.id.assign(in.id.data, in.id.data + n);
    } else {
        P.id.resize(n);
        for (std::size_t i = 0; i < n; ++i) P.id[i] = static_cast<std::int64_t>(i);
    }
    std::unordered_map<std::int64_t, std::size_t> index;
    index.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (P.id[i] < 0) fail(row("id", i) + ": negative particle id " + std::to_string(P.id[i]));
        const auto [it, fresh] = index.emplace(P.id[i], i);
        if (!fresh)
            fail(row("id", i) + ": duplicate particle id " + std::to_string(P.id[i]) + " (also at row " +
                 std::to_string(it->second) + ")");
    }
    optionalVectors(in.velocity, "velocity", n, nv.c_str());
    optionalVectors(in.angularVelocity, "angular_velocity", n, nv.c_str());
    P.velocity = vectors(in.velocity, n);
    P.angularVelocity = vectors(in.angularVelocity, n);
    if (in.density.given() && in.mass.given()) fail("density, mass: give one of them");
    if (in.mass.given()) {
        expectShape(in.mass, "mass", n, 0, ns.c_str());
        expectPositive(in.mass, "mass");
        P.mass.assign(in.mass.data, in.mass.data + n);
    } else if (in.density.given()) {
        P.density = perRow(in.density, "density", n, (ns + " or (1,)").c_str());
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(P.density[i]) || !(P.density[i] > 0))
                fail(row("density", i) + ": must be finite and positive, is " + std::to_string(P.density[i]));
    } else if (n > 0) {
        P.density.assign(n, kDefaultDensity);
    }

    // the box: given, or the spheres' bounding box
    if (in.box) {
        const auto& b = *in.box;
        for (int a = 0; a < 3; ++a) {
            if (!std::isfinite(b[2 * a]) || !std::isfinite(b[2 * a + 1])) fail("box: non-finite value");
            if (!(b[2 * a] < b[2 * a + 1]))
                fail("box: the upper bound must exceed the lower one on every axis (axis " + std::string(1, char('x' + a)) + ")");
            s.domain.boxMin[a] = b[2 * a];
            s.domain.boxMax[a] = b[2 * a + 1];
        }
    } else {
        for (int a = 0; a < 3; ++a) {
            if (in.periodic[a]) fail("box: required on a periodic axis (the cell bounds)");
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (std::size_t i = 0; i < n; ++i) {
                lo = std::min(lo, P.position[i][a] - P.radius[i]);
                hi = std::max(hi, P.position[i][a] + P.radius[i]);
            }
            if (n == 0) lo = 0, hi = 1;
            s.domain.boxMin[a] = lo;
            s.domain.boxMax[a] = hi;
        }
    }
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(in.gravity[a])) fail("gravity: non-finite value");

    // particle-particle contacts
    if (!in.pairs.given() && !in.forceNormal.given()) {
        // no contacts: allowed (a loose packing); friction is then not needed
    }
    const std::size_t m = in.pairs.given() ? in.pairs.rows : 0;
    if (in.pairs.given()) expectShape(in.pairs, "pairs", std::string::npos, 2, "(M,2) particle ids");
    const std::string mv = "(" + std::to_string(m) + ",3)", ms = "(" + std::to_string(m) + ",)";
    auto& C = s.contacts;
    C.reserve(m + in.wallParticle.rows);
    std::vector<double> fnScalar, mu;
    if (m > 0) {
        if (!in.forceNormal.given()) fail("force_normal: required with pairs, (M,3) or (M,) [N]");
        if (in.forceNormal.cols == 0) expectShape(in.forceNormal, "force_normal", m, 0, (mv + " or " + ms).c_str());
        else expectShape(in.forceNormal, "force_normal", m, 3, (mv + " or " + ms).c_str());
        expectFinite(in.forceNormal, "force_normal");
        optionalVectors(in.forceTangential, "force_tangential", m, mv.c_str());
        optionalVectors(in.normal, "normal", m, mv.c_str());
        optionalVectors(in.point, "point", m, mv.c_str());
        if (!in.friction.given()) fail("friction: required with pairs, (M,) or (1,) Coulomb coefficient");
        mu = perRow(in.friction, "friction", m, (ms + " or (1,)").c_str());
        for (std::size_t k = 0; k < m; ++k)
            if (!std::isfinite(mu[k]) || mu[k] < 0) fail(row("friction", k) + ": must be finite and >= 0, is " + std::to_string(mu[k]));
    }
    for (std::size_t k = 0; k < m; ++k) {
        std::size_t ends[2];
        for (int e = 0; e < 2; ++e) {
            const std::int64_t id = in.pairs.data[2 * k + e];
            const auto it = index.find(id);
            if (it == index.end())
                fail("pairs[" + std::to_string(k) + ", " + std::to_string(e) + "]: id " + std::to_string(id) +
                     " names no particle" + (in.id.given() ? "" : " (without id, pairs hold rows 0.." + std::to_string(n ? n - 1 : 0) + ")"));
            ends[e] = it->second;
        }
        if (ends[0] == ends[1]) fail(row("pairs", k) + ": a contact of particle " + std::to_string(P.id[ends[0]]) + " with itself");
        const auto& x1 = P.position[ends[0]];
        const auto& x2 = P.position[ends[1]];
        snapshot::Vec3 nrm;
        if (in.normal.given()) {
            nrm = {in.normal.data[3 * k], in.normal.data[3 * k + 1], in.normal.data[3 * k + 2]};
            if (!(std::fabs(norm(nrm) - 1.0) <= snapshot::kUnitNormalTolerance))
                fail(row("normal", k) + ": not a unit vector (|n| = " + std::to_string(norm(nrm)) + ")");
        } else {
            const snapshot::Vec3 d = minimumImage(x2, x1, s.domain);
            const double L = norm(d);
            if (!(L > 0)) fail(row("pairs", k) + ": the two centres coincide (no normal; give normal)");
            nrm = {d[0] / L, d[1] / L, d[2] / L};
        }
        snapshot::Vec3 cp;
        if (in.point.given()) {
            cp = {in.point.data[3 * k], in.point.data[3 * k + 1], in.point.data[3 * k + 2]};
        } else {
            const double r1 = P.radius[ends[0]], r2 = P.radius[ends[1]];
            const snapshot::Vec3 d = minimumImage(x2, x1, s.domain);
            for (int a = 0; a < 3; ++a) cp[a] = x1[a] + d[a] * r1 / (r1 + r2);
        }
        snapshot::Vec3 fn;
        if (in.forceNormal.cols == 0) {
            const double f = in.forceNormal.data[k];
            fn = {-f * nrm[0], -f * nrm[1], -f * nrm[2]};
        } else {
            fn = {in.forceNormal.data[3 * k], in.forceNormal.data[3 * k + 1], in.forceNormal.data[3 * k + 2]};
        }
        const snapshot::Vec3 ft = in.forceTangential.given()
                                      ? snapshot::Vec3{in.forceTangential.data[3 * k], in.forceTangential.data[3 * k + 1],
                                                       in.forceTangential.data[3 * k + 2]}
                                      : snapshot::Vec3{0, 0, 0};
        C.add(P.id[ends[0]], P.id[ends[1]], cp, nrm, fn, ft, mu[k]);
    }

    // wall contacts
    if (in.wallParticle.given()) {
        const std::size_t w = in.wallParticle.rows;
        expectShape(in.wallParticle, "wall_particle", w, 0, "(W,)");
        const std::string wv = "(" + std::to_string(w) + ",3)", wsc = "(" + std::to_string(w) + ",)";
        if (!in.wallPoint.given()) fail("wall_point: required with wall_particle, (W,3) [m]");
        optionalVectors(in.wallPoint, "wall_point", w, wv.c_str());
        if (!in.wallForceNormal.given()) fail("wall_force_normal: required with wall_particle, (W,3) or (W,) [N]");
        expectShape(in.wallForceNormal, "wall_force_normal", w, in.wallForceNormal.cols == 0 ? 0 : 3,
                    (wv + " or " + wsc).c_str());
        expectFinite(in.wallForceNormal, "wall_force_normal");
        optionalVectors(in.wallForceTangential, "wall_force_tangential", w, wv.c_str());
        const double wallMu = mu.empty() ? 0.0 : mu.front();
        for (std::size_t k = 0; k < w; ++k) {
            const auto it = index.find(in.wallParticle.data[k]);
            if (it == index.end())
                fail(row("wall_particle", k) + ": id " + std::to_string(in.wallParticle.data[k]) + " names no particle");
            const auto& x = P.position[it->second];
            const snapshot::Vec3 cp{in.wallPoint.data[3 * k], in.wallPoint.data[3 * k + 1], in.wallPoint.data[3 * k + 2]};
            const snapshot::Vec3 d{cp[0] - x[0], cp[1] - x[1], cp[2] - x[2]};
            const double L = norm(d);
            if (!(L > 0)) fail(row("wall_point", k) + ": at the particle's centre (no normal)");
            const snapshot::Vec3 nrm{d[0] / L, d[1] / L, d[2] / L};
            snapshot::Vec3 fn;
            if (in.wallForceNormal.cols == 0) {
                const double f = in.wallForceNormal.data[k];
                fn = {-f * nrm[0], -f * nrm[1], -f * nrm[2]};
            } else {
                fn = {in.wallForceNormal.data[3 * k], in.wallForceNormal.data[3 * k + 1], in.wallForceNormal.data[3 * k + 2]};
            }
            const snapshot::Vec3 ft = in.wallForceTangential.given()
                                          ? snapshot::Vec3{in.wallForceTangential.data[3 * k],
                                                           in.wallForceTangential.data[3 * k + 1],
                                                           in.wallForceTangential.data[3 * k + 2]}
                                          : snapshot::Vec3{0, 0, 0};
            C.add(P.id[it->second], snapshot::Contacts::kWallId, cp, nrm, fn, ft, wallMu);
        }
    }
    try {
        snapshot::validate(s, "arrays"); // what is left: duplicate contacts
    } catch (const snapshot::SnapshotError& e) {
        fail(std::string(e.what()) + " (/contacts rows: pairs first, then the wall contacts)");
    }
    return s;
}

} // namespace analysis
