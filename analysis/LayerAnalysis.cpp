// SPDX-License-Identifier: MIT
#include "LayerAnalysis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "BrokenContacts.hpp"
#include "ConstraintRatio.hpp"
#include "CoordinationNumber.hpp"
#include "HydraulicGradient.hpp"
#include "SlidingIndex.hpp"
#include "StableFraction.hpp"
#include "Stress.hpp"
#include "VoidRatio.hpp"

namespace analysis {

MetricSet MetricSet::parse(const std::string& list) {
    MetricSet m = none();
    std::stringstream ss(list);
    std::string item;
    bool any = false;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        any = true;
        if (item == "z") m.z = true;
        else if (item == "ms") m.ms = true;
        else if (item == "si") m.si = true;
        else if (item == "r") m.r = true;
        else if (item == "br") m.br = true;
        else if (item == "stress") m.stress = true;
        else if (item == "void") m.voids = true;
        else if (item == "ihyd") m.ihyd = true;
        else
            throw std::invalid_argument("--metrics: unknown metric '" + item +
                                        "' (known: z,ms,si,r,br,stress,void,ihyd)");
    }
    if (!any) throw std::invalid_argument("--metrics: empty list");
    return m;
}

struct LayerAnalysis::Reference {
    const snapshot::Snapshot* snap;
    ContactNetwork net;
    LayerBinning bins;
    Reference(const snapshot::Snapshot& s, const LayerBinning::Params& p) : snap(&s), net(s), bins(p) {
        bins.compute(s);
    }
};

LayerAnalysis::LayerAnalysis(const Params& params) : params_(params) {
    LayerBinning check(params.layers);              // validates the layer parameters
    SlidingIndex checkSi({params.slideTolerance, params.histogramBins}); // and the sliding ones
}

LayerAnalysis::~LayerAnalysis() = default;

void LayerAnalysis::setReference(const snapshot::Snapshot& ref) { ref_ = std::make_unique<Reference>(ref, params_.layers); }

const LayerBounds& LayerAnalysis::referenceBounds() const {
    if (!ref_) throw std::logic_error("LayerAnalysis: no reference");
    return ref_->bins.bounds();
}

void LayerAnalysis::checkLayers(const SnapshotRow& row) const {
    const auto& L = params_.layers;
    auto axisName = [](int a) { return std::string(1, static_cast<char>('x' + a)); };
    if (row.axis != L.axis)
        throw std::invalid_argument("layered along " + axisName(row.axis) + ", not along " + axisName(L.axis));
    const int n = L.layers;
    if (row.layers.size() != static_cast<std::size_t>(n))
        throw std::invalid_argument(std::to_string(row.layers.size()) + " layers, not " + std::to_string(n));
    std::optional<LayerBounds> B;
    std::string whose = "the reference's";
    if (ref_) {
        B = ref_->bins.bounds();
    } else if (L.floor && L.top) { // the bounds LayerBinning::boundsFor gives for any snapshot
        whose = "those of the given floor and top";
        B.emplace();
        B->axis = L.axis;
        B->n = n;
        B->floor = *L.floor;
        B->lo = *L.floor + L.excludeBottom;
        B->hi = *L.top;
    }
    // rows written by LayerTable::writeJson hold shortest round-trip doubles and match exactly; the
    // tolerance only forgives a file whose numbers were rewritten with fewer digits
    const double tol = B ? 1e-9 * std::abs(B->hi - B->lo) : 0.0;
    std::ostringstream m;
    m.precision(12);
    for (int g = 0; g <= n; ++g) {
        const LayerRow& r = g < n ? row.layers[g] : row.bed;
        const std::string name = g < n ? "layer " + std::to_string(g + 1) : "bed";
        if (g < n && r.layer != g + 1)
            throw std::invalid_argument(name + ": numbered " + std::to_string(r.layer));
        if (!B) continue;
        const double lo = g < n ? B->zMin(g + 1) : B->lo, hi = g < n ? B->zMax(g + 1) : B->hi;
        if (std::abs(r.zMin - lo) <= tol && std::abs(r.zMax - hi) <= tol) continue;
        m << name << ": bounds [" << r.zMin << ", " << r.zMax << "] m, not " << whose << " [" << lo << ", " << hi
          << "] m";
        throw std::invalid_argument(m.str());
    }
}

SnapshotRow LayerAnalysis::compute(const snapshot::Snapshot& snap, const std::string& file) const {
    const MetricSet& m = params_.metrics;
    const ContactNetwork net(snap);
    LayerBinning bins(params_.layers);
    if (ref_) bins.compute(snap, ref_->bins.bounds());
    else bins.compute(snap);
    const int n = bins.numLayers();
    const auto& B = bins.bounds();

    SnapshotRow out;
    out.file = file;
    out.time = snap.time;
    out.axis = B.axis;
    out.layers.resize(n);
    auto rowOf = [&](int g) -> LayerRow& { return g < n ? out.layers[g] : out.bed; };
    for (int g = 0; g <= n; ++g) {
        LayerRow& r = rowOf(g);
        r.layer = g < n ? g + 1 : 0;
        r.zMin = g < n ? B.zMin(g + 1) : B.lo;
        r.zMax = g < n ? B.zMax(g + 1) : B.hi;
        r.Np = g < n ? bins.size(g + 1) : bins.bedSize();
    }
    for (int g = 0; g < n; ++g) {
        double dMax = 0.0;
        for (auto p = bins.begin(g + 1); p != bins.end(g + 1); ++p) dMax = std::max(dMax, 2 * snap.particles.radius[*p]);
        if (bins.size(g + 1) > 0) {
            out.layers[g].dMax = dMax;
            out.bed.dMax = std::max(out.bed.dMax.value_or(0.0), dMax);
        }
    }

    const bool needZ = m.z || m.r;
    const bool needSi = m.si || m.r;
    CoordinationNumber z;
    SlidingIndex si({params_.slideTolerance, params_.histogramBins});
    if (needZ) z.compute(net, bins);
    if (needSi) si.compute(net, bins);
    if (m.z) {
        out.d50 = z.getD50();
        out.d85 = z.getD85();
        for (int g = 0; g <= n; ++g) {
            const auto& zr = g < n ? z.getLayer(g + 1) : z.getBed();
            LayerRow& r = rowOf(g);
            r.Nc = zr.Nc;
            r.Z = zr.Z;
            r.Zd50 = zr.Zd50;
            r.Zd85 = zr.Zd85;
            r.Z50 = zr.Z50;
            r.ZinLayer = zr.ZinLayer;
            r.Zcdf = zr.cdf;
        }
    }
    if (m.ms) {
        StableFraction ms;
        ms.compute(net, bins);
        for (int g = 0; g <= n; ++g) rowOf(g).Ms = (g < n ? ms.getLayer(g + 1) : ms.getBed()).Ms;
    }
    if (m.si) {
        for (int g = 0; g <= n; ++g) {
            const auto& s = g < n ? si.getLayer(g + 1) : si.getBed();
            LayerRow& r = rowOf(g);
            r.Sc = s.Sc;
            r.sliding = SlidingRow{s.SiMean, s.SiMax, s.strong, s.weak, s.ScStrong, s.ScWeak, s.histogram};
        }
    }
    if (m.r) {
        ConstraintRatio cr;
        cr.compute(net, bins, z, si);
        for (int g = 0; g <= n; ++g) rowOf(g).R = (g < n ? cr.getLayer(g + 1) : cr.getBed()).R;
    }
    if (m.br && ref_) {
        BrokenContacts br;
        br.compute(net, ref_->bins, ref_->net);
        for (int g = 0; g <= n; ++g) rowOf(g).BR = (g < n ? br.getLayer(g + 1) : br.getBed()).BR;
    }
    if (m.stress) {
        Stress st;
        st.compute(net, bins);
        for (int g = 0; g <= n; ++g) {
            const auto& s = g < n ? st.getLayer(g + 1) : st.getBed();
            const auto& S = s.sigma;
            rowOf(g).sigma = std::array<double, 6>{S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(0, 2), S(1, 2)};
            rowOf(g).K = s.K;
        }
    }
    if (m.voids) {
        VoidRatio vr;
        vr.compute(snap, bins);
        out.S2 = vr.getS2();
        for (int g = 0; g <= n; ++g) rowOf(g).e = (g < n ? vr.getLayer(g + 1) : vr.getBed()).e;
    }
    if (m.ihyd && snap.fluid && B.axis == 2) {
        HydraulicGradient ih;
        ih.compute(snap, bins);
        for (int g = 0; g <= n; ++g) rowOf(g).iHyd = (g < n ? ih.getLayer(g + 1) : ih.getBed()).iHyd;
    }
    return out;
}

} // namespace analysis
