// SPDX-License-Identifier: MIT
/*! \file SolidFraction.hpp
    \brief Sphere-to-lattice mapping: the solid fraction eps of every cell a sphere cuts, computed
    only over the sphere's bounding box, and the PSM slots (B, particle id) built from it. */
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "lbm/Fields.hpp"
#include "lbm/Particles.hpp"
#include "lbm/Psm.hpp"

namespace lbm {

//! One covered cell: linear cell index and solid fraction in (0, 1].
struct CellFraction {
  std::size_t cell;
  Real eps;
};

//! Solid fractions of the cells cut by the sphere (centre, radius r) in lattice coordinates.
//! Method: s x s sample columns per cell footprint in (x, y); along each column the sphere's chord
//! [z_c - h, z_c + h], h = sqrt(r^2 - dx^2 - dy^2), is split exactly among the cells it crosses, so the
//! fraction is exact along z and a midpoint rule of spacing 1/s in x and y (a column variant of the
//! super-sampling of walberla's OverlapFraction). Periodic axes wrap (2 r must not exceed the box);
//! on non-periodic axes the part of the sphere outside the box is dropped. Columns that miss the sphere
//! are skipped; columns at least one cell inside its silhouette use max(2, s/3) samples per side.
//! Results are appended to out.
//! Measured worst relative error of the sum over a sphere against 4/3 pi r^3, r = 2.5 ... 10, random
//! offsets: 1.03e-3 (s = 8), 4.5e-4 (s = 12, the default), 2.4e-4 (s = 16); 1 <= s <= 64.
void sphereCellFractions(const Grid& grid, const std::array<bool, 3>& periodic, const Real centre[3], Real r,
                         int s, std::vector<CellFraction>& out);

//! Builds the PSM slots of all cells from a particle set and an optional fixed-solid field.
class SphereMapper {
public:
  //! Clears the slots, writes the fixed solids (pid -1, eps from fixedEps where > 0, if not empty),
  //! then every particle in order (B from the weighting; see kMaxOverlap for overflow).
  //! Deterministic: the result does not depend on the number of threads.
  void map(const Grid& grid, const std::array<bool, 3>& periodic, const ParticleSet& particles,
           const std::vector<Real>& fixedEps, int subSamples, PsmWeighting weighting, Real tau, PsmSlots& slots);
  //! Cells that more than kMaxOverlap solids covered in the last map() call.
  std::size_t overflowCells() const { return overflow_; }

private:
  void claim(PsmSlots& slots, std::size_t N, std::size_t cell, std::int32_t pid, Real eps, Real B);
  std::vector<std::vector<CellFraction>> perParticle_;
  std::size_t overflow_ = 0;
};

} // namespace lbm
