// SPDX-License-Identifier: MIT
/*! \file SnapshotTestUtil.hpp
    \brief Shared helpers of the snapshot and importer tests: a per-test scratch folder and a
    small deterministic snapshot. */
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace testutil {

//! A fresh folder under the system temp dir, removed with everything in it at the end of the test.
class ScratchDir : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               ("fluidise-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                std::to_string(static_cast<long>(getpid())));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string file(const std::string& name) const { return (dir_ / name).string(); }
    //! Number of entries in the scratch folder.
    std::size_t entries() const {
        return static_cast<std::size_t>(
            std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()));
    }

    std::filesystem::path dir_;
};

//! A valid snapshot of \p n particles with arbitrary (non-round, signed, some -0.0) values, a
//! chain of particle-particle contacts i-(i+1), and two wall contacts of particle 0 (different
//! points: a particle touching two walls). With \p mass the particles carry mass, else density.
inline snapshot::Snapshot makeSnapshot(std::size_t n, bool mass = false, bool fluid = false) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    snapshot::Snapshot s;
    s.time = 0.123456789012345;
    s.step = 9876543210LL;
    s.source = "synthetic";
    s.domain.boxMin = {-0.01, -0.02, 0.0};
    s.domain.boxMax = {0.01, 0.02, 0.05};
    s.domain.gravity = {0.0, -0.0, -9.81};
    s.domain.periodic = {true, false, true};
    auto& p = s.particles;
    for (std::size_t i = 0; i < n; ++i) {
        p.id.push_back(static_cast<std::int64_t>(1000 + 7 * i));
        p.position.push_back({u(rng) * 0.01, u(rng) * 0.02, 0.025 + u(rng) * 0.02});
        p.radius.push_back(4e-4 + 1e-4 * std::fabs(u(rng)));
        p.velocity.push_back({u(rng) * 1e-3, -0.0, u(rng)});
        p.angularVelocity.push_back({u(rng), u(rng) * 1e5, u(rng) * 1e-300});
        if (mass) p.mass.push_back(1e-6 * (1.5 + u(rng)));
        else p.density.push_back(2650.0 + u(rng));
    }
    auto& c = s.contacts;
    auto add = [&](std::int64_t a, std::int64_t b) {
        snapshot::Vec3 d{u(rng), u(rng), u(rng)};
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        c.id1.push_back(a);
        c.id2.push_back(b);
        c.point.push_back({u(rng), u(rng), u(rng)});
        c.normal.push_back({d[0] / len, d[1] / len, d[2] / len});
        c.forceNormal.push_back({u(rng), u(rng), u(rng)});
        c.forceTangential.push_back({u(rng), -0.0, u(rng)});
        c.friction.push_back(0.3 + 0.1 * u(rng));
    };
    for (std::size_t i = 0; i + 1 < n; ++i) add(p.id[i], p.id[i + 1]);
    if (n > 0) {
        add(p.id[0], snapshot::Contacts::kWallId);
        add(p.id[0], snapshot::Contacts::kWallId);
    }
    if (fluid) {
        snapshot::Fluid f;
        for (int k = 0; k < 5; ++k) {
            f.profileZ.push_back(0.001 * k + 1e-4 * u(rng));
            f.pressure.push_back(100 * u(rng));
            f.dischargeVelocity.push_back(1e-3 * u(rng));
        }
        f.rhoF = 998.2;
        f.nuF = 1.004e-6;
        f.inletPressure = 1234.5;
        f.outletPressure = -0.0;
        f.dx = 1.6e-4;
        f.dt = 5.1e-4;
        s.fluid = f;
    }
    return s;
}

} // namespace testutil
