// SPDX-License-Identifier: MIT
/*! \file D3Q19.hpp
    \brief The D3Q19 velocity set: rest, 6 faces, 12 edges, opposite directions adjacent (i, i+1)
    as in FluidX3D, checked at compile time. */
#pragma once

#include "lbm/Real.hpp"

namespace lbm::d3q19 {

inline constexpr int Q = 19;            //!< number of discrete velocities
inline constexpr Real cs2 = 1.0 / 3.0;  //!< lattice speed of sound squared, c_s^2 = 1/3 (Kruger et al. 2017, Tab. 3.3)

//! Velocity components c[i] = (cx, cy, cz). Order: 0 rest; 1..6 faces; 7..18 edges; for i >= 1 the
//! opposite of i is i+1 (odd i) or i-1 (even i).
inline constexpr int c[Q][3] = {
    {0, 0, 0},                                                                  // rest
    {1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 0, 1},  {0, 0, -1},      // faces
    {1, 1, 0},  {-1, -1, 0}, {1, 0, 1},  {-1, 0, -1}, {0, 1, 1},  {0, -1, -1},   // edges
    {1, -1, 0}, {-1, 1, 0}, {1, 0, -1}, {-1, 0, 1}, {0, 1, -1}, {0, -1, 1}};

//! Lattice weights: rest 1/3, faces 1/18, edges 1/36 (Kruger et al. 2017, Tab. 3.3).
inline constexpr Real w[Q] = {1.0 / 3.0,
                              1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                              1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                              1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};

//! Index of the opposite direction, c[opp(i)] = -c[i].
constexpr int opp(int i) { return i == 0 ? 0 : ((i & 1) ? i + 1 : i - 1); }

namespace check {
constexpr Real absval(Real x) { return x < 0 ? -x : x; }
constexpr bool weightsSumToOne() {
  Real s = 0;
  for (int i = 0; i < Q; ++i) s += w[i];
  return absval(s - 1) < 1e-15;
}
constexpr bool firstMomentVanishes() {
  for (int a = 0; a < 3; ++a) {
    Real s = 0;
    for (int i = 0; i < Q; ++i) s += w[i] * c[i][a];
    if (absval(s) > 1e-15) return false;
  }
  return true;
}
constexpr bool secondMomentIsIsotropic() {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Real s = 0;
      for (int i = 0; i < Q; ++i) s += w[i] * c[i][a] * c[i][b];
      if (absval(s - (a == b ? cs2 : 0.0)) > 1e-15) return false;
    }
  return true;
}
constexpr bool oppositesAreConsistent() {
  for (int i = 0; i < Q; ++i) {
    if (opp(opp(i)) != i) return false;
    for (int a = 0; a < 3; ++a)
      if (c[opp(i)][a] != -c[i][a]) return false;
    if (w[opp(i)] != w[i]) return false;
  }
  return true;
}
} // namespace check

static_assert(check::weightsSumToOne(), "D3Q19: sum of weights must be 1");
static_assert(check::firstMomentVanishes(), "D3Q19: sum w_i c_i must vanish");
static_assert(check::secondMomentIsIsotropic(), "D3Q19: sum w_i c_ia c_ib must equal cs^2 delta_ab");
static_assert(check::oppositesAreConsistent(), "D3Q19: opp(opp(i)) == i and c_opp(i) == -c_i");

} // namespace lbm::d3q19
