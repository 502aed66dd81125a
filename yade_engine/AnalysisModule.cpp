// SPDX-License-Identifier: MIT
/*! \file AnalysisModule.cpp
    \brief pybind11 bindings of the analysis library, module fluidise._analysis (binding code only: the
    logic lives in analysis/; the Python API with its documentation is fluidise/analysis.py). A module
    of its own, so that the coupling core (yade_engine, _fluidise) stays free of the analysis metrics. */
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>

#include "ArrayInput.hpp"
#include "BrokenContacts.hpp"
#include "ConstraintRatio.hpp"
#include "ContactNetwork.hpp"
#include "CoordinationNumber.hpp"
#include "CriticalOnset.hpp"
#include "HydraulicGradient.hpp"
#include "LayerBinning.hpp"
#include "SeriesAnalysis.hpp"
#include "SlidingIndex.hpp"
#include "StableFraction.hpp"
#include "Stress.hpp"
#include "VoidRatio.hpp"
#include "export/ExportSeries.hpp"
#include "export/StagedFiles.hpp"
#include "import/LiggghtsReader.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace py = pybind11;
using snapshot::Snapshot;

namespace {

template <class T>
using CArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

//! A read-only NumPy view of \p n rows of \p cols values at \p data (cols 0: one-dimensional), kept
//! alive by \p owner (the Python object holding the C++ storage).
template <class T>
py::array view(const T* data, std::size_t n, std::size_t cols, const py::object& owner) {
    std::vector<py::ssize_t> shape{py::ssize_t(n)}, strides{py::ssize_t(sizeof(T) * (cols ? cols : 1))};
    if (cols) {
        shape.push_back(py::ssize_t(cols));
        strides.push_back(py::ssize_t(sizeof(T)));
    }
    py::array a(py::dtype::of<T>(), shape, strides, n ? data : nullptr, owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}
template <class T>
py::array column(const std::vector<T>& v, const py::object& owner) { return view(v.data(), v.size(), 0, owner); }
py::array rows3(const std::vector<snapshot::Vec3>& v, const py::object& owner) {
    return view(v.empty() ? nullptr : v.front().data(), v.size(), 3, owner);
}

//! An optional array argument (None: not given), converted to a C-contiguous array kept in \p keep.
template <class T>
analysis::ArrayArg<T> arg(const py::object& o, const char* name, std::vector<py::object>& keep) {
    analysis::ArrayArg<T> a;
    if (o.is_none()) return a;
    CArray<T> c;
    try {
        c = CArray<T>::ensure(o);
    } catch (const py::error_already_set&) {
    }
    if (!c) throw std::invalid_argument(std::string(name) + ": not a numeric array");
    if (c.ndim() > 2 || c.ndim() < 1)
        throw std::invalid_argument(std::string(name) + ": " + std::to_string(c.ndim()) + " dimensions, expected 1 or 2");
    keep.push_back(c);
    a.data = c.data();
    a.rows = std::size_t(c.shape(0));
    a.cols = c.ndim() == 2 ? std::size_t(c.shape(1)) : 0;
    a.present = true;
    return a;
}

std::shared_ptr<Snapshot> fromArrays(const py::object& position, const py::object& radius, const py::object& pairs,
                                     const py::object& forceNormal, const py::object& friction,
                                     const py::object& forceTangential, const py::object& id, const py::object& normal,
                                     const py::object& point, const py::object& velocity,
                                     const py::object& angularVelocity, const py::object& density,
                                     const py::object& mass, const py::object& wallParticle,
                                     const py::object& wallPoint, const py::object& wallForceNormal,
                                     const py::object& wallForceTangential,
                                     const std::optional<std::array<double, 6>>& box,
                                     const std::array<bool, 3>& periodic, const snapshot::Vec3& gravity, double time,
                                     const std::string& source) {
    std::vector<py::object> keep;
    analysis::ArrayInput in;
    in.position = arg<double>(position, "position", keep);
    in.radius = arg<double>(radius, "radius", keep);
    in.pairs = arg<std::int64_t>(pairs, "pairs", keep);
    in.forceNormal = arg<double>(forceNormal, "force_normal", keep);
    in.friction = arg<double>(friction, "friction", keep);
    in.forceTangential = arg<double>(forceTangential, "force_tangential", keep);
    in.id = arg<std::int64_t>(id, "id", keep);
    in.normal = arg<double>(normal, "normal", keep);
    in.point = arg<double>(point, "point", keep);
    in.velocity = arg<double>(velocity, "velocity", keep);
    in.angularVelocity = arg<double>(angularVelocity, "angular_velocity", keep);
    in.density = arg<double>(density, "density", keep);
    in.mass = arg<double>(mass, "mass", keep);
    in.wallParticle = arg<std::int64_t>(wallParticle, "wall_particle", keep);
    in.wallPoint = arg<double>(wallPoint, "wall_point", keep);
    in.wallForceNormal = arg<double>(wallForceNormal, "wall_force_normal", keep);
    in.wallForceTangential = arg<double>(wallForceTangential, "wall_force_tangential", keep);
    in.box = box;
    in.periodic = periodic;
    in.gravity = gravity;
    in.time = time;
    in.source = source;
    return std::make_shared<Snapshot>(analysis::snapshotFromArrays(in));
}

std::shared_ptr<Snapshot> fromLiggghts(const std::string& atoms, const std::string& pairs, const std::string& walls,
                                       double friction, const std::optional<std::array<double, 6>>& box,
                                       const std::string& wallsStl, const std::string& pairColumns,
                                       const std::string& wallColumns, double timestep, double density,
                                       const snapshot::Vec3& gravity) {
    importer::LiggghtsOptions o;
    o.atomsPath = atoms;
    o.pairsPath = pairs;
    o.wallsPath = walls;
    o.friction = friction;
    o.box = box;
    o.wallsStlPath = wallsStl;
    o.pairColumns = pairColumns;
    o.wallColumns = wallColumns;
    o.timestep = timestep;
    o.density = density;
    o.gravity = gravity;
    return std::make_shared<Snapshot>(importer::readLiggghts(o));
}

//! Per-group values of a metric as arrays over the groups layer 1..n_L then the bed (n_L + 1 values).
template <class M, class R, class T>
py::array_t<T> groups(const M& m, int n, T R::*field) {
    std::vector<T> v(std::size_t(n) + 1);
    for (int g = 0; g <= n; ++g) v[std::size_t(g)] = (g < n ? m.getLayer(g + 1) : m.getBed()).*field;
    return py::array_t<T>(py::ssize_t(v.size()), v.data());
}

analysis::LayerBinning::Params layerParams(int layers, int axis, const std::optional<double>& floor,
                                           const std::optional<double>& top, double excludeBottom) {
    analysis::LayerBinning::Params p;
    p.layers = layers;
    p.axis = axis;
    p.floor = floor;
    p.top = top;
    p.excludeBottom = excludeBottom;
    return p;
}

std::string tableJson(const analysis::LayerTable& t) {
    std::ostringstream os;
    t.writeJson(os);
    return os.str();
}
std::string tableCsv(const analysis::LayerTable& t) {
    std::ostringstream os;
    t.writeCsv(os);
    return os.str();
}

} // namespace

PYBIND11_MODULE(_analysis, m) {
    m.doc() = "fluidise analysis core (C++ metric classes; use fluidise.analysis)";
    py::register_exception<snapshot::SnapshotError>(m, "SnapshotError", PyExc_ValueError);
    py::register_exception<importer::ImportError>(m, "ImportError", PyExc_ValueError);
    py::register_exception<analysis::SeriesError>(m, "SeriesError", PyExc_ValueError);
    py::register_exception<analysis::OutputError>(m, "OutputError", PyExc_OSError);
    // the lift-off test of the onset (a bed has lifted off its floor when the bottom layer's sigma'/sigma'0 is
    // below it): CriticalOnset's default, the one definition
    m.attr("LIFT_OFF_SIGMA_RATIO") = analysis::CriticalOnset::Params{}.sigmaRatio;

    py::class_<snapshot::Domain>(m, "Domain")
        .def_readonly("box_min", &snapshot::Domain::boxMin)
        .def_readonly("box_max", &snapshot::Domain::boxMax)
        .def_readonly("gravity", &snapshot::Domain::gravity)
        .def_readonly("periodic", &snapshot::Domain::periodic);

    py::class_<Snapshot, std::shared_ptr<Snapshot>>(m, "Snapshot")
        .def_static("read", [](const std::string& p) { return std::make_shared<Snapshot>(snapshot::readSnapshot(p)); },
                    py::arg("path"))
        .def_static("from_arrays", &fromArrays, py::arg("position"), py::arg("radius"), py::arg("pairs"),
                    py::arg("force_normal"), py::arg("friction"), py::arg("force_tangential"), py::arg("id"),
                    py::arg("normal"), py::arg("point"), py::arg("velocity"), py::arg("angular_velocity"),
                    py::arg("density"), py::arg("mass"), py::arg("wall_particle"), py::arg("wall_point"),
                    py::arg("wall_force_normal"), py::arg("wall_force_tangential"), py::arg("box"),
                    py::arg("periodic"), py::arg("gravity"), py::arg("time"), py::arg("source"))
        .def_static("from_liggghts", &fromLiggghts, py::arg("atoms"), py::arg("pairs"), py::arg("walls"),
                    py::arg("friction"), py::arg("box"), py::arg("walls_stl"), py::arg("pair_columns"),
                    py::arg("wall_columns"), py::arg("timestep"), py::arg("density"), py::arg("gravity"))
        .def("write", [](const Snapshot& s, const std::string& p) { snapshot::writeSnapshot(p, s); }, py::arg("path"))
        .def_readonly("time", &Snapshot::time)
        .def_readonly("step", &Snapshot::step)
        .def_readonly("source", &Snapshot::source)
        .def_readonly("domain", &Snapshot::domain)
        .def_property_readonly("has_fluid", [](const Snapshot& s) { return s.fluid.has_value(); })
        .def_property_readonly("num_particles", [](const Snapshot& s) { return s.particles.size(); })
        .def_property_readonly("num_contacts", [](const Snapshot& s) { return s.contacts.size(); })
        .def_property_readonly("id", [](py::object self) { return column(self.cast<const Snapshot&>().particles.id, self); })
        .def_property_readonly("position",
                               [](py::object self) { return rows3(self.cast<const Snapshot&>().particles.position, self); })
        .def_property_readonly("radius",
                               [](py::object self) { return column(self.cast<const Snapshot&>().particles.radius, self); })
        .def_property_readonly("velocity",
                               [](py::object self) { return rows3(self.cast<const Snapshot&>().particles.velocity, self); })
        .def_property_readonly("angular_velocity", [](py::object self) {
            return rows3(self.cast<const Snapshot&>().particles.angularVelocity, self);
        })
        .def_property_readonly("mass", [](const Snapshot& s) { // computed from density when stored so
            std::vector<double> mass(s.particles.size());
            for (std::size_t i = 0; i < mass.size(); ++i) mass[i] = s.particles.massOf(i);
            return py::array_t<double>(py::ssize_t(mass.size()), mass.data());
        })
        .def_property_readonly("id1", [](py::object self) { return column(self.cast<const Snapshot&>().contacts.id1, self); })
        .def_property_readonly("id2", [](py::object self) { return column(self.cast<const Snapshot&>().contacts.id2, self); })
        .def_property_readonly("point", [](py::object self) { return rows3(self.cast<const Snapshot&>().contacts.point, self); })
        .def_property_readonly("normal", [](py::object self) { return rows3(self.cast<const Snapshot&>().contacts.normal, self); })
        .def_property_readonly("force_normal",
                               [](py::object self) { return rows3(self.cast<const Snapshot&>().contacts.forceNormal, self); })
        .def_property_readonly("force_tangential", [](py::object self) {
            return rows3(self.cast<const Snapshot&>().contacts.forceTangential, self);
        })
        .def_property_readonly("friction",
                               [](py::object self) { return column(self.cast<const Snapshot&>().contacts.friction, self); })
        .def_property_readonly("fluid_z", [](py::object self) {
            const auto& s = self.cast<const Snapshot&>();
            return s.fluid ? py::object(column(s.fluid->profileZ, self)) : py::object(py::none());
        })
        .def_property_readonly("fluid_pressure", [](py::object self) {
            const auto& s = self.cast<const Snapshot&>();
            return s.fluid ? py::object(column(s.fluid->pressure, self)) : py::object(py::none());
        });

    py::class_<analysis::ContactNetwork>(m, "ContactNetwork")
        .def(py::init<const Snapshot&>(), py::arg("snapshot"), py::keep_alive<1, 2>())
        .def_property_readonly("num_particles", &analysis::ContactNetwork::numParticles)
        .def_property_readonly("num_contacts", &analysis::ContactNetwork::numContacts)
        .def_property_readonly("num_wall_contacts", &analysis::ContactNetwork::numWallContacts)
        .def_property_readonly("offsets", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().offsets(), self); })
        .def_property_readonly("incident", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().incident(), self); })
        .def_property_readonly("first", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().firsts(), self); })
        .def_property_readonly("second", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().seconds(), self); })
        .def_property_readonly("source", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().sources(), self); })
        .def_property_readonly("normal_force", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().normalForces(), self); })
        .def_property_readonly("tangential_force", [](py::object self) { return column(self.cast<const analysis::ContactNetwork&>().tangentialForces(), self); })
        .def_property_readonly("counts", [](const analysis::ContactNetwork& n) {
            py::array_t<std::uint32_t> out(py::ssize_t(n.numParticles()));
            auto a = out.mutable_unchecked<1>();
            for (std::size_t p = 0; p < n.numParticles(); ++p) a(py::ssize_t(p)) = n.count(p);
            return out;
        });

    py::class_<analysis::LayerBounds>(m, "LayerBounds")
        .def_readonly("axis", &analysis::LayerBounds::axis)
        .def_readonly("n", &analysis::LayerBounds::n)
        .def_readonly("floor", &analysis::LayerBounds::floor)
        .def_readonly("lo", &analysis::LayerBounds::lo)
        .def_readonly("hi", &analysis::LayerBounds::hi)
        .def_readonly("area", &analysis::LayerBounds::area)
        .def_property_readonly("height", &analysis::LayerBounds::height)
        .def("z_min", &analysis::LayerBounds::zMin, py::arg("layer"))
        .def("z_max", &analysis::LayerBounds::zMax, py::arg("layer"));

    py::class_<analysis::LayerBinning>(m, "LayerBinning")
        .def(py::init([](int layers, int axis, std::optional<double> floor, std::optional<double> top, double ex) {
                 return std::make_unique<analysis::LayerBinning>(layerParams(layers, axis, floor, top, ex));
             }),
             py::arg("layers"), py::arg("axis"), py::arg("floor"), py::arg("top"), py::arg("exclude_bottom"))
        .def("compute", py::overload_cast<const Snapshot&>(&analysis::LayerBinning::compute), py::arg("snapshot"))
        .def("compute", py::overload_cast<const Snapshot&, const analysis::LayerBounds&>(&analysis::LayerBinning::compute),
             py::arg("snapshot"), py::arg("bounds"))
        .def_property_readonly("bounds", &analysis::LayerBinning::bounds)
        .def_property_readonly("num_layers", &analysis::LayerBinning::numLayers)
        .def_property_readonly("layer_of", [](py::object self) { return column(self.cast<const analysis::LayerBinning&>().layerOf(), self); })
        .def("size", &analysis::LayerBinning::size, py::arg("layer"))
        .def_property_readonly("bed_size", &analysis::LayerBinning::bedSize)
        .def_property_readonly("volume", &analysis::LayerBinning::volume)
        .def_property_readonly("bed_volume", &analysis::LayerBinning::bedVolume);

    using analysis::ContactNetwork;
    using analysis::LayerBinning;
    using CN = analysis::CoordinationNumber;
    py::class_<CN>(m, "CoordinationNumber")
        .def(py::init<>())
        .def("compute", &CN::compute, py::arg("network"), py::arg("layers"))
        .def_property_readonly("d50", &CN::getD50)
        .def_property_readonly("d85", &CN::getD85)
        .def("groups", [](const CN& c, int n) {
            py::dict d;
            d["N_p"] = groups(c, n, &CN::Result::Np);
            d["N_c"] = groups(c, n, &CN::Result::Nc);
            d["Z"] = groups(c, n, &CN::Result::Z);
            d["Z_d50"] = groups(c, n, &CN::Result::Zd50);
            d["Z_d85"] = groups(c, n, &CN::Result::Zd85);
            d["Z50"] = groups(c, n, &CN::Result::Z50);
            d["Z_in_layer"] = groups(c, n, &CN::Result::ZinLayer);
            py::list cdf;
            for (int g = 0; g <= n; ++g) cdf.append(py::array_t<double>(py::cast((g < n ? c.getLayer(g + 1) : c.getBed()).cdf)));
            d["Z_cdf"] = cdf;
            return d;
        }, py::arg("num_layers"));

    using SF = analysis::StableFraction;
    py::class_<SF>(m, "StableFraction")
        .def(py::init([](unsigned minContacts) { return SF(SF::Params{minContacts}); }), py::arg("min_contacts"))
        .def("compute", &SF::compute, py::arg("network"), py::arg("layers"))
        .def("stable", [](const SF& s, const ContactNetwork& net) {
            py::array_t<bool> out(py::ssize_t(net.numParticles()));
            auto a = out.mutable_unchecked<1>();
            for (std::size_t p = 0; p < net.numParticles(); ++p) a(py::ssize_t(p)) = s.isStable(net, p);
            return out;
        }, py::arg("network"))
        .def("groups", [](const SF& s, int n) {
            py::dict d;
            d["stable"] = groups(s, n, &SF::Result::stable);
            d["Ms"] = groups(s, n, &SF::Result::Ms);
            return d;
        }, py::arg("num_layers"));

    using SI = analysis::SlidingIndex;
    py::class_<SI>(m, "SlidingIndex")
        .def(py::init([](double tol, int bins) { return SI(SI::Params{tol, bins}); }), py::arg("tolerance"), py::arg("bins"))
        .def("compute", &SI::compute, py::arg("network"), py::arg("layers"))
        .def_property_readonly("si", [](py::object self) { return column(self.cast<const SI&>().getSi(), self); })
        .def_property_readonly("sliding", [](const SI& s) {
            py::array_t<bool> out(py::ssize_t(s.getSi().size()));
            auto a = out.mutable_unchecked<1>();
            for (std::size_t k = 0; k < s.getSi().size(); ++k) a(py::ssize_t(k)) = s.isSliding(k);
            return out;
        })
        .def("groups", [](const SI& s, int n) {
            py::dict d;
            d["incidences"] = groups(s, n, &SI::Result::incidences);
            d["sliding"] = groups(s, n, &SI::Result::sliding);
            d["Sc"] = groups(s, n, &SI::Result::Sc);
            d["Si_mean"] = groups(s, n, &SI::Result::SiMean);
            d["Si_max"] = groups(s, n, &SI::Result::SiMax);
            d["mean_fn"] = groups(s, n, &SI::Result::meanFn);
            d["N_strong"] = groups(s, n, &SI::Result::strong);
            d["N_weak"] = groups(s, n, &SI::Result::weak);
            d["Sc_strong"] = groups(s, n, &SI::Result::ScStrong);
            d["Sc_weak"] = groups(s, n, &SI::Result::ScWeak);
            std::vector<std::vector<std::size_t>> h;
            for (int g = 0; g <= n; ++g) h.push_back((g < n ? s.getLayer(g + 1) : s.getBed()).histogram);
            d["Si_hist"] = py::array_t<std::size_t>(py::cast(h));
            return d;
        }, py::arg("num_layers"));

    using CR = analysis::ConstraintRatio;
    py::class_<CR>(m, "ConstraintRatio")
        .def(py::init<>())
        .def("compute", &CR::compute, py::arg("network"), py::arg("layers"), py::arg("coordination"), py::arg("sliding"))
        .def("groups", [](const CR& c, int n) {
            py::dict d;
            d["R"] = groups(c, n, &CR::Result::R);
            return d;
        }, py::arg("num_layers"));

    using BC = analysis::BrokenContacts;
    py::class_<BC>(m, "BrokenContacts")
        .def(py::init<>())
        .def("compute", &BC::compute, py::arg("network"), py::arg("reference_layers"), py::arg("reference_network"))
        .def_property_readonly("broken_of", [](py::object self) { return column(self.cast<const BC&>().getBrokenOf(), self); })
        .def("groups", [](const BC& b, int n) {
            py::dict d;
            d["reference_incidences"] = groups(b, n, &BC::Result::referenceIncidences);
            d["broken"] = groups(b, n, &BC::Result::broken);
            d["B_R"] = groups(b, n, &BC::Result::BR);
            return d;
        }, py::arg("num_layers"));

    using ST = analysis::Stress;
    py::class_<ST>(m, "Stress")
        .def(py::init<>())
        .def("compute", &ST::compute, py::arg("network"), py::arg("layers"))
        .def("groups", [](const ST& s, int n) {
            py::array_t<double> sigma({py::ssize_t(n + 1), py::ssize_t(3), py::ssize_t(3)});
            auto a = sigma.mutable_unchecked<3>();
            for (int g = 0; g <= n; ++g) {
                const auto& S = (g < n ? s.getLayer(g + 1) : s.getBed()).sigma;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) a(g, i, j) = S(i, j);
            }
            py::dict d;
            d["sigma"] = sigma;
            d["K"] = groups(s, n, &ST::Result::K);
            return d;
        }, py::arg("num_layers"));

    using VR = analysis::VoidRatio;
    py::class_<VR>(m, "VoidRatio")
        .def(py::init<>())
        .def("compute", &VR::compute, py::arg("snapshot"), py::arg("layers"))
        .def_property_readonly("S2", &VR::getS2)
        .def("groups", [](const VR& v, int n) {
            py::dict d;
            d["solid_volume"] = groups(v, n, &VR::Result::solidVolume);
            d["e"] = groups(v, n, &VR::Result::e);
            return d;
        }, py::arg("num_layers"));

    using HG = analysis::HydraulicGradient;
    py::class_<HG>(m, "HydraulicGradient")
        .def(py::init<>())
        .def("compute", &HG::compute, py::arg("snapshot"), py::arg("layers"))
        .def("groups", [](const HG& h, int n) {
            py::dict d;
            d["p_bottom"] = groups(h, n, &HG::Result::pBottom);
            d["p_top"] = groups(h, n, &HG::Result::pTop);
            d["i_hyd"] = groups(h, n, &HG::Result::iHyd);
            return d;
        }, py::arg("num_layers"));

    py::class_<analysis::LayerTable>(m, "LayerTable")
        .def("to_json", &tableJson, "the document `fluidise analyse --format json` writes")
        .def("to_csv", &tableCsv, "the table `fluidise analyse --format csv` writes");

    m.def("export_series",
          [](const std::vector<std::string>& files, const std::string& dir, int layers, int axis,
             std::optional<double> floor, std::optional<double> top, double ex, double slideTol,
             const std::optional<std::string>& reference) {
              analysis::SnapshotViews::Params p;
              p.layers = layerParams(layers, axis, floor, top, ex);
              p.slideTolerance = slideTol;
              analysis::ExportedSeries e;
              {
                  py::gil_scoped_release release;
                  e = analysis::exportSeries(files, dir, p, reference);
              }
              py::list snaps;
              for (const auto& s : e.snapshots) {
                  py::dict d;
                  d["snapshot"] = s.snapshot;
                  d["particles"] = s.particles;
                  d["contacts"] = s.contacts;
                  d["fluid"] = s.fluid ? py::object(py::str(*s.fluid)) : py::object(py::none());
                  snaps.append(d);
              }
              py::dict out;
              out["series"] = e.series;
              out["snapshots"] = snaps;
              out["messages"] = e.messages;
              return out;
          },
          py::arg("files"), py::arg("dir"), py::arg("layers"), py::arg("axis"), py::arg("floor"), py::arg("top"),
          py::arg("exclude_bottom"), py::arg("slide_tol"), py::arg("reference"));

    using SA = analysis::SeriesAnalysis;
    py::class_<SA>(m, "SeriesAnalysis")
        .def(py::init([](int layers, int axis, std::optional<double> floor, std::optional<double> top, double ex,
                         double slideTol, int histBins, const std::optional<std::string>& metrics, bool critical) {
                 SA::Params p;
                 p.analysis.layers = layerParams(layers, axis, floor, top, ex);
                 p.analysis.slideTolerance = slideTol;
                 p.analysis.histogramBins = histBins;
                 p.explicitMetrics = metrics.has_value();
                 if (metrics) p.analysis.metrics = analysis::MetricSet::parse(*metrics);
                 p.critical = critical;
                 return std::make_unique<SA>(p);
             }),
             py::arg("layers"), py::arg("axis"), py::arg("floor"), py::arg("top"), py::arg("exclude_bottom"),
             py::arg("slide_tol"), py::arg("hist_bins"), py::arg("metrics"), py::arg("critical"))
        .def("set_reference", py::overload_cast<const std::string&>(&SA::setReference), py::arg("file"))
        .def("set_reference", py::overload_cast<const Snapshot&, const std::string&>(&SA::setReference),
             py::arg("snapshot"), py::arg("name"))
        .def("set_prior", &SA::setPrior, py::arg("json_file"))
        .def("add", py::overload_cast<const std::string&>(&SA::add), py::arg("file"),
             py::call_guard<py::gil_scoped_release>())
        .def("add", py::overload_cast<const Snapshot&, const std::string&>(&SA::add), py::arg("snapshot"),
             py::arg("name"), py::call_guard<py::gil_scoped_release>())
        .def("finish", &SA::finish)
        .def_property_readonly("messages", &SA::messages);
}
