// SPDX-License-Identifier: MIT
#include "export/SnapshotViews.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "BrokenContacts.hpp"
#include "ContactNetwork.hpp"
#include "SlidingIndex.hpp"
#include "StableFraction.hpp"

namespace analysis {

struct SnapshotViews::Reference {
    ContactNetwork net;
    LayerBinning bins;
    Reference(const snapshot::Snapshot& s, const LayerBinning::Params& p) : net(s), bins(p) { bins.compute(s); }
};

SnapshotViews::SnapshotViews(const Params& params) : params_(params) {
    LayerBinning check(params.layers);                 // validates the layer parameters
    SlidingIndex checkSi({params.slideTolerance, 1});  // and the tolerance
}

SnapshotViews::~SnapshotViews() = default;

void SnapshotViews::setReference(const snapshot::Snapshot& ref) {
    ref_ = std::make_unique<Reference>(ref, params_.layers);
}

namespace {

vtk::UnstructuredGrid particleGrid(const ContactNetwork& net, const LayerBinning& bins, const BrokenContacts* broken) {
    const auto& P = net.snapshot().particles;
    const std::size_t n = P.size();
    vtk::UnstructuredGrid g;
    g.points.reserve(3 * n);
    for (const auto& x : P.position) g.points.insert(g.points.end(), x.begin(), x.end());
    g.connectivity.resize(n);
    g.offsets.resize(n);
    g.types.assign(n, vtk::UnstructuredGrid::kVertex);
    for (std::size_t p = 0; p < n; ++p) {
        g.connectivity[p] = static_cast<std::int64_t>(p);
        g.offsets[p] = static_cast<std::int64_t>(p + 1);
    }
    const StableFraction stable;
    std::vector<double> vel, ang;
    vel.reserve(3 * n);
    ang.reserve(3 * n);
    std::vector<std::int32_t> nc(n), layer(bins.layerOf().begin(), bins.layerOf().end());
    std::vector<std::uint8_t> isStable(n);
    for (std::size_t p = 0; p < n; ++p) {
        vel.insert(vel.end(), P.velocity[p].begin(), P.velocity[p].end());
        ang.insert(ang.end(), P.angularVelocity[p].begin(), P.angularVelocity[p].end());
        nc[p] = static_cast<std::int32_t>(net.count(p));
        isStable[p] = stable.isStable(net, p);
    }
    g.pointData.push_back(vtk::makeArray("id", P.id));
    g.pointData.push_back(vtk::makeArray("radius", P.radius));
    g.pointData.push_back(vtk::makeArray("velocity", vel, 3));
    g.pointData.push_back(vtk::makeArray("angular_velocity", ang, 3));
    g.pointData.push_back(vtk::makeArray("coordination_number", nc));
    g.pointData.push_back(vtk::makeArray("stable", isStable));
    g.pointData.push_back(vtk::makeArray("layer", layer));
    if (broken) {
        const auto& b = broken->getBrokenOf();
        g.pointData.push_back(vtk::makeArray("broken_contacts", std::vector<std::int32_t>(b.begin(), b.end())));
    }
    return g;
}

vtk::UnstructuredGrid contactGrid(const ContactNetwork& net, const SlidingIndex& si) {
    const snapshot::Snapshot& s = net.snapshot();
    const auto& C = s.contacts;
    const auto& pos = s.particles.position;
    const std::size_t m = C.size();
    std::vector<std::int64_t> kept(m, -1); // snapshot row -> network contact
    for (std::size_t k = 0; k < net.numContacts(); ++k) kept[net.source(k)] = static_cast<std::int64_t>(k);
    const double strongAbove = si.getBed().meanFn; // NaN when the bed has no contact: nothing is strong
    const double nan = std::numeric_limits<double>::quiet_NaN();

    vtk::UnstructuredGrid g;
    g.points.reserve(6 * m);
    g.connectivity.resize(2 * m);
    g.offsets.resize(m);
    g.types.assign(m, vtk::UnstructuredGrid::kLine);
    std::vector<double> fn(m), ft(m), sIndex(m, nan);
    std::vector<std::uint8_t> network(m, 0), wall(m, 0), sliding(m, 0), strong(m, 0);
    for (std::size_t c = 0; c < m; ++c) {
        const std::int64_t a = net.indexOf(C.id1[c]);
        const bool isWall = C.id2[c] == snapshot::Contacts::kWallId;
        const std::int64_t b = isWall ? -1 : net.indexOf(C.id2[c]);
        if (a < 0 || (!isWall && b < 0))
            throw std::invalid_argument("contacts: row " + std::to_string(c) + " names an unknown particle id");
        const snapshot::Vec3& x1 = pos[a];
        const snapshot::Vec3 d = minimumImage(isWall ? C.point[c] : pos[b], x1, s.domain);
        g.points.insert(g.points.end(), {x1[0], x1[1], x1[2], x1[0] + d[0], x1[1] + d[1], x1[2] + d[2]});
        g.connectivity[2 * c] = static_cast<std::int64_t>(2 * c);
        g.connectivity[2 * c + 1] = static_cast<std::int64_t>(2 * c + 1);
        g.offsets[c] = static_cast<std::int64_t>(2 * c + 2);
        fn[c] = compressiveNormalForce(C, c);
        const auto& T = C.forceTangential[c];
        ft[c] = std::sqrt(T[0] * T[0] + T[1] * T[1] + T[2] * T[2]);
        wall[c] = isWall;
        if (const std::int64_t k = kept[c]; k >= 0) {
            network[c] = 1;
            sIndex[c] = si.getSi()[k];
            sliding[c] = si.isSliding(k);
            strong[c] = net.normalForce(k) > strongAbove;
        }
    }
    g.cellData.push_back(vtk::makeArray("id1", C.id1));
    g.cellData.push_back(vtk::makeArray("id2", C.id2));
    g.cellData.push_back(vtk::makeArray("normal_force", fn));
    g.cellData.push_back(vtk::makeArray("tangential_force", ft));
    g.cellData.push_back(vtk::makeArray("network", network));
    g.cellData.push_back(vtk::makeArray("wall", wall));
    g.cellData.push_back(vtk::makeArray("sliding_index", sIndex));
    g.cellData.push_back(vtk::makeArray("sliding", sliding));
    g.cellData.push_back(vtk::makeArray("strong", strong));
    return g;
}

} // namespace

vtk::ImageData fluidImage(const snapshot::FluidField& f) {
    vtk::ImageData im;
    im.size = {f.size[0], f.size[1], f.size[2]};
    im.origin = f.origin;
    im.spacing = {f.spacing, f.spacing, f.spacing};
    const std::size_t n = f.cells();
    std::vector<float> u(3 * n), p(n), eps(n);
    std::size_t v = 0; // VTK point index, x fastest
    for (std::int64_t k = 0; k < f.size[2]; ++k)
        for (std::int64_t j = 0; j < f.size[1]; ++j)
            for (std::int64_t i = 0; i < f.size[0]; ++i, ++v) {
                const std::size_t c = f.index(i, j, k); // snapshot order, z fastest
                for (int a = 0; a < 3; ++a) u[3 * v + a] = f.velocity[3 * c + a];
                p[v] = f.pressure[c];
                eps[v] = f.solidFraction[c];
            }
    im.pointData.push_back(vtk::makeArray("velocity", u, 3));
    im.pointData.push_back(vtk::makeArray("pressure", p));
    im.pointData.push_back(vtk::makeArray("solid_fraction", eps));
    return im;
}

void SnapshotViews::compute(const snapshot::Snapshot& snap) {
    const ContactNetwork net(snap);
    LayerBinning bins(params_.layers);
    if (ref_) bins.compute(snap, ref_->bins.bounds());
    else bins.compute(snap);
    SlidingIndex si({params_.slideTolerance, 1});
    si.compute(net, bins);
    std::optional<BrokenContacts> broken;
    if (ref_) {
        broken.emplace();
        broken->compute(net, ref_->bins, ref_->net);
    }
    particles_ = particleGrid(net, bins, broken ? &*broken : nullptr);
    contacts_ = contactGrid(net, si);
    fluid_.reset();
    if (snap.fluid && snap.fluid->field) fluid_ = fluidImage(*snap.fluid->field);
}

} // namespace analysis
