// SPDX-License-Identifier: MIT
/*! \file Psm.hpp
    \brief Partially saturated cells method (Noble & Torczynski 1998): the weighting B(eps, tau) and
    the solid collision operator Omega^s, each variant selected by an enum. The collision of a cell
    covered by particles s = 1..k is f_i* = f_i + (1 - sum_s B_s) Delta_i + sum_s B_s Omega^s_i,
    with Delta_i the BGK/TRT increment (Collision.hpp); the numbering of the variants follows
    Owen, Leonardi & Feng (2011), Int. J. Numer. Meth. Eng. 87:66-95. */
#pragma once

#include <cstdint>

#include "lbm/Equilibrium.hpp"

namespace lbm {

//! Most particles one cell can hold (slots per cell); a third particle in a cell replaces the slot with
//! the smallest solid fraction if it covers more (counted in LbmSolver::overflowCells()).
inline constexpr int kMaxOverlap = 2;

//! Weighting B of the solid operator as a function of the solid fraction eps of a cell.
enum class PsmWeighting {
  SolidFraction, //!< B = eps (Owen et al. 2011, Eq. 30, first form)
  TauDependent   //!< B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2)) (Noble & Torczynski 1998; Owen et al. 2011, Eq. 30)
};

//! Solid collision operator Omega^s_i of a cell with fluid (rho, u) and particle surface velocity v_p.
enum class SolidOperator {
  //! Omega^s_i = f_opp(i) - f_i + feq_i(rho, v_p) - feq_opp(i)(rho, u): bounce-back of the
  //! non-equilibrium part (Noble & Torczynski 1998; Owen et al. 2011, Eq. 28). Default.
  NobleTorczynski,
  //! Omega^s_i = feq_i(rho, v_p) - f_i + (1 - omega+) (f_i - feq_i(rho, u)): superposition of the
  //! solid equilibrium and the relaxed fluid non-equilibrium (Holdych 2003; Owen et al. 2011, Eq. 29).
  Superposition,
  //! Omega^s_i = f_opp(i) - feq_opp(i)(rho, v_p) + feq_i(rho, v_p) - f_i: both equilibria at the solid
  //! velocity (Owen et al. 2011, Eq. 33).
  SolidEquilibrium
};

//! The weighting B(eps, tau) of PsmWeighting.
inline Real psmWeight(PsmWeighting weighting, Real eps, Real tau) {
  if (weighting == PsmWeighting::SolidFraction) return eps;
  return eps * (tau - 0.5) / ((1 - eps) + (tau - 0.5));
}

//! Solid operator Omega^s_i for all i (see SolidOperator). feqU = feq(rho, u) of the fluid,
//! vx, vy, vz = particle surface velocity at the cell centre, omegaPlus used by Superposition only.
//! T is Real, or a SIMD vector of Reals (several cells at once).
template <class T>
inline void solidOperator(SolidOperator op, const std::array<T, d3q19::Q>& f, const std::array<T, d3q19::Q>& feqU,
                          T rho, T vx, T vy, T vz, Real omegaPlus, std::array<T, d3q19::Q>& omegaS) {
  using namespace d3q19;
  std::array<T, Q> feqV;
  equilibria(rho, vx, vy, vz, feqV);
  switch (op) {
  case SolidOperator::NobleTorczynski:
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) omegaS[i] = f[opp(i)] - f[i] + feqV[i] - feqU[opp(i)];
    break;
  case SolidOperator::Superposition:
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) omegaS[i] = feqV[i] - f[i] + (1 - omegaPlus) * (f[i] - feqU[i]);
    break;
  default: // SolidOperator::SolidEquilibrium
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) omegaS[i] = f[opp(i)] - feqV[opp(i)] + feqV[i] - f[i];
    break;
  }
}

} // namespace lbm
