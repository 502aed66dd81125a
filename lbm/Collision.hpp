// SPDX-License-Identifier: MIT
/*! \file Collision.hpp
    \brief BGK and TRT collision of one cell with Guo forcing, as an increment Delta_i so that the
    post-collision populations are f_i + Delta_i (PSM scales Delta by 1 - B). */
#pragma once

#include "lbm/Equilibrium.hpp"

namespace lbm {

//! Collision model, chosen at run time.
enum class CollisionModel {
  BGK, //!< single relaxation time (Bhatnagar, Gross & Krook 1954)
  TRT  //!< two relaxation times (Ginzburg, Verhaeghe & d'Humieres 2008), magic parameter Lambda
};

//! Relaxation rates. BGK: omegaPlus = omegaMinus = 1/tau. TRT: omegaPlus = 1/tau sets the viscosity
//! nu = (tau - 1/2)/3 and omegaMinus follows from the magic parameter
//! Lambda = (1/omegaPlus - 1/2)(1/omegaMinus - 1/2) (Ginzburg et al. 2008, Eq. 9).
struct Relaxation {
  Real omegaPlus = 1;
  Real omegaMinus = 1;

  //! Rates for a model, tau > 1/2 and (TRT) magic > 0; the caller validates the ranges.
  static Relaxation make(CollisionModel model, Real tau, Real magic) {
    Relaxation r;
    r.omegaPlus = 1 / tau;
    r.omegaMinus = model == CollisionModel::BGK ? r.omegaPlus : 1 / (0.5 + magic / (tau - 0.5));
    return r;
  }
};

//! The parts of the collision increment of one direction pair (i, opp(i) = i + 1), i odd: the even and
//! odd parts of the increment (Delta_i = dPlus + dMinus, Delta_opp(i) = dPlus - dMinus), of the
//! equilibrium (feq_i = eqPlus + eqMinus) and of the populations (f+-_i = (f_i +- f_opp(i)) / 2).
//! The PSM update (Psm.hpp) mixes the solid operator into these without recomputing the equilibrium.
template <class T> struct PairParts {
  T dPlus, dMinus, eqPlus, eqMinus, fPlus, fMinus;
};

//! Collision of one cell pair by pair, with Guo forcing (the formula of collisionIncrement()): calls
//! rest(delta0, feq0) for the rest direction, then pair(i, PairParts) for i = 1, 3, ..., 17.
template <bool Forced, class T, class Rest, class Pair>
inline void relaxPairs(const Relaxation& rel, const std::array<T, d3q19::Q>& f, T rho, T ux, T uy, T uz, Real Fx,
                       Real Fy, Real Fz, Rest&& rest, Pair&& pair) {
  using namespace d3q19;
  const T uu = ux * ux + uy * uy + uz * uz;
  const Real kp = 1 - 0.5 * rel.omegaPlus, km = 1 - 0.5 * rel.omegaMinus;
  T uF = uu - uu;
  if constexpr (Forced) uF = ux * Fx + uy * Fy + uz * Fz;
  {
    const T feq0 = w[0] * rho * (1 - 1.5 * uu);
    T delta0 = -rel.omegaPlus * (f[0] - feq0);
    if constexpr (Forced) delta0 += (kp * w[0] * -3) * uF;
    rest(delta0, feq0);
  }
#pragma GCC unroll 9
  for (int i = 1; i < Q; i += 2) {
    const T cu = latticeDot(i, ux, uy, uz);
    PairParts<T> p;
    p.eqPlus = w[i] * rho * (1 + 4.5 * cu * cu - 1.5 * uu);
    p.eqMinus = (w[i] * 3) * rho * cu;
    p.fPlus = 0.5 * (f[i] + f[i + 1]);
    p.fMinus = 0.5 * (f[i] - f[i + 1]);
    p.dPlus = -rel.omegaPlus * (p.fPlus - p.eqPlus);
    p.dMinus = -rel.omegaMinus * (p.fMinus - p.eqMinus);
    if constexpr (Forced) {
      const Real cF = c[i][0] * Fx + c[i][1] * Fy + c[i][2] * Fz;
      p.dPlus += (kp * w[i]) * (9 * cF * cu - 3 * uF);
      p.dMinus += km * w[i] * 3 * cF;
    }
    pair(i, p);
  }
}

//! Collision increment with Guo forcing, Delta_i = -omega+ (f+_i - feq+_i) - omega- (f-_i - feq-_i)
//!   + (1 - omega+/2) S+_i + (1 - omega-/2) S-_i,
//! with f+-_i = (f_i +- f_opp(i))/2, the Guo source S_i = w_i [3 (c_i - u).F + 9 (c_i.u)(c_i.F)]
//! (Guo, Zheng & Shi 2002, Eq. 20; Kruger et al. 2017, Eq. 6.14) split into its even part
//! S+_i = w_i [9 (c_i.u)(c_i.F) - 3 u.F] and odd part S-_i = 3 w_i c_i.F (Seta 2013, Eq. 24).
//! u must be the force-corrected velocity (j + F/2)/rho (Guo et al. 2002, Eq. 21). With
//! omegaPlus == omegaMinus this is exactly BGK with Guo forcing.
//! T is Real, or a SIMD vector of Reals (several cells at once, GCC vector extension). Forced = false
//! compiles the source terms out (a scene without body force; Fx, Fy, Fz are then ignored and taken as 0).
template <bool Forced = true, class T>
inline void collisionIncrement(const Relaxation& rel, const std::array<T, d3q19::Q>& f, T rho, T ux, T uy, T uz,
                               Real Fx, Real Fy, Real Fz, std::array<T, d3q19::Q>& delta) {
  relaxPairs<Forced>(
      rel, f, rho, ux, uy, uz, Fx, Fy, Fz, [&](T delta0, T) { delta[0] = delta0; },
      [&](int i, const PairParts<T>& p) {
        delta[i] = p.dPlus + p.dMinus;
        delta[i + 1] = p.dPlus - p.dMinus;
      });
}

} // namespace lbm
