// SPDX-License-Identifier: MIT
// HydraulicGradient: i_hyd from the /fluid excess-pressure profile at the slab faces.
#include <gtest/gtest.h>

#include <stdexcept>

#include "Fixtures.hpp"
#include "HydraulicGradient.hpp"
#include "LayerBinning.hpp"

using namespace analysis;

namespace {
snapshot::Snapshot withProfile(const std::vector<double>& z, const std::vector<double>& p) {
    auto s = fixtures::makeHandNetwork(); // bed floor 0, top 2
    snapshot::Fluid f;
    f.profileZ = z;
    f.pressure = p;
    f.dischargeVelocity.assign(z.size(), 0.0);
    f.rhoF = 1000.0;
    s.fluid = f;
    return s;
}
LayerBinning layers(const snapshot::Snapshot& s, int n) {
    LayerBinning::Params p;
    p.layers = n;
    LayerBinning b(p);
    b.compute(s);
    return b;
}
} // namespace

// Reference: a linear excess pressure p = rho_f g i (H - z) gives i_hyd = i in every slab and i_o = i
// over the bed (linear interpolation is exact for a linear profile). Tolerance 1e-12: rounding.
TEST(HydraulicGradient, LinearProfileGivesUniformGradient) {
    const double i = 0.8, g = 9.81, rho = 1000.0, H = 2.0;
    std::vector<double> z, p;
    for (int k = 0; k <= 40; ++k) {
        z.push_back(0.05 * k - 0.0);
        p.push_back(rho * g * i * (H - z.back()));
    }
    const auto s = withProfile(z, p);
    const auto bins = layers(s, 4);
    HydraulicGradient ih;
    ih.compute(s, bins);
    for (int l = 1; l <= 4; ++l) EXPECT_NEAR(ih.getLayer(l).iHyd, i, 1e-12) << l;
    EXPECT_NEAR(ih.getBed().iHyd, i, 1e-12);
}

// Reference: a profile with all the drop in the lower half (p = 2 rho g at z <= 0.5, 0 at z >= 1.5,
// linear between; slabs [0,1] and [1,2]): the faces carry p(0) = 2 rho g, p(1) = rho g, p(2) = 0,
// so both slabs have i = 1; with 4 slabs of 0.5: i = 0, 2, 2, 0 (top first). Tolerance 1e-12.
TEST(HydraulicGradient, InterpolatesAtFacesAndClampsBeyondProfile) {
    const double rg = 1000.0 * 9.81;
    const auto s = withProfile({0.5, 1.5}, {2 * rg, 0.0});
    HydraulicGradient ih;
    ih.compute(s, layers(s, 2));
    EXPECT_NEAR(ih.getLayer(1).iHyd, 1.0, 1e-12);
    EXPECT_NEAR(ih.getLayer(2).iHyd, 1.0, 1e-12);
    ih.compute(s, layers(s, 4));
    const double expected[4] = {0.0, 2.0, 2.0, 0.0};
    for (int l = 1; l <= 4; ++l) EXPECT_NEAR(ih.getLayer(l).iHyd, expected[l - 1], 1e-12) << l;
}

// Reference: without /fluid the metric cannot be computed: std::invalid_argument.
TEST(HydraulicGradient, NeedsFluidProfile) {
    const auto s = fixtures::makeHandNetwork();
    HydraulicGradient ih;
    EXPECT_THROW(ih.compute(s, layers(s, 2)), std::invalid_argument);
}
