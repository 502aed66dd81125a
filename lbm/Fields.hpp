// SPDX-License-Identifier: MIT
/*! \file Fields.hpp
    \brief Flat SoA storage: populations f[i*N + n] double-buffered (src holds the post-collision
    populations of the last step, dst receives the next ones; swap() exchanges them) and the PSM slots.
    SoA keeps each direction's pull stream contiguous in x, so the row kernel vectorises and streams. */
#pragma once

#include <cstdint>
#include <vector>

#include "lbm/Grid.hpp"
#include "lbm/Psm.hpp"
#include "lbm/detail/AlignedAllocator.hpp"

namespace lbm {

//! PSM slots of every cell (walberla DataTypesCodegen layout): nOverlap[n] particles cover cell n;
//! slot k < nOverlap[n] holds particle pid[k*N + n] (-1: fixed solid) with weight B[k*N + n]; epsSum
//! is the total solid fraction of the cell (valid where nOverlap > 0; may exceed 1 where grains overlap).
struct PsmSlots {
  std::vector<std::uint8_t> nOverlap;
  std::vector<std::int32_t> pid;
  detail::AlignedVector<Real> B;
  detail::AlignedVector<Real> epsSum;
  std::vector<std::uint8_t> rowSolid; //!< per row (y + ny z): 1 if any of its cells has a slot (markRows)
  //! Slot fields for the cells of grid, all cells empty.
  void resize(const Grid& grid);
  //! Recomputes rowSolid from nOverlap (after the slots changed): the sweep skips PSM work in rows without.
  void markRows(const Grid& grid);
};

//! All per-cell arrays of the solver.
class Fields {
public:
  explicit Fields(const Grid& grid);

  const Grid& grid() const { return grid_; }
  std::size_t cells() const { return N_; }

  Real* src() { return src_.data(); }               //!< post-collision populations of the last step
  const Real* src() const { return src_.data(); }
  Real* dst() { return dst_.data(); }               //!< written by the next step
  //! Exchange src and dst after a step.
  void swap() { src_.swap(dst_); }

  const detail::AlignedVector<Real>& populations() const { return src_; }
  detail::AlignedVector<Real>& populations() { return src_; }

  PsmSlots& psm() { return psm_; }
  const PsmSlots& psm() const { return psm_; }

  //! Bytes of all per-cell arrays divided by the number of cells.
  double bytesPerCell() const;

private:
  Grid grid_;
  std::size_t N_;
  detail::AlignedVector<Real> src_, dst_;
  PsmSlots psm_;
};

} // namespace lbm
