// SPDX-License-Identifier: MIT
// Sc, R, Ms, Z, strong/weak contacts and B_R on the six-grain hand network of Fixtures.hpp, whose
// answers are counted by hand in the comments. Ratios of small integers: EXPECT_DOUBLE_EQ (4 ulp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "BrokenContacts.hpp"
#include "ConstraintRatio.hpp"
#include "ContactNetwork.hpp"
#include "CoordinationNumber.hpp"
#include "Fixtures.hpp"
#include "LayerBinning.hpp"
#include "SlidingIndex.hpp"
#include "StableFraction.hpp"

using namespace analysis;

namespace {
LayerBinning twoLayers(const snapshot::Snapshot& s) {
    LayerBinning::Params p;
    p.layers = 2; // floor 0, top max(z + r) = 2: layer 1 = top row P3..P5, layer 2 = bottom row P0..P2
    LayerBinning b(p);
    b.compute(s);
    return b;
}
} // namespace

// n_c = 1,4,2 (bottom) and 2,4,1 (top): Z = 7/3 in both layers and the bed; N_c = 7 in the bed and
// 3.5 per layer (half the incidences); Ms = 1/3 (one grain with n_c >= 4 per row); Z50 = 2.
TEST(HandNetwork, CoordinationAndStableFraction) {
    const auto s = fixtures::makeHandNetwork();
    const ContactNetwork net(s);
    const auto bins = twoLayers(s);
    CoordinationNumber z;
    z.compute(net, bins);
    StableFraction ms;
    ms.compute(net, bins);
    for (int l = 1; l <= 2; ++l) {
        EXPECT_EQ(z.getLayer(l).Np, 3u);
        EXPECT_DOUBLE_EQ(z.getLayer(l).Z, 7.0 / 3.0);
        EXPECT_EQ(z.getLayer(l).Nc, 3.5);
        EXPECT_EQ(z.getLayer(l).Z50, 2.0);
        EXPECT_DOUBLE_EQ(ms.getLayer(l).Ms, 1.0 / 3.0);
    }
    EXPECT_EQ(z.getBed().Nc, 7.0);
    EXPECT_DOUBLE_EQ(z.getBed().Z, 7.0 / 3.0);
    EXPECT_DOUBLE_EQ(ms.getBed().Ms, 1.0 / 3.0);
    // cdf over the bed: n_c = {1,1,2,2,4,4}: P(<=0)=0, P(<=1)=2/6, P(<=2)=4/6, P(<=3)=4/6, P(<=4)=1
    const std::vector<double> cdf{0.0, 2.0 / 6, 4.0 / 6, 4.0 / 6, 1.0};
    ASSERT_EQ(z.getBed().cdf.size(), cdf.size());
    for (std::size_t k = 0; k < cdf.size(); ++k) EXPECT_DOUBLE_EQ(z.getBed().cdf[k], cdf[k]);
}

// Sliding contacts at tolerance 1e-3: c0 (Si 1), c3 (0.9995), c8 (1). Incidences: bottom P0{c0}
// P1{c0,c1,c2,c8} P2{c1,c9}: 7, sliding 3; top P3{c3,c8} P4{c2,c3,c4,c9} P5{c4}: 7, sliding 3.
// Sc = 3/7 both; R = Z (3 - 2 Sc)/12 = (7/3)(15/7)/12 = 5/12. At tolerance 1e-4 c3 no longer slides:
// top Sc = 1/7, bottom 3/7, bed 4/14.
TEST(HandNetwork, SlidingFractionAndConstraintRatio) {
    const auto s = fixtures::makeHandNetwork();
    const ContactNetwork net(s);
    const auto bins = twoLayers(s);
    CoordinationNumber z;
    z.compute(net, bins);
    SlidingIndex si;
    si.compute(net, bins);
    ConstraintRatio cr;
    cr.compute(net, bins, z, si);
    for (int l = 1; l <= 2; ++l) {
        EXPECT_EQ(si.getLayer(l).incidences, 7u);
        EXPECT_EQ(si.getLayer(l).sliding, 3u);
        EXPECT_DOUBLE_EQ(si.getLayer(l).Sc, 3.0 / 7.0);
        EXPECT_DOUBLE_EQ(cr.getLayer(l).R, 5.0 / 12.0);
    }
    EXPECT_DOUBLE_EQ(si.getBed().Sc, 3.0 / 7.0);
    EXPECT_DOUBLE_EQ(cr.getBed().R, 5.0 / 12.0);

    SlidingIndex tight({1e-4, 20});
    tight.compute(net, bins);
    ConstraintRatio cr2;
    cr2.compute(net, bins, z, tight);
    EXPECT_DOUBLE_EQ(tight.getLayer(1).Sc, 1.0 / 7.0);
    EXPECT_DOUBLE_EQ(tight.getLayer(2).Sc, 3.0 / 7.0);
    EXPECT_DOUBLE_EQ(tight.getBed().Sc, 4.0 / 14.0);
    EXPECT_DOUBLE_EQ(cr2.getLayer(1).R, (7.0 / 3.0) * (3.0 - 2.0 / 7.0) / 12.0);
}

// Bottom layer: Si of its incidences {1, 1, 0.12, 0.33, 1, 0.12, 0} (c0 twice, c1 twice, c2, c8, c9):
// 20 bins of 0.05 -> bins 19 (x3: Si = 1 falls in the last bin), 2 (x2), 6 (x1), 0 (x1); SiMax 1;
// mean f_n = 12/7: strong (f_n > 12/7) = c1, c1, c2, c8 -> 4 with 1 sliding; weak 3 with 2 sliding.
TEST(HandNetwork, HistogramAndStrongWeak) {
    const auto s = fixtures::makeHandNetwork();
    const ContactNetwork net(s);
    const auto bins = twoLayers(s);
    SlidingIndex si;
    si.compute(net, bins);
    const auto& b = si.getLayer(2);
    std::vector<std::size_t> hist(20, 0);
    hist[19] = 3;
    hist[2] = 2;
    hist[6] = 1;
    hist[0] = 1;
    EXPECT_EQ(b.histogram, hist);
    EXPECT_NEAR(b.SiMax, 1.0, 1e-15); // diagonal normals (1/sqrt 2) are not exact in binary: ~1 ulp
    EXPECT_NEAR(b.SiMean, (3.0 + 0.24 + 0.33) / 7.0, 1e-15); // Si built as ft/(mu fn): ~1 ulp each
    EXPECT_EQ(b.strong, 4u);
    EXPECT_EQ(b.weak, 3u);
    EXPECT_DOUBLE_EQ(b.ScStrong, 0.25);
    EXPECT_DOUBLE_EQ(b.ScWeak, 2.0 / 3.0);
    // per contact: a frictionless contact is at its Coulomb limit (Si = 1)
    auto f = s;
    for (auto& mu : f.contacts.friction) mu = 0.0;
    const ContactNetwork fnet(f);
    SlidingIndex fsi;
    fsi.compute(fnet, twoLayers(f));
    for (double v : fsi.getSi()) EXPECT_EQ(v, 1.0);
}

// Current = reference with c8 (P1-P3) removed, c1 (P1-P2) turned tensile, a new contact P0-P2 and the
// particle order reversed (matching is by ids). Reference incidences: 7 per layer. Broken: bottom c1
// twice (P1, P2) + c8 once (P1) = 3 -> 300/7 %; top c8 once (P3) -> 100/7 %; bed 4/14 -> 200/7 %.
TEST(HandNetwork, BrokenContactsMatchedByIds) {
    const auto ref = fixtures::makeHandNetwork();
    auto cur = ref;
    auto& c = cur.contacts;
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (c.id1[k] == 11 && c.id2[k] == 12) // c1 -> tensile
            for (auto& v : c.forceNormal[k]) v = -v;
    }
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c.id1[k] == 11 && c.id2[k] == 13) { // remove c8
            c.id1.erase(c.id1.begin() + k);
            c.id2.erase(c.id2.begin() + k);
            c.point.erase(c.point.begin() + k);
            c.normal.erase(c.normal.begin() + k);
            c.forceNormal.erase(c.forceNormal.begin() + k);
            c.forceTangential.erase(c.forceTangential.begin() + k);
            c.friction.erase(c.friction.begin() + k);
            break;
        }
    fixtures::addContact(cur, 10, 12, {1.5, 0.5, 0.5}, {1, 0, 0}, 1.0, {0, 0, 0}, 0.5);
    auto& p = cur.particles;
    std::reverse(p.id.begin(), p.id.end());
    std::reverse(p.position.begin(), p.position.end());

    const ContactNetwork rnet(ref), cnet(cur);
    const auto rbins = twoLayers(ref);
    BrokenContacts br;
    br.compute(cnet, rbins, rnet);
    EXPECT_EQ(br.getLayer(2).referenceIncidences, 7u);
    EXPECT_EQ(br.getLayer(2).broken, 3u);
    EXPECT_DOUBLE_EQ(br.getLayer(2).BR, 300.0 / 7.0);
    EXPECT_DOUBLE_EQ(br.getLayer(1).BR, 100.0 / 7.0);
    EXPECT_DOUBLE_EQ(br.getBed().BR, 200.0 / 7.0);
    // against itself nothing is broken
    BrokenContacts self;
    self.compute(rnet, rbins, rnet);
    EXPECT_EQ(self.getBed().BR, 0.0);
}
