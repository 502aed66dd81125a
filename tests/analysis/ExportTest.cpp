// SPDX-License-Identifier: MIT
// The views of `fluidise export` (analysis/export): the VTK XML writer, and the arrays SnapshotViews
// builds, checked against the hand network's known answers (Fixtures.hpp) and against the analysis
// objects they must come from (ContactNetwork, LayerBinning, SlidingIndex, BrokenContacts).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "ContactNetwork.hpp"
#include "Fixtures.hpp"
#include "LayerBinning.hpp"
#include "SlidingIndex.hpp"
#include "export/SnapshotViews.hpp"
#include "export/VtkXml.hpp"

namespace {

using analysis::SnapshotViews;
namespace vtk = analysis::vtk;

//! The values of array \p name of \p arrays, converted to double.
std::vector<double> values(const std::vector<vtk::DataArray>& arrays, const std::string& name) {
    for (const auto& a : arrays) {
        if (a.name != name) continue;
        const std::size_t n = a.tuples * static_cast<std::size_t>(a.components);
        std::vector<double> out(n);
        for (std::size_t i = 0; i < n; ++i) {
            switch (a.type) {
            case vtk::Type::UInt8: out[i] = a.bytes[i]; break;
            case vtk::Type::Int32: { std::int32_t v; std::memcpy(&v, &a.bytes[4 * i], 4); out[i] = v; break; }
            case vtk::Type::Int64: { std::int64_t v; std::memcpy(&v, &a.bytes[8 * i], 8); out[i] = double(v); break; }
            case vtk::Type::Float32: { float v; std::memcpy(&v, &a.bytes[4 * i], 4); out[i] = v; break; }
            case vtk::Type::Float64: { double v; std::memcpy(&v, &a.bytes[8 * i], 8); out[i] = v; break; }
            }
        }
        return out;
    }
    ADD_FAILURE() << "no array " << name;
    return {};
}

bool has(const std::vector<vtk::DataArray>& arrays, const std::string& name) {
    for (const auto& a : arrays)
        if (a.name == name) return true;
    return false;
}

//! The hand network without the contact rows for which \p drop(row) is true.
snapshot::Snapshot withoutRows(snapshot::Snapshot s, const std::vector<std::size_t>& drop) {
    snapshot::Contacts c;
    for (std::size_t k = 0; k < s.contacts.size(); ++k) {
        if (std::find(drop.begin(), drop.end(), k) != drop.end()) continue;
        const auto& o = s.contacts;
        c.add(o.id1[k], o.id2[k], o.point[k], o.normal[k], o.forceNormal[k], o.forceTangential[k], o.friction[k]);
    }
    s.contacts = c;
    return s;
}

SnapshotViews::Params twoLayers() {
    SnapshotViews::Params p;
    p.layers.layers = 2;
    return p;
}

// Reference: RFC 4648 section 10 test vectors.
TEST(VtkXml, Base64MatchesRfc4648) {
    const auto b64 = [](const std::string& s) {
        return vtk::base64(reinterpret_cast<const unsigned char*>(s.data()), s.size());
    };
    EXPECT_EQ(b64(""), "");
    EXPECT_EQ(b64("f"), "Zg==");
    EXPECT_EQ(b64("fo"), "Zm8=");
    EXPECT_EQ(b64("foo"), "Zm9v");
    EXPECT_EQ(b64("foob"), "Zm9vYg==");
    EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

// Reference: the VTK XML layout (UInt64 byte-count header before the data, base64 of both).
TEST(VtkXml, UnstructuredGridLayout) {
    vtk::UnstructuredGrid g;
    g.points = {0, 0, 0, 1, 2, 3};
    g.connectivity = {0, 1};
    g.offsets = {2};
    g.types = {vtk::UnstructuredGrid::kLine};
    g.cellData.push_back(vtk::makeArray("f", std::vector<double>{2.5}));
    std::ostringstream os;
    vtk::writeUnstructuredGrid(os, g);
    const std::string xml = os.str();
    EXPECT_THAT(xml, ::testing::HasSubstr("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"));
    EXPECT_THAT(xml, ::testing::HasSubstr("<Piece NumberOfPoints=\"2\" NumberOfCells=\"1\">"));
    // header 8 (as UInt64) then 2.5 as a little-endian double
    unsigned char buf[16] = {8, 0, 0, 0, 0, 0, 0, 0};
    const double v = 2.5;
    std::memcpy(buf + 8, &v, 8);
    EXPECT_THAT(xml, ::testing::HasSubstr("<DataArray type=\"Float64\" Name=\"f\" format=\"binary\">\n          " +
                                          vtk::base64(buf, 16) + "\n"));
}

// Reference: the consistency rules of VtkXml.hpp (a reader would reject or misread such a file).
TEST(VtkXml, RefusesInconsistentGrids) {
    vtk::UnstructuredGrid g;
    g.points = {0, 0, 0};
    g.connectivity = {0};
    g.offsets = {1};
    g.types = {vtk::UnstructuredGrid::kVertex};
    std::ostringstream os;
    auto bad = g;
    bad.pointData.push_back(vtk::makeArray("x", std::vector<double>{1, 2}));
    EXPECT_THROW(vtk::writeUnstructuredGrid(os, bad), std::invalid_argument);
    bad = g;
    bad.connectivity = {1};
    EXPECT_THROW(vtk::writeUnstructuredGrid(os, bad), std::invalid_argument);
    bad = g;
    bad.offsets = {2};
    EXPECT_THROW(vtk::writeUnstructuredGrid(os, bad), std::invalid_argument);
    vtk::ImageData im;
    im.size = {2, 2, 2};
    im.pointData.push_back(vtk::makeArray("p", std::vector<float>(7)));
    EXPECT_THROW(vtk::writeImageData(os, im), std::invalid_argument);
}

// Reference: the hand network's documented answers (Fixtures.hpp: n_c = 1, 4, 2, 2, 4, 1; two rows
// of spheres, so with 2 layers the bottom row is layer 2 and the top row layer 1).
TEST(SnapshotViews, ParticleArraysOfTheHandNetwork) {
    const auto snap = fixtures::makeHandNetwork();
    SnapshotViews v(twoLayers());
    v.compute(snap);
    const auto& g = v.getParticles();
    ASSERT_EQ(g.numPoints(), 6u);
    ASSERT_EQ(g.numCells(), 6u);
    EXPECT_EQ(values(g.pointData, "coordination_number"), (std::vector<double>{1, 4, 2, 2, 4, 1}));
    EXPECT_EQ(values(g.pointData, "stable"), (std::vector<double>{0, 1, 0, 0, 1, 0}));
    EXPECT_EQ(values(g.pointData, "layer"), (std::vector<double>{2, 2, 2, 1, 1, 1}));
    EXPECT_EQ(values(g.pointData, "id"), (std::vector<double>{10, 11, 12, 13, 14, 15}));
    EXPECT_EQ(values(g.pointData, "radius"), std::vector<double>(6, 0.5));
    EXPECT_FALSE(has(g.pointData, "broken_contacts")); // only with a reference
    for (std::size_t p = 0; p < 6; ++p)
        for (int a = 0; a < 3; ++a) EXPECT_EQ(g.points[3 * p + a], snap.particles.position[p][a]);
}

// Reference: Fixtures.hpp's contact list: kept rows 0-4, 8, 9 with (f_n, Si) as listed; row 5
// tensile (f_n = -1), row 6 a wall contact (f_n = 5), row 7 f_n = 0. Sliding at tolerance 1e-3:
// rows 0, 3 (Si = 0.9995), 8. Strong: f_n above the bed's mean over incidences, (1+2+3+1+4+2+1)/7 = 2.
TEST(SnapshotViews, ContactArraysOfTheHandNetwork) {
    const auto snap = fixtures::makeHandNetwork();
    SnapshotViews v(twoLayers());
    v.compute(snap);
    const auto& g = v.getContacts();
    ASSERT_EQ(g.numCells(), 10u);
    ASSERT_EQ(g.numPoints(), 20u);
    const auto fn = values(g.cellData, "normal_force");
    const std::vector<double> fnExpected{1, 2, 3, 1, 4, -1, 5, 0, 2, 1};
    for (std::size_t c = 0; c < 10; ++c) EXPECT_NEAR(fn[c], fnExpected[c], 1e-15) << c; // unit normals: round-off
    EXPECT_EQ(values(g.cellData, "network"), (std::vector<double>{1, 1, 1, 1, 1, 0, 0, 0, 1, 1}));
    EXPECT_EQ(values(g.cellData, "wall"), (std::vector<double>{0, 0, 0, 0, 0, 0, 1, 0, 0, 0}));
    EXPECT_EQ(values(g.cellData, "sliding"), (std::vector<double>{1, 0, 0, 1, 0, 0, 0, 0, 1, 0}));
    EXPECT_EQ(values(g.cellData, "strong"), (std::vector<double>{0, 0, 1, 0, 1, 0, 0, 0, 0, 0}));
    const auto si = values(g.cellData, "sliding_index");
    const std::vector<double> siExpected{1.0, 0.12, 0.33, 0.9995, 0.0, NAN, NAN, NAN, 1.0, 0.0};
    for (std::size_t c = 0; c < 10; ++c) {
        if (std::isnan(siExpected[c])) EXPECT_TRUE(std::isnan(si[c])) << c;
        else EXPECT_NEAR(si[c], siExpected[c], 1e-12) << c; // Si = |f_t| / (mu f_n) of the values built in
    }
    // the same Si as the analysis's SlidingIndex, bit for bit, for the kept contacts
    const analysis::ContactNetwork net(snap);
    analysis::LayerBinning bins(twoLayers().layers);
    bins.compute(snap);
    analysis::SlidingIndex ref;
    ref.compute(net, bins);
    for (std::size_t k = 0; k < net.numContacts(); ++k) EXPECT_EQ(si[net.source(k)], ref.getSi()[k]);
    EXPECT_EQ(ref.getBed().meanFn, 2.0);
    // the wall contact (row 6, of P2 at (2.5, 0.5, 0.5)) runs from the centre to the contact point
    const std::vector<double> wallLine(g.points.begin() + 36, g.points.begin() + 42);
    EXPECT_EQ(wallLine, (std::vector<double>{2.5, 0.5, 0.5, 2.5, 0.5, 0.0}));
    // a particle contact (row 2, P1-P4) between the two centres
    const std::vector<double> line(g.points.begin() + 12, g.points.begin() + 18);
    EXPECT_EQ(line, (std::vector<double>{1.5, 0.5, 0.5, 1.5, 0.5, 1.5}));
}

// Reference: B_R's matching rule (BrokenContacts.hpp): a reference contact is broken when its id pair
// has no kept contact now. Current = hand network without row 2 (P1-P4) and with row 4 (P4-P5)
// tensile: P1 and P4 lose one each, P4 and P5 one more; untouched grains 0.
TEST(SnapshotViews, BrokenContactsPerGrain) {
    const auto ref = fixtures::makeHandNetwork();
    auto cur = withoutRows(ref, {2});
    // row 4 of ref is row 3 of cur now (row 2 removed): make it tensile
    for (auto& x : cur.contacts.forceNormal[3]) x = -x;
    SnapshotViews v(twoLayers());
    v.setReference(ref);
    v.compute(cur);
    EXPECT_EQ(values(v.getParticles().pointData, "broken_contacts"), (std::vector<double>{0, 1, 0, 0, 2, 1}));
    // against itself nothing is broken
    v.compute(ref);
    EXPECT_EQ(values(v.getParticles().pointData, "broken_contacts"), std::vector<double>(6, 0));
}

// Reference: with a reference, the slabs are the reference's (as `fluidise analyse --reference`):
// lifting every grain by 0.6 moves the bottom row (z 1.1) into layer 1 of the reference's slabs.
TEST(SnapshotViews, LayersComeFromTheReference) {
    const auto ref = fixtures::makeHandNetwork();
    auto cur = ref;
    for (auto& x : cur.particles.position) x[2] += 0.6;
    SnapshotViews v(twoLayers());
    v.setReference(ref);
    v.compute(cur);
    // the top row at z = 2.1 is above the reference's top (2.0): no layer
    EXPECT_EQ(values(v.getParticles().pointData, "layer"), (std::vector<double>{1, 1, 1, 0, 0, 0}));
}

// Reference: minimum image (docs/design.md, "Snapshot format": /domain periodic): every contact line of a periodic simple
// cubic lattice of touching spheres is 2r long, including those across the periodic faces.
TEST(SnapshotViews, PeriodicContactLinesUseTheMinimumImage) {
    const double r = 0.5;
    const auto snap = fixtures::makeLattice(fixtures::Lattice::SC, 3, 2, r, true);
    SnapshotViews v(twoLayers());
    v.compute(snap);
    const auto& g = v.getContacts();
    ASSERT_EQ(g.numCells(), snap.contacts.size());
    ASSERT_GT(g.numCells(), 0u);
    for (std::size_t c = 0; c < g.numCells(); ++c) {
        const double* p = &g.points[6 * c];
        const double len = std::sqrt((p[3] - p[0]) * (p[3] - p[0]) + (p[4] - p[1]) * (p[4] - p[1]) + (p[5] - p[2]) * (p[5] - p[2]));
        EXPECT_NEAR(len, 2 * r, 1e-12) << c; // round-off of the lattice positions
    }
}

// Reference: the snapshot's (nx, ny, nz) z-fastest order against VTK's x-fastest point order.
TEST(SnapshotViews, FluidImageReordersToVtkPointOrder) {
    snapshot::FluidField f;
    f.origin = {0.1, 0.2, 0.3};
    f.spacing = 0.01;
    f.size = {2, 3, 4};
    for (std::size_t c = 0; c < f.cells(); ++c) {
        f.pressure.push_back(float(c));
        f.solidFraction.push_back(float(c) / 100);
        for (int a = 0; a < 3; ++a) f.velocity.push_back(float(10 * c + a));
    }
    const vtk::ImageData im = analysis::fluidImage(f);
    EXPECT_EQ(im.origin, f.origin);
    EXPECT_EQ(im.spacing, (std::array<double, 3>{0.01, 0.01, 0.01}));
    const auto p = values(im.pointData, "pressure");
    const auto u = values(im.pointData, "velocity");
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 2; ++i) {
                const std::size_t v = i + 2 * (j + 3 * k);
                EXPECT_EQ(p[v], double(f.index(i, j, k)));
                EXPECT_EQ(u[3 * v + 2], double(10 * f.index(i, j, k) + 2));
            }
    // and SnapshotViews attaches it only when the snapshot has a field
    auto snap = fixtures::makeHandNetwork();
    SnapshotViews v(twoLayers());
    v.compute(snap);
    EXPECT_FALSE(v.getFluid().has_value());
    snap.fluid.emplace();
    snap.fluid->field = f;
    v.compute(snap);
    ASSERT_TRUE(v.getFluid().has_value());
    EXPECT_EQ(v.getFluid()->size, (std::array<std::int64_t, 3>{2, 3, 4}));
}

// Reference: the parameter checks shared with `fluidise analyse` (LayerBinning, SlidingIndex).
TEST(SnapshotViews, RefusesBadParameters) {
    auto p = twoLayers();
    p.layers.layers = 0;
    EXPECT_THROW({ SnapshotViews v(p); }, std::invalid_argument);
    p = twoLayers();
    p.slideTolerance = 1.0;
    EXPECT_THROW({ SnapshotViews v(p); }, std::invalid_argument);
}

} // namespace
