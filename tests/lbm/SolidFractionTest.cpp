// SPDX-License-Identifier: MIT
// Sphere-to-lattice mapping. Reference: the sphere volume 4/3 pi r^3 (docs/design.md, "Lattice Boltzmann with partially saturated cells": sum of eps within
// 1e-3 relative for r = 2.5 .. 10 at random sub-cell offsets, as walberla's
// ParticleAndVolumeFractionMappingPSM test).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "lbm/LbmSolver.hpp"
#include "lbm/SolidFraction.hpp"

namespace lbm {
namespace {

TEST(SolidFraction, SumMatchesSphereVolumeWithin1e3) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> off(0.0, 1.0);
  const Grid g{32, 32, 32};
  Real worst = 0;
  for (Real r : {2.5, 3.0, 3.7, 5.0, 6.4, 8.0, 10.0})
    for (int t = 0; t < 6; ++t) {
      const Real c[3] = {15 + off(rng), 15 + off(rng), 15 + off(rng)};
      std::vector<CellFraction> cells;
      sphereCellFractions(g, {false, false, false}, c, r, SolverParams{}.subSamples, cells);
      Real sum = 0;
      for (const CellFraction& cf : cells) {
        EXPECT_GT(cf.eps, 0);
        EXPECT_LE(cf.eps, 1);
        sum += cf.eps;
      }
      const Real rel = std::abs(sum / (4.0 / 3 * M_PI * r * r * r) - 1);
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-3) << "r = " << r;
    }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("solid fraction: worst relative volume error %.2e (s = %d)\n", worst, SolverParams{}.subSamples);
}

TEST(SolidFraction, OnlyBoundingBoxCellsAndInteriorCellsFull) {
  const Grid g{20, 20, 20};
  const Real c[3] = {9.3, 10.6, 8.1}, r = 3.2;
  std::vector<CellFraction> cells;
  sphereCellFractions(g, {false, false, false}, c, r, 12, cells);
  for (const CellFraction& cf : cells) {
    int x, y, z;
    g.coordinates(cf.cell, x, y, z);
    EXPECT_GE(x, int(std::floor(c[0] - r)));
    EXPECT_LE(x, int(std::floor(c[0] + r)));
    EXPECT_GE(z, int(std::floor(c[2] - r)));
    EXPECT_LE(z, int(std::floor(c[2] + r)));
    // a cell whose farthest corner is inside the sphere is full (exact in z, exact sampling inside)
    Real far2 = 0;
    const int p[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) far2 += std::pow(std::max(std::abs(p[a] - c[a]), std::abs(p[a] + 1 - c[a])), 2);
    if (far2 < r * r) {
      EXPECT_NEAR(cf.eps, 1.0, 1e-12);
    }
  }
}

TEST(SolidFraction, PeriodicWrapKeepsVolume) {
  // A sphere across the periodic faces keeps its whole volume; each cell appears once.
  const Grid g{16, 16, 16};
  const Real c[3] = {0.3, 15.8, 7.9}, r = 4.5;
  std::vector<CellFraction> cells;
  sphereCellFractions(g, {true, true, true}, c, r, 12, cells);
  Real sum = 0;
  std::set<std::size_t> seen;
  for (const CellFraction& cf : cells) {
    sum += cf.eps;
    EXPECT_TRUE(seen.insert(cf.cell).second);
  }
  EXPECT_NEAR(sum / (4.0 / 3 * M_PI * r * r * r), 1.0, 1e-3);
}

TEST(SolidFraction, WallClipsTheOutsidePart) {
  // Half a sphere centred on the face z = 0 of a non-periodic box: half the volume (1e-3 as above).
  const Grid g{16, 16, 16};
  const Real c[3] = {8.2, 7.7, 0.0}, r = 4.0;
  std::vector<CellFraction> cells;
  sphereCellFractions(g, {false, false, false}, c, r, 12, cells);
  Real sum = 0;
  for (const CellFraction& cf : cells) sum += cf.eps;
  EXPECT_NEAR(sum / (2.0 / 3 * M_PI * r * r * r), 1.0, 1e-3);
}

TEST(SolidFraction, OverlapSlotsAndPorosity) {
  // Two overlapping spheres share cells: those cells hold 2 slots; with the B = eps weighting the
  // porosity profile integrates the sphere volumes minus the lens, within the 1e-3 mapping error.
  SolverParams p;
  p.nx = p.ny = p.nz = 16;
  p.weighting = PsmWeighting::SolidFraction;
  LbmSolver s(p);
  const Real pos[6] = {6.2, 8.1, 8.0, 11.0, 8.3, 8.1}, vel[6] = {}, rad[2] = {3.0, 3.0};
  s.setParticles(2, pos, vel, nullptr, rad);
  const std::vector<Real> eps = s.solidFraction();
  Real solid = 0;
  int shared = 0;
  for (Real e : eps) {
    solid += e;
    if (e > 1) ++shared;
  }
  EXPECT_GT(shared, 0); // overlapping cells sum to more than 1
  EXPECT_NEAR(solid / (2 * 4.0 / 3 * M_PI * 27), 1.0, 1e-3);
  EXPECT_EQ(s.overflowCells(), 0u);
  const SliceProfiles prof = s.sliceProfiles();
  Real fluid = 0;
  for (Real phi : prof.porosity) fluid += phi * 256;
  Real clipped = 0;
  for (Real e : eps) clipped += std::min(e, 1.0);
  EXPECT_NEAR(fluid, 4096 - clipped, 1e-9);
}

} // namespace
} // namespace lbm
