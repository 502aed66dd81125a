// SPDX-License-Identifier: MIT
// LayerBinning: bounds, numbering from the top, assignment at slab faces, exclusion, reference bounds.
#include <gtest/gtest.h>

#include <stdexcept>

#include "Fixtures.hpp"
#include "LayerBinning.hpp"

using analysis::LayerBinning;

namespace {
snapshot::Snapshot column(const std::vector<double>& z) {
    snapshot::Snapshot s;
    s.domain.boxMin = {0, 0, 0};
    s.domain.boxMax = {2, 3, 10};
    std::int64_t id = 0;
    for (double zz : z) fixtures::addParticle(s, id++, {1, 1, zz}, 0.01);
    return s;
}
} // namespace

// Reference: docs/design.md, "Layers". Slabs of height 1 on [0, 4]; a centre on an inner face belongs to the
// slab above (half-open [zMin, zMax)); the top face is closed; outside -> 0. Exact binary values.
TEST(LayerBinning, AssignsCentresAtFacesToTheSlabAbove) {
    const auto s = column({0.0, 0.999, 1.0, 2.0, 3.0, 4.0, -0.1, 4.1});
    LayerBinning::Params p;
    p.layers = 4;
    p.top = 4.0;
    LayerBinning bins(p);
    bins.compute(s);
    const std::vector<int> expected{4, 4, 3, 2, 1, 1, 0, 0};
    EXPECT_EQ(bins.layerOf(), std::vector<std::int32_t>(expected.begin(), expected.end()));
    EXPECT_EQ(bins.size(1), 2u);
    EXPECT_EQ(bins.size(4), 2u);
    EXPECT_EQ(bins.bedSize(), 6u);
    EXPECT_EQ(bins.bounds().zMin(1), 3.0);
    EXPECT_EQ(bins.bounds().zMax(1), 4.0);
    EXPECT_EQ(bins.bounds().zMin(4), 0.0);
    EXPECT_EQ(bins.volume(), 6.0);    // area 2 x 3, height 1
    EXPECT_EQ(bins.bedVolume(), 24.0);
}

// Reference: the slab faces themselves (h = 0.1 is not exact in binary): every member satisfies
// zMin(l) <= z < zMax(l) with the same face values the table reports, no tolerance.
TEST(LayerBinning, FacesAreConsistentWithReportedBounds) {
    std::vector<double> z;
    for (int k = 0; k <= 30; ++k) z.push_back(0.01 * k);
    const auto s = column(z);
    LayerBinning::Params p;
    p.layers = 3;
    p.top = 0.3;
    LayerBinning bins(p);
    bins.compute(s);
    for (std::size_t i = 0; i < z.size(); ++i) {
        const int l = bins.layerOf()[i];
        ASSERT_GE(l, 1) << z[i];
        EXPECT_GE(z[i], bins.bounds().zMin(l));
        if (l > 1) EXPECT_LT(z[i], bins.bounds().zMax(l));
        else EXPECT_LE(z[i], bins.bounds().zMax(l));
    }
}

// Reference: default bounds are the box floor and max(z + r) (docs/design.md, "Layers"); the excluded bottom slab
// shifts the lowest counted face; values exact in binary.
TEST(LayerBinning, DefaultBoundsAndExcludedBottom) {
    const auto s = column({0.25, 1.0, 3.49});
    LayerBinning::Params p;
    p.layers = 2;
    LayerBinning bins(p);
    bins.compute(s);
    EXPECT_EQ(bins.bounds().floor, 0.0);
    EXPECT_EQ(bins.bounds().hi, 3.49 + 0.01);
    EXPECT_EQ(bins.bedSize(), 3u);
    p.excludeBottom = 0.5;
    LayerBinning ex(p);
    ex.compute(s);
    EXPECT_EQ(ex.bounds().lo, 0.5);
    EXPECT_EQ(ex.layerOf()[0], 0); // 0.25 lies in the excluded slab
    EXPECT_EQ(ex.bedSize(), 2u);
}

// Reference: in a series the reference bounds are reused (layers do not move as the bed expands).
TEST(LayerBinning, ReusesReferenceBounds) {
    const auto ref = column({0.5, 1.5});
    const auto expanded = column({0.5, 1.5, 2.5});
    LayerBinning::Params p;
    p.layers = 2;
    LayerBinning rb(p), cb(p);
    rb.compute(ref);
    cb.compute(expanded, rb.bounds());
    EXPECT_EQ(cb.bounds().hi, rb.bounds().hi);
    EXPECT_EQ(cb.layerOf()[2], 0); // above the reference top
}

// Reference: invalid parameters are rejected with std::invalid_argument.
TEST(LayerBinning, RejectsBadParameters) {
    LayerBinning::Params p;
    p.layers = 0;
    EXPECT_THROW(LayerBinning{p}, std::invalid_argument);
    p.layers = 2;
    p.axis = 3;
    EXPECT_THROW(LayerBinning{p}, std::invalid_argument);
    p.axis = 2;
    p.top = -1.0;
    LayerBinning b(p);
    EXPECT_THROW(b.compute(column({0.5})), std::invalid_argument);
}
