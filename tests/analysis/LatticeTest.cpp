// SPDX-License-Identifier: MIT
// Regular lattices of touching spheres: interior Z = 6, 8, 12; analytic void ratios; analytic
// Love-Weber stress under known contact forces.
#include <gtest/gtest.h>

#include <cmath>

#include "ContactNetwork.hpp"
#include "CoordinationNumber.hpp"
#include "Fixtures.hpp"
#include "LayerBinning.hpp"
#include "StableFraction.hpp"
#include "Stress.hpp"
#include "VoidRatio.hpp"

using namespace analysis;
using fixtures::Lattice;

namespace {

struct Case {
    Lattice type;
    int Z;              // interior coordination number
    double voidRatio;   // analytic e = 1/phi - 1
};

// phi: sc pi/6, bcc pi sqrt(3)/8, fcc pi/(3 sqrt(2))
const Case kCases[] = {{Lattice::SC, 6, 6.0 / M_PI - 1.0},
                       {Lattice::BCC, 8, 8.0 / (M_PI * std::sqrt(3.0)) - 1.0},
                       {Lattice::FCC, 12, 3.0 * std::sqrt(2.0) / M_PI - 1.0}};

constexpr double kR = 0.5e-3; // radius [m]
constexpr int kN = 4, kNz = 7;

//! Interior window: slabs of height a starting a/4 above the lowest plane, excluding the lowest
//! and the highest lattice planes, so every slab holds whole interior planes and spans a period.
LayerBinning interiorLayers(const snapshot::Snapshot& s, Lattice t, int& nLayers) {
    const double a = fixtures::latticeConstant(t, kR);
    nLayers = kNz - 2;
    LayerBinning::Params p;
    p.layers = nLayers;
    p.floor = kR + 0.25 * a;
    p.top = *p.floor + nLayers * a;
    LayerBinning bins(p);
    bins.compute(s);
    return bins;
}

} // namespace

// Reference: every interior particle of sc / bcc / fcc has 6 / 8 / 12 touching neighbours; lateral
// axes periodic so all particles of an interior slab are interior. Integer means: exact.
TEST(Lattice, InteriorCoordinationNumbers) {
    for (const auto& c : kCases) {
        const auto s = fixtures::makeLattice(c.type, kN, kNz, kR, true);
        const ContactNetwork net(s);
        int n = 0;
        const auto bins = interiorLayers(s, c.type, n);
        CoordinationNumber z;
        z.compute(net, bins);
        StableFraction ms;
        ms.compute(net, bins);
        for (int l = 1; l <= n; ++l) {
            const auto& r = z.getLayer(l);
            EXPECT_EQ(r.Np, static_cast<std::size_t>(kN * kN * fixtures::basisSize(c.type))) << "layer " << l;
            EXPECT_EQ(r.Z, c.Z) << "layer " << l;
            EXPECT_EQ(r.Zd50, c.Z); // monodisperse: every grain has d >= d50 = d85 = d
            EXPECT_EQ(r.Zd85, c.Z);
            EXPECT_EQ(r.Z50, c.Z);
            ASSERT_EQ(r.cdf.size(), static_cast<std::size_t>(c.Z + 1));
            EXPECT_EQ(r.cdf[c.Z - 1], 0.0);
            EXPECT_EQ(r.cdf[c.Z], 1.0);
            EXPECT_EQ(ms.getLayer(l).Ms, 1.0);
        }
        EXPECT_DOUBLE_EQ(z.getD50(), 2 * kR); // 4-ulp: d = 2r
        EXPECT_DOUBLE_EQ(z.getD85(), 2 * kR);
    }
}

// Reference: analytic void ratio 1/phi - 1 of each lattice; an interior window of height a spans one
// period, exact by the spherical caps. Tolerance 1e-12 relative: rounding of ~100 cap sums.
TEST(Lattice, VoidRatioEqualsAnalytic) {
    for (const auto& c : kCases) {
        const auto s = fixtures::makeLattice(c.type, kN, kNz, kR, true);
        int n = 0;
        const auto bins = interiorLayers(s, c.type, n);
        VoidRatio vr;
        vr.compute(s, bins);
        for (int l = 1; l <= n; ++l) EXPECT_NEAR(vr.getLayer(l).e, c.voidRatio, 1e-12 * c.voidRatio) << l;
        EXPECT_NEAR(vr.getBed().e, c.voidRatio, 1e-12 * c.voidRatio);
        EXPECT_LT(vr.getS2(), 1e-24); // all layers equal up to rounding (S^2 ~ (1e-12)^2)
    }
}

// Reference: sc between walls, 8 slabs of height r cutting every sphere at its equator: each slab
// holds half spheres, e = 6/pi - 1, so the caps are exercised at every face. Tolerance 1e-12 rel.
TEST(Lattice, VoidRatioWithSpheresCutByFaces) {
    const auto s = fixtures::makeLattice(Lattice::SC, kN, 4, kR, false);
    LayerBinning::Params p;
    p.layers = 8; // floor 0 (box), top max(z + r) = 8 r
    LayerBinning bins(p);
    bins.compute(s);
    EXPECT_NEAR(bins.bounds().hi, 8 * kR, 1e-15);
    VoidRatio vr;
    vr.compute(s, bins);
    const double e = 6.0 / M_PI - 1.0;
    for (int l = 1; l <= 8; ++l) EXPECT_NEAR(vr.getLayer(l).e, e, 1e-12 * e) << l;
    EXPECT_NEAR(vr.getBed().e, e, 1e-12 * e);
}

// Reference: sphere segment volumes: a hemisphere is 2/3 pi r^3, a whole sphere 4/3 pi r^3, a cap of
// height r/2 is pi (r/2)^2 (3r - r/2)/3. Tolerance 1e-14 relative (a few roundings).
TEST(Lattice, SphereSliceVolume) {
    const double r = 2.0, V = 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(sphereSliceVolume(0.0, r, -10, 10), V, 1e-14 * V);
    EXPECT_NEAR(sphereSliceVolume(0.0, r, 0, 10), V / 2, 1e-14 * V);
    EXPECT_NEAR(sphereSliceVolume(0.0, r, 1, 10), M_PI * 1.0 * (6.0 - 1.0) / 3.0, 1e-14 * V);
    EXPECT_EQ(sphereSliceVolume(0.0, r, 3, 10), 0.0);
}

// Reference: uniform compressive normal force F on every contact gives the isotropic
// sigma = Z r F / (3 V_p) (sum over the Z contacts of r F n n = r F (Z/3) I for these lattices),
// with V_p = a^3 / (particles per cell); off-diagonal terms vanish. Tolerance 1e-12 relative.
TEST(Lattice, IsotropicLoveWeberStress) {
    const double F = 2.5e-3; // [N]
    for (const auto& c : kCases) {
        const auto s = fixtures::makeLattice(c.type, kN, kNz, kR, true, F);
        const ContactNetwork net(s);
        int n = 0;
        const auto bins = interiorLayers(s, c.type, n);
        Stress st;
        st.compute(net, bins);
        const double a = fixtures::latticeConstant(c.type, kR);
        const double Vp = a * a * a / fixtures::basisSize(c.type);
        const double sigma = c.Z * kR * F / (3.0 * Vp);
        for (int l = 1; l <= n; ++l) {
            const auto& S = st.getLayer(l).sigma;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    EXPECT_NEAR(S(i, j), i == j ? sigma : 0.0, 1e-12 * sigma) << l << " " << i << j;
            EXPECT_NEAR(st.getLayer(l).K, 1.0, 1e-12);
        }
    }
}

// Reference: sc with normal forces Fx, Fy, Fz on the x, y, z contacts and a tangential force T along
// x on the vertical contacts (on the lower grain): sigma_aa = F_a / d^2 (force per cell face), the
// shear moment (branch z, force x) = -T / d^2 and its transpose (branch x, force z) = 0,
// K = (Fx + Fy) / (2 Fz). Tolerance 1e-12 relative.
TEST(Lattice, AnisotropicLoveWeberStress) {
    const double Fx = 1.0, Fy = 2.0, Fz = 4.0, T = 0.5; // [N]
    const auto s = fixtures::makeLattice(
        Lattice::SC, kN, kNz, kR, true,
        [&](const snapshot::Vec3& nv) { return std::abs(nv[0]) > 0.5 ? Fx : (std::abs(nv[1]) > 0.5 ? Fy : Fz); },
        [&](const snapshot::Vec3& nv) { return std::abs(nv[2]) > 0.5 ? snapshot::Vec3{T, 0, 0} : snapshot::Vec3{0, 0, 0}; });
    const ContactNetwork net(s);
    int n = 0;
    const auto bins = interiorLayers(s, Lattice::SC, n);
    Stress st;
    st.compute(net, bins);
    const double d2 = 4 * kR * kR;
    for (int l = 1; l <= n; ++l) {
        const auto& S = st.getLayer(l).sigma;
        EXPECT_NEAR(S(0, 0), Fx / d2, 1e-12 * Fz / d2);
        EXPECT_NEAR(S(1, 1), Fy / d2, 1e-12 * Fz / d2);
        EXPECT_NEAR(S(2, 2), Fz / d2, 1e-12 * Fz / d2);
        EXPECT_NEAR(S(2, 0), -T / d2, 1e-12 * Fz / d2);
        EXPECT_NEAR(S(0, 2), 0.0, 1e-12 * Fz / d2);
        EXPECT_NEAR(st.getLayer(l).K, (Fx + Fy) / (2 * Fz), 1e-12);
    }
}

// Reference, the two counting conventions on a simple-cubic lattice (periodic laterally), one lattice
// plane per slab: each interior particle has 6 contacts with any particle (Z) but only its 4 lateral
// neighbours in its own slab (Z_in_layer = 4); over the whole window the same plane-to-plane contacts
// count again except those leaving the window: Z_in_layer(bed) = 4 + 2 (n - 1) / n. Integer counts:
// exact.
TEST(Lattice, InLayerCountingConvention) {
    const auto s = fixtures::makeLattice(Lattice::SC, kN, kNz, kR, true);
    const ContactNetwork net(s);
    int n = 0;
    const auto bins = interiorLayers(s, Lattice::SC, n);
    CoordinationNumber z;
    z.compute(net, bins);
    for (int l = 1; l <= n; ++l) {
        EXPECT_DOUBLE_EQ(z.getLayer(l).Z, 6.0) << "layer " << l;
        EXPECT_DOUBLE_EQ(z.getLayer(l).ZinLayer, 4.0) << "layer " << l;
    }
    EXPECT_DOUBLE_EQ(z.getBed().ZinLayer, 4.0 + 2.0 * (n - 1) / n);
}
