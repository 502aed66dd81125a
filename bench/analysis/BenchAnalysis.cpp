// SPDX-License-Identifier: MIT
// fluidise-bench-analysis [FILE] [N_SIDE] [--keep]: builds a jittered simple-cubic packing of N_SIDE^3 grains
// (default 100^3 = 1,000,000 grains, ~2,970,000 contacts, fixed seed) in memory, writes it as a
// snapshot, then reports side by side (a) reading it back from the page cache (readSnapshot: HDF5,
// the direct read path and validation; the best of 3 reads after one warm-up read, as GB/s of file)
// and (b) every metric for 10 layers (network, binning, Z, Ms, Si/Sc, R, B_R against the snapshot
// itself as reference, stress, void ratio, i_hyd), their sum (the analysis end to end) and the memory
// peak (getrusage maxrss) against the file size. Targets: (a) >= 1 GB/s; (a) + (b) < 2 s on 2 cores;
// peak < 3x the file. --keep leaves FILE in place (default: removed).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "LayerAnalysis.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace {

// ---- parameters (SI) ----
constexpr double kSpacing = 1e-3;  // lattice spacing a [m]
constexpr double kJitter = 0.01;   // centre jitter, fraction of a
constexpr double kRadiusSpread = 0.02; // radius spread, fraction of a/2
constexpr double kForce = 1e-3;    // mean normal force [N]
constexpr double kMu = 0.3;        // friction [-]
constexpr int kLayers = 10;
constexpr unsigned kSeed = 20230101;

snapshot::Snapshot makePacking(int n) {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    snapshot::Snapshot s;
    s.source = "synthetic";
    s.domain.boxMin = {0, 0, 0};
    s.domain.boxMax = {n * kSpacing, n * kSpacing, 1.2 * n * kSpacing};
    const std::size_t N = static_cast<std::size_t>(n) * n * n;
    auto& p = s.particles;
    p.id.resize(N);
    p.position.resize(N);
    p.radius.resize(N);
    p.velocity.assign(N, {0, 0, 0});
    p.angularVelocity.assign(N, {0, 0, 0});
    p.density.assign(N, 2650.0);
    auto idx = [n](int i, int j, int k) { return (static_cast<std::size_t>(k) * n + j) * n + i; };
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const std::size_t q = idx(i, j, k);
                p.id[q] = static_cast<std::int64_t>(q) + 1;
                const double r = 0.5 * kSpacing * (1.0 - kRadiusSpread * (1.0 + u(rng)) / 2.0);
                p.radius[q] = r;
                p.position[q] = {(i + 0.5 + kJitter * u(rng)) * kSpacing, (j + 0.5 + kJitter * u(rng)) * kSpacing,
                                 (k + 0.5 + kJitter * u(rng)) * kSpacing};
            }
    auto& c = s.contacts;
    const std::size_t M = 3 * N;
    c.reserve(M);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                for (int ax = 0; ax < 3; ++ax) {
                    const int ii = i + (ax == 0), jj = j + (ax == 1), kk = k + (ax == 2);
                    if (ii >= n || jj >= n || kk >= n) continue;
                    const std::size_t a = idx(i, j, k), b = idx(ii, jj, kk);
                    const auto& xa = p.position[a];
                    const auto& xb = p.position[b];
                    snapshot::Vec3 d{xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
                    const double L = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    const snapshot::Vec3 nv{d[0] / L, d[1] / L, d[2] / L};
                    const double fn = kForce * (1.0 + 0.5 * u(rng));
                    // tangential force perpendicular to the normal, |ft| up to mu fn
                    snapshot::Vec3 t{u(rng), u(rng), u(rng)};
                    const double tn = t[0] * nv[0] + t[1] * nv[1] + t[2] * nv[2];
                    for (int m = 0; m < 3; ++m) t[m] -= tn * nv[m];
                    const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
                    const double ft = kMu * fn * 0.5 * (1.0 + u(rng));
                    c.add(p.id[a], p.id[b], {xa[0] + 0.5 * d[0], xa[1] + 0.5 * d[1], xa[2] + 0.5 * d[2]}, nv,
                          {-fn * nv[0], -fn * nv[1], -fn * nv[2]}, {ft * t[0] / tl, ft * t[1] / tl, ft * t[2] / tl},
                          kMu);
                }
    snapshot::Fluid f;
    for (int z = 0; z <= 200; ++z) {
        f.profileZ.push_back(z * 1.2 * n * kSpacing / 200);
        f.pressure.push_back(1000.0 * 9.81 * 0.5 * (1.2 * n * kSpacing - f.profileZ.back()));
        f.dischargeVelocity.push_back(1e-4);
    }
    s.fluid = f;
    return s;
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    bool keep = false;
    for (auto it = args.begin(); it != args.end();)
        if (*it == "--keep") keep = true, it = args.erase(it);
        else ++it;
    const std::string file = args.size() > 0 ? args[0] : "fluidise-bench-analysis.h5";
    const int n = args.size() > 1 ? std::stoi(args[1]) : 100;
    using Clock = std::chrono::steady_clock;
    std::size_t particles = 0, contacts = 0;
    {
        const auto t0 = Clock::now();
        const auto s = makePacking(n);
        particles = s.particles.size();
        contacts = s.contacts.size();
        const auto t1 = Clock::now();
        snapshot::writeSnapshot(file, s);
        const auto t2 = Clock::now();
        std::printf("built %zu grains, %zu contacts in %.3f s; wrote %s in %.3f s\n", particles, contacts,
                    seconds(t0, t1), file.c_str(), seconds(t1, t2));
    }
    const double fileSize = static_cast<double>(std::filesystem::file_size(file));

    // (a) the read: one warm-up (page cache, allocator), then the best of three
    double a = 1e300;
    for (int k = 0; k < 4; ++k) {
        const auto t0 = Clock::now();
        const snapshot::Snapshot s = snapshot::readSnapshot(file);
        const double t = seconds(t0, Clock::now());
        if (k > 0) a = std::min(a, t);
    }
    const auto t0 = Clock::now();
    const snapshot::Snapshot snap = snapshot::readSnapshot(file);
    const auto t1 = Clock::now();
    const double last = seconds(t0, t1);

    analysis::LayerAnalysis::Params p;
    p.layers.layers = kLayers;
    analysis::LayerAnalysis la(p);
    la.setReference(snap); // B_R against the snapshot itself: a full id-matched lookup of every contact
    const auto row = la.compute(snap, file);
    const auto t2 = Clock::now();

    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double peak = static_cast<double>(ru.ru_maxrss) * 1024.0;
    const double b = seconds(t1, t2);
    std::printf("(a) read snapshot (%.1f MB):   %.3f s = %.2f GB/s (best of 3; this run's read %.3f s)   target >= 1 GB/s\n",
                fileSize / 1e6, a, fileSize / a / 1e9, last);
    std::printf("(b) all metrics, %d layers:    %.3f s\n", kLayers, b);
    std::printf("(a) + (b) end to end:          %.3f s   target < 2 s\n", a + b);
    std::printf("(b)/(a) = %.2f\n", b / a);
    std::printf("peak memory %.1f MB, snapshot file %.1f MB, ratio %.2f (target < 3)\n", peak / 1e6, fileSize / 1e6,
                peak / fileSize);
    std::printf("check: bed Z = %.4f, Ms = %.4f, Sc = %.4f, R = %.4f, B_R = %.1f %%, e = %.4f, sigma_zz = %.4g Pa\n",
                *row.bed.Z, *row.bed.Ms, *row.bed.Sc, *row.bed.R, *row.bed.BR, *row.bed.e, (*row.bed.sigma)[2]);
    if (!keep) std::filesystem::remove(file);
    return 0;
}
