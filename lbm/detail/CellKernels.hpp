// SPDX-License-Identifier: MIT
/*! \file CellKernels.hpp
    \brief Scalar per-cell building blocks of the sweep: the boundary-aware pull (gatherCell) and the
    collision of one cell with its PSM slots (collideCell). Used for boundary cells, the tails of PSM
    rows and the on-demand moments. */
#pragma once

#include <algorithm>
#include <cmath>

#include "lbm/Boundary.hpp"
#include "lbm/Sweep.hpp"

namespace lbm::detail {

using d3q19::Q;
using d3q19::c;

//! Post-collision density and velocity j*/rho* of cell m.
inline void postMoments(const Real* src, std::size_t N, std::size_t m, Real& rho, Real u[3]) {
  rho = u[0] = u[1] = u[2] = 0;
  for (int k = 0; k < Q; ++k) {
    const Real fk = src[std::size_t(k) * N + m];
    rho += fk;
    for (int a = 0; a < 3; ++a) u[a] += c[k][a] * fk;
  }
  for (int a = 0; a < 3; ++a) u[a] /= rho;
}

//! Pull of all 19 populations of cell (x, y, z) with periodic wrap and the face boundaries.
inline void gatherCell(const SweepInput& in, int x, int y, int z, Pops& f) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells(), n = g.index(x, y, z);
  const int ext[3] = {g.nx, g.ny, g.nz};
  const int pos[3] = {x, y, z};
  bool haveCell = false;
  Real rhoC = 1, uC[3] = {0, 0, 0};
  for (int i = 0; i < Q; ++i) {
    int s[3];
    bool outside[3] = {false, false, false};
    int face = -1, prec = 0;
    for (int a = 0; a < 3; ++a) {
      s[a] = pos[a] - c[i][a];
      int cand = -1;
      if (s[a] < 0) {
        if (in.periodic[a]) s[a] += ext[a]; else cand = 2 * a;
      } else if (s[a] >= ext[a]) {
        if (in.periodic[a]) s[a] -= ext[a]; else cand = 2 * a + 1;
      }
      if (cand >= 0) {
        outside[a] = true;
        const int p = boundaryPrecedence(in.params->faces[cand].kind);
        if (p > prec) { prec = p; face = cand; }
      }
    }
    if (face < 0) {
      f[i] = in.src[std::size_t(i) * N + g.index(s[0], s[1], s[2])];
      continue;
    }
    const FaceBoundary& fb = in.params->faces[face];
    if (fb.kind == BoundaryKind::Pressure) {
      // The ghost node x - c_i lies beyond the face; its in-domain neighbour along the face normal is
      // the source with the outside coordinates pulled back into the boundary layer.
      for (int a = 0; a < 3; ++a)
        if (outside[a]) s[a] = pos[a];
      const std::size_t m = g.index(s[0], s[1], s[2]);
      Real rhoM, uM[3];
      postMoments(in.src, N, m, rhoM, uM);
      f[i] = pressureExtrapolation(i, in.src[std::size_t(i) * N + m], fb.density, rhoM, uM[0], uM[1], uM[2]);
      continue;
    }
    if (!haveCell) { // post-collision density of the boundary cell itself
      postMoments(in.src, N, n, rhoC, uC);
      haveCell = true;
    }
    f[i] = bounceBack(i, in.src[std::size_t(d3q19::opp(i)) * N + n], rhoC, fb.velocity);
  }
}

//! Total weight of a cell's slots after renormalisation (sum B <= 1) and the factor applied to each B_s.
inline Real cellWeight(const PsmSlots& psm, std::size_t N, std::size_t n, Real& scale) {
  Real b = 0;
  for (int k = 0; k < psm.nOverlap[n]; ++k) b += psm.B[k * N + n];
  scale = b > 1 ? 1 / b : 1;
  return std::min(b, Real(1));
}

//! Minimum-image lever arm from the particle centre to the cell centre on periodic axes.
inline void leverArm(const SweepInput& in, const Real xc[3], const Real* X, Real r[3]) {
  for (int a = 0; a < 3; ++a) {
    r[a] = xc[a] - X[a];
    if (in.periodic[a]) {
      const Real L = in.grid->extent(a);
      r[a] -= L * std::nearbyint(r[a] / L);
    }
  }
}

//! Surface velocity v_p = V + W x r of particle pid at the cell centre xc, with the lever arm
//! r = xc - X (minimum image); both zero for a fixed solid (pid < 0).
inline void surfaceVelocity(const SweepInput& in, const Real xc[3], std::int32_t pid, Real r[3], Real v[3]) {
  r[0] = r[1] = r[2] = v[0] = v[1] = v[2] = 0;
  if (pid < 0) return;
  const ParticleSet& ps = *in.particles;
  leverArm(in, xc, &ps.pos[3 * pid], r);
  const Real* V = &ps.vel[3 * pid];
  const Real* W = &ps.angVel[3 * pid];
  v[0] = V[0] + W[1] * r[2] - W[2] * r[1];
  v[1] = V[1] + W[2] * r[0] - W[0] * r[2];
  v[2] = V[2] + W[0] * r[1] - W[1] * r[0];
}

//! Adds the force (Fx, Fy, Fz) of one slot to its particle's load (or the fixed solid's, pid < 0), and
//! the torque r x F (r = x_cell - X) if params.computeTorque.
inline void addSlotLoad(const SweepInput& in, std::int32_t pid, Real Fx, Real Fy, Real Fz, const Real r[3], Real* load) {
  Real* L = load + 6 * (pid >= 0 ? std::size_t(pid) : in.particles->size());
  L[0] += Fx;
  L[1] += Fy;
  L[2] += Fz;
  if (in.params->computeTorque && pid >= 0) { // T = (x_cell - X) x F
    L[3] += r[1] * Fz - r[2] * Fy;
    L[4] += r[2] * Fx - r[0] * Fz;
    L[5] += r[0] * Fy - r[1] * Fx;
  }
}

//! PSM part of collideCell() for solid operator Op: slot weights and surface velocities, the cell update
//! of psmCollision() (the formula the row kernel applies to kLanes cells at once) and the slots' loads.
//! rho, j: moments of f; u: the Guo velocity (j + F / 2) / rho.
template <SolidOperator Op>
inline void collidePsmCell(const SweepInput& in, int x, int y, int z, const Pops& f, Real rho, const Real j[3],
                           const Real u[3], Real* out, std::size_t stride, Real* load) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells(), n = g.index(x, y, z);
  const PsmSlots& psm = *in.psm;
  const Real* F = in.params->bodyForce;
  const int nOver = psm.nOverlap[n];
  Real scale = 1;
  const Real fluid = 1 - cellWeight(psm, N, n, scale);
  const Real xc[3] = {x + 0.5, y + 0.5, z + 0.5};
  SlotSums<Real> m;
  Real B[kMaxOverlap], v[kMaxOverlap][3], r[kMaxOverlap][3];
  for (int k = 0; k < nOver; ++k) {
    B[k] = psm.B[k * N + n] * scale;
    surfaceVelocity(in, xc, psm.pid[k * N + n], r[k], v[k]);
    m.add(B[k], v[k][0], v[k][1], v[k][2]);
  }
  Pops post;
  psmCollision<Op, true>(in.rel, f, rho, u[0], u[1], u[2], F[0], F[1], F[2], fluid, m, post);
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) out[i * stride] = post[i];
  // Force on the solid: minus the momentum the solid operator gives the fluid (walberla PSMSweep;
  // docs/design.md, "Lattice Boltzmann with partially saturated cells").
  for (int k = 0; k < nOver; ++k) {
    Real M[3];
    for (int a = 0; a < 3; ++a) M[a] = solidMomentum<Op>(rho, u[a], j[a], v[k][a], in.rel.omegaPlus);
    addSlotLoad(in, psm.pid[k * N + n], -(B[k] * M[0]), -(B[k] * M[1]), -(B[k] * M[2]), r[k], load);
  }
}

//! Collision of one cell (PSM or not) from its streamed populations f; writes the 19 results to
//! out[i * stride] and adds the momentum exchange of its slots to load.
inline void collideCell(const SweepInput& in, int x, int y, int z, const Pops& f, Real* out, std::size_t stride,
                        Real* load, SweepResult& res) {
  const SolverParams& prm = *in.params;
  Real rho, j[3];
  moments(f, rho, j[0], j[1], j[2]);
  const Real* F = prm.bodyForce;
  // Guo velocity with the full force: then (1 - B) Delta adds exactly (1 - B) F of momentum (walberla PSMSweep).
  const Real u[3] = {(j[0] + 0.5 * F[0]) / rho, (j[1] + 0.5 * F[1]) / rho, (j[2] + 0.5 * F[2]) / rho};
  if (!(rho - rho == 0)) ++res.nonFinite;
  res.maxU2 = std::max(res.maxU2, u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  if (in.psm->nOverlap[in.grid->index(x, y, z)] == 0) {
    Pops delta;
    collisionIncrement(in.rel, f, rho, u[0], u[1], u[2], F[0], F[1], F[2], delta);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) out[i * stride] = f[i] + delta[i];
    return;
  }
  switch (prm.solidOperator) {
  case SolidOperator::NobleTorczynski:
    collidePsmCell<SolidOperator::NobleTorczynski>(in, x, y, z, f, rho, j, u, out, stride, load);
    break;
  case SolidOperator::Superposition:
    collidePsmCell<SolidOperator::Superposition>(in, x, y, z, f, rho, j, u, out, stride, load);
    break;
  case SolidOperator::SolidEquilibrium:
    collidePsmCell<SolidOperator::SolidEquilibrium>(in, x, y, z, f, rho, j, u, out, stride, load);
    break;
  }
}

//! Pull of cell x of a row whose y and z neighbours all exist (rowSrc[i] is the source row of direction i
//! shifted by -c_ix, as in the row kernels), so that only an x face can be crossed: periodic x wraps, a wall
//! or velocity face is the (moving) bounce-back of gatherCell(). Returns false, with f unset, for pressure
//! faces on x: the caller takes gatherCell().
inline bool gatherRowEdgeCell(const SweepInput& in, int x, int y, int z, const Real* const* rowSrc, Pops& f) {
  const Grid& g = *in.grid;
  const int nx = g.nx;
  const bool periodic = in.periodic[0];
  const FaceBoundary& lo = in.params->faces[0];
  const FaceBoundary& hi = in.params->faces[1];
  if (!periodic && (lo.kind == BoundaryKind::Pressure || hi.kind == BoundaryKind::Pressure)) return false;
  const std::size_t N = g.cells(), n = g.index(x, y, z);
  bool haveCell = false;
  Real rhoC = 1, uC[3];
  for (int i = 0; i < Q; ++i) {
    const int xs = x - c[i][0];
    if (xs >= 0 && xs < nx) {
      f[i] = rowSrc[i][x];
    } else if (periodic) {
      f[i] = rowSrc[i][x + (xs < 0 ? nx : -nx)];
    } else {
      const FaceBoundary& fb = xs < 0 ? lo : hi;
      const Real fOpp = in.src[std::size_t(d3q19::opp(i)) * N + n];
      if (fb.velocity[0] == 0 && fb.velocity[1] == 0 && fb.velocity[2] == 0) {
        f[i] = fOpp; // bounceBack() at rest adds 2 w_i rho c_i.0 / cs^2 = 0
        continue;
      }
      if (!haveCell) { // post-collision density of the boundary cell itself, as in gatherCell()
        postMoments(in.src, N, n, rhoC, uC);
        haveCell = true;
      }
      f[i] = bounceBack(i, fOpp, rhoC, fb.velocity);
    }
  }
  return true;
}

//! Full update of one cell with the boundary-aware gather.
inline void updateCell(const SweepInput& in, int x, int y, int z, Real* out, std::size_t stride, Real* load,
                       SweepResult& res) {
  Pops f;
  gatherCell(in, x, y, z, f);
  collideCell(in, x, y, z, f, out, stride, load, res);
}

} // namespace lbm::detail
