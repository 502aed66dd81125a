// SPDX-License-Identifier: MIT
/*! \file module.cpp
    \brief pybind11 bindings of the YADE coupling (binding code only; the logic lives in yade_engine/). */
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "snapshot/SnapshotIO.hpp"
#include "yade_engine/SnapshotArrays.hpp"
#ifdef FLUIDISE_HAVE_COUPLER
#include "yade_engine/Coupler.hpp"
#endif

namespace py = pybind11;
using namespace yade_engine;

namespace {

template <class T>
using CArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

//! Views one entry of the dict; keeps the converted array alive in \p keep.
template <class T>
ArrayView<T> view(const py::dict& d, const char* key, std::size_t width, std::vector<py::object>& keep) {
    if (!d.contains(key)) throw std::invalid_argument(std::string("write_snapshot: missing array '") + key + "'");
    CArray<T> a = CArray<T>::ensure(d[key]);
    if (!a) throw std::invalid_argument(std::string("write_snapshot: '") + key + "' is not a numeric array");
    keep.push_back(a);
    const std::size_t rows = a.ndim() >= 1 ? static_cast<std::size_t>(a.shape(0)) : 0;
    const std::size_t w = a.ndim() == 2 ? static_cast<std::size_t>(a.shape(1)) : (a.ndim() == 1 ? 1 : 0);
    if (width == 3 && a.ndim() == 1 && rows == 0) return {a.data(), 0, 3}; // empty (0,) for an empty list
    return {a.data(), rows, w};
}

snapshot::Vec3 vec3(const py::dict& d, const char* key) {
    auto t = d[key].cast<std::array<double, 3>>();
    return {t[0], t[1], t[2]};
}

void writeSnapshotFromDict(const std::string& path, const py::dict& d, const std::string& source,
                           const py::object& coupler) {
    std::vector<py::object> keep;
    SnapshotArrays a;
    a.time = d["time"].cast<double>();
    a.step = d["step"].cast<std::int64_t>();
    a.source = source;
    a.domain.boxMin = vec3(d, "box_min");
    a.domain.boxMax = vec3(d, "box_max");
    a.domain.gravity = vec3(d, "gravity");
    const auto per = d["periodic"].cast<std::array<int, 3>>();
    a.domain.periodic = {per[0] != 0, per[1] != 0, per[2] != 0};
    a.id = view<std::int64_t>(d, "id", 1, keep);
    a.position = view<double>(d, "position", 3, keep);
    a.radius = view<double>(d, "radius", 1, keep);
    a.velocity = view<double>(d, "velocity", 3, keep);
    a.angularVelocity = view<double>(d, "angular_velocity", 3, keep);
    a.mass = view<double>(d, "mass", 1, keep);
    a.id1 = view<std::int64_t>(d, "id1", 1, keep);
    a.id2 = view<std::int64_t>(d, "id2", 1, keep);
    a.point = view<double>(d, "point", 3, keep);
    a.normal = view<double>(d, "normal", 3, keep);
    a.forceNormal = view<double>(d, "force_normal", 3, keep);
    a.forceTangential = view<double>(d, "force_tangential", 3, keep);
    a.friction = view<double>(d, "friction", 1, keep);
#ifdef FLUIDISE_HAVE_COUPLER
    if (!coupler.is_none()) a.fluid = coupler.cast<const Coupler&>().fluidProfile();
#else
    if (!coupler.is_none()) throw std::invalid_argument("write_snapshot: built without the LBM coupler");
#endif
    snapshot::writeSnapshot(path, toSnapshot(a));
}

} // namespace

PYBIND11_MODULE(_fluidise, m) {
    m.doc() = "fluidise core: PSM lattice-Boltzmann coupler and snapshot writer (SI units)";
    py::register_exception<snapshot::SnapshotError>(m, "SnapshotError", PyExc_ValueError);
    m.def("write_snapshot", &writeSnapshotFromDict, py::arg("path"), py::arg("arrays"), py::arg("source") = "yade",
          py::arg("coupler") = py::none(),
          "Write a schema-v1 snapshot from the dict of arrays made by fluidise.snapshot.gather (atomic).");
}
