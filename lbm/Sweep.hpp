// SPDX-License-Identifier: MIT
/*! \file Sweep.hpp
    \brief The fused pull-stream + collide sweep over all cells and the on-demand moment pass.
    Building blocks (inline, per cell): gatherCell() pulls f_i(x) = f*_i(x - c_i) from the source
    array with the face boundaries of Boundary.hpp; collisionIncrement() (Collision.hpp) relaxes a
    fluid cell; the PSM cell update mixes in the solid operator (Psm.hpp) and adds the momentum
    exchange to its particles (detail/CellKernels.hpp). Interior rows take the vectorised row kernels
    of detail/RowKernels.hpp (pure fluid, or with PSM cells) without boundary logic. */
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "lbm/Collision.hpp"
#include "lbm/Fields.hpp"
#include "lbm/Particles.hpp"
#include "lbm/SolverParams.hpp"

namespace lbm::detail {

//! Grids smaller than this run the sweep on one thread: thread start-up and barriers cost more than
//! the work, and much more when the cores are shared.
inline constexpr std::size_t kParallelMinCells = 32768;

//! Read-only inputs of one sweep.
struct SweepInput {
  const Grid* grid = nullptr;
  const SolverParams* params = nullptr;
  Relaxation rel;
  std::array<bool, 3> periodic{};
  const Real* src = nullptr;       //!< post-collision populations of the previous step
  Real* dst = nullptr;             //!< receives the post-collision populations of this step
  const PsmSlots* psm = nullptr;
  const ParticleSet* particles = nullptr;
};

//! Reductions of one sweep over the pre-collision moments.
struct SweepResult {
  Real maxU2 = 0;               //!< largest |u|^2 of any cell
  std::size_t nonFinite = 0;    //!< cells whose density was NaN or Inf
};

//! One LBM step f* -> f*' over all cells (stream, then collide). loads gets one buffer per thread of
//! 6 (np + 1) values: force (3) and torque (3) per particle, the last entry for the fixed solids;
//! every buffer is zeroed here (also those of threads that do not run), the caller sums them all.
SweepResult streamCollide(const SweepInput& in, std::vector<std::vector<Real>>& loads);

//! Density and force-corrected velocity u = (j + F / 2) / rho of every cell at the time level
//! the next step() starts from (stream of the current src, without collision). u is SoA (3 N).
void macroscopic(const SweepInput& in, std::vector<Real>& rho, std::vector<Real>& u);

//! The lattice's mass flux along z through each z slice k: the mass crossing the slice's lower and upper
//! faces in the streaming of the current src (the one macroscopic() reports the result of), averaged over
//! the two faces. Computed as the slice sum of (j_post + j_pre) / 2, j_post = sum_i c_iz f*_i of src and
//! j_pre that of the streamed populations: each population counts once at the face it crosses, and one
//! bounced back at a lateral wall crosses none (its two terms cancel). Exact in any state; in a steady
//! flow the same in every slice (mass conservation). u = (j_pre + F / 2) / rho instead leaves out the
//! half of the solid operators' momentum, which in a partly solid PSM cell is not small.
std::vector<Real> sliceMassFlux(const SweepInput& in);

} // namespace lbm::detail
