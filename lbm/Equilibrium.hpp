// SPDX-License-Identifier: MIT
/*! \file Equilibrium.hpp
    \brief Second-order equilibrium and the moments of one cell's populations (pure inline functions). */
#pragma once

#include <array>

#include "lbm/D3Q19.hpp"

namespace lbm {

using Pops = std::array<Real, d3q19::Q>; //!< the 19 populations of one cell

//! c_i . (x, y, z) with the zero components of c_i left out (i a compile-time index in unrolled loops:
//! no multiplication by 0 or 1 is left; the sum is the one of the full dot product, exactly).
template <class T> inline T latticeDot(int i, T x, T y, T z) {
  using namespace d3q19;
  const T a[3] = {x, y, z};
  T s = x - x;
  bool first = true;
  for (int k = 0; k < 3; ++k) {
    if (!c[i][k]) continue;
    const T term = c[i][k] > 0 ? a[k] : -a[k];
    s = first ? term : s + term;
    first = false;
  }
  return s;
}

//! Equilibrium of direction i: feq_i = w_i rho (1 + 3 c.u + 4.5 (c.u)^2 - 1.5 u.u)
//! (Qian, d'Humieres & Lallemand 1992; Kruger et al. 2017, Eq. 3.54 with cs^2 = 1/3).
//! T is Real, or a SIMD vector of Reals (several cells at once, GCC vector extension).
template <class T> inline T equilibrium(int i, T rho, T ux, T uy, T uz) {
  using namespace d3q19;
  const T cu = Real(c[i][0]) * ux + Real(c[i][1]) * uy + Real(c[i][2]) * uz;
  const T uu = ux * ux + uy * uy + uz * uz;
  return w[i] * rho * (1 + 3 * cu + 4.5 * cu * cu - 1.5 * uu);
}

//! All 19 equilibria, see equilibrium().
template <class T> inline void equilibria(T rho, T ux, T uy, T uz, std::array<T, d3q19::Q>& feq) {
#pragma GCC unroll 19
  for (int i = 0; i < d3q19::Q; ++i) feq[i] = equilibrium(i, rho, ux, uy, uz);
}

//! Density rho = sum_i f_i and momentum j = sum_i f_i c_i (Kruger et al. 2017, Eqs. 3.60-3.61).
//! T is Real, or a SIMD vector of Reals (several cells at once, GCC vector extension).
template <class T> inline void moments(const std::array<T, d3q19::Q>& f, T& rho, T& jx, T& jy, T& jz) {
  using namespace d3q19;
  rho = f[0];
  jx = jy = jz = f[0] - f[0];
#pragma GCC unroll 18
  for (int i = 1; i < Q; ++i) {
    rho += f[i];
    if (c[i][0]) jx += c[i][0] > 0 ? f[i] : -f[i];
    if (c[i][1]) jy += c[i][1] > 0 ? f[i] : -f[i];
    if (c[i][2]) jz += c[i][2] > 0 ? f[i] : -f[i];
  }
}

} // namespace lbm
