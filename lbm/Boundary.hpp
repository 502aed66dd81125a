// SPDX-License-Identifier: MIT
/*! \file Boundary.hpp
    \brief Boundary conditions on the six domain faces. Every non-periodic condition sits half-way
    between the outermost cell centre and the face (cell faces at 0 and n in lattice coordinates) and
    is applied during pull streaming: a population that would be pulled from outside the domain is
    rebuilt from the post-collision populations f* of the boundary cell itself (walls: f*_opp(i);
    pressure: f*_i and the cell's moments). */
#pragma once

#include "lbm/D3Q19.hpp"

namespace lbm {

//! The six faces of the box; face = 2 * axis + (0 for the min side, 1 for the max side).
enum class Face { XMin = 0, XMax = 1, YMin = 2, YMax = 3, ZMin = 4, ZMax = 5 };

//! Kind of a face's boundary. Both faces of an axis are periodic or neither is.
enum class BoundaryKind {
  Periodic, //!< wrap around to the opposite face
  Wall,     //!< half-way bounce-back, optionally moving with FaceBoundary::velocity
  Velocity, //!< velocity inlet/outlet: half-way bounce-back with a prescribed velocity (Ladd 1994)
  Pressure  //!< density (pressure p = cs^2 rho) on the face, non-equilibrium extrapolation (Guo et al. 2002)
};

//! Boundary of one face.
struct FaceBoundary {
  BoundaryKind kind = BoundaryKind::Periodic;
  Real density = 1;                 //!< Pressure: prescribed density rho_w at the face (lattice units)
  Real velocity[3] = {0, 0, 0};     //!< Wall / Velocity: velocity of the face (lattice units)
};

//! Precedence where a population enters through an edge shared by two boundary faces: a velocity face
//! wins over a wall (so that every inlet cell injects rho u_w, and the inflow is u_w times the face area),
//! which wins over a pressure face.
inline int boundaryPrecedence(BoundaryKind k) {
  switch (k) {
  case BoundaryKind::Velocity: return 3;
  case BoundaryKind::Wall: return 2;
  case BoundaryKind::Pressure: return 1;
  default: return 0;
  }
}

//! Moving half-way bounce-back for the incoming direction i of a boundary cell:
//! f_i(x, t+1) = f*_opp(i)(x, t) + 2 w_i rho c_i.u_w / cs^2 (Ladd 1994; Kruger et al. 2017, Eq. 5.26).
//! rho is the density of the boundary cell; u_w = 0 gives the resting no-slip wall.
inline Real bounceBack(int i, Real fOppPost, Real rho, const Real uw[3]) {
  using namespace d3q19;
  const Real cu = c[i][0] * uw[0] + c[i][1] * uw[1] + c[i][2] * uw[2];
  return fOppPost + 2 * w[i] * rho * cu / cs2;
}

//! Pressure face by non-equilibrium extrapolation (Guo, Zheng & Shi 2002, Chin. Phys. 11:366, Eq. 9)
//! for the incoming direction i of a boundary cell x. The ghost node x - c_i lies one cell beyond the
//! face; m is its neighbour inside the domain along the face normal (post-collision state f*_i, density
//! rho_c and velocity u_c of m; m = x for the normal direction). The ghost gets density 2 rho_w - rho_c (so that the
//! linear interpolant equals rho_w on the face), velocity u_c and the non-equilibrium part of the
//! boundary cell, f_i = feq_i(2 rho_w - rho_c, u_c) + f*_i - feq_i(rho_c, u_c), which simplifies to
//! f_i = f*_i + 2 (rho_w - rho_c) w_i (1 + 3 c_i.u + 4.5 (c_i.u)^2 - 1.5 u.u).
//! Unlike anti-bounce-back it keeps the shear non-equilibrium, so the face density is uniform
//! across a sheared inflow (measured: pressure-driven Poiseuille converges at second order).
inline Real pressureExtrapolation(int i, Real fPost, Real rhoW, Real rhoC, Real ux, Real uy, Real uz) {
  using namespace d3q19;
  const Real cu = c[i][0] * ux + c[i][1] * uy + c[i][2] * uz;
  const Real uu = ux * ux + uy * uy + uz * uz;
  return fPost + 2 * (rhoW - rhoC) * w[i] * (1 + 3 * cu + 4.5 * cu * cu - 1.5 * uu);
}

} // namespace lbm
