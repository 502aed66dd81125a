// SPDX-License-Identifier: MIT
#include "SnapshotArrays.hpp"

#include <cstring>
#include <stdexcept>

namespace yade_engine {
namespace {

template <class T>
void checkShape(const ArrayView<T>& v, std::size_t rows, std::size_t width, const char* name) {
    if (v.rows != rows || v.width != width)
        throw std::invalid_argument("write_snapshot: array '" + std::string(name) + "' has shape (" +
                                    std::to_string(v.rows) + "," + std::to_string(v.width) + "), expected (" +
                                    std::to_string(rows) + "," + std::to_string(width) + ")");
}

template <class T>
std::vector<T> copyScalars(const ArrayView<T>& v, std::size_t rows, const char* name) {
    checkShape(v, rows, 1, name);
    return std::vector<T>(v.data, v.data + rows);
}

std::vector<snapshot::Vec3> copyVectors(const ArrayView<double>& v, std::size_t rows, const char* name) {
    checkShape(v, rows, 3, name);
    std::vector<snapshot::Vec3> out(rows);
    if (rows > 0) std::memcpy(out.data(), v.data, rows * sizeof(snapshot::Vec3));
    return out;
}

} // namespace

snapshot::Snapshot toSnapshot(const SnapshotArrays& a) {
    snapshot::Snapshot s;
    s.time = a.time;
    s.step = a.step;
    s.source = a.source;
    s.domain = a.domain;

    const std::size_t n = a.id.rows;
    auto& p = s.particles;
    p.id = copyScalars(a.id, n, "id");
    p.position = copyVectors(a.position, n, "position");
    p.radius = copyScalars(a.radius, n, "radius");
    p.velocity = copyVectors(a.velocity, n, "velocity");
    p.angularVelocity = copyVectors(a.angularVelocity, n, "angular_velocity");
    p.mass = copyScalars(a.mass, n, "mass");

    const std::size_t m = a.id1.rows;
    auto& c = s.contacts;
    c.id1 = copyScalars(a.id1, m, "id1");
    c.id2 = copyScalars(a.id2, m, "id2");
    c.point = copyVectors(a.point, m, "point");
    c.normal = copyVectors(a.normal, m, "normal");
    c.forceNormal = copyVectors(a.forceNormal, m, "force_normal");
    c.forceTangential = copyVectors(a.forceTangential, m, "force_tangential");
    c.friction = copyScalars(a.friction, m, "friction");
    s.fluid = a.fluid;
    return s;
}

} // namespace yade_engine
