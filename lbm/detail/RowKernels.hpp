// SPDX-License-Identifier: MIT
/*! \file RowKernels.hpp
    \brief Vectorised row kernels of the sweep for rows whose neighbours all exist: fluidRow() (pure
    fluid) and psmRow() (rows holding PSM cells), four cells per iteration with all 19 populations in
    SIMD registers. */
#pragma once

#include <array>
#include <cstring>

#include "lbm/detail/CellKernels.hpp"

namespace lbm::detail {

//! Four doubles as one SIMD value (GCC/Clang vector extension): the cell formulas of Equilibrium.hpp
//! and Collision.hpp are templates, so the vector path runs exactly the scalar arithmetic on 4 cells.
typedef Real Real4 __attribute__((vector_size(4 * sizeof(Real))));

inline Real4 load4(const Real* p) {
  Real4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store4(Real* p, Real4 v) { std::memcpy(p, &v, sizeof v); }

//! Pure-fluid update of the cells x0 <= x < x1 of a row whose neighbours all exist: four cells per
//! iteration with all 19 populations in registers, a scalar tail.
inline void fluidRow(const Relaxation& rel, const Real* F, const Real* const* rowSrc, Real* __restrict buf, int nx,
                     int x0, int x1, SweepResult& res) {
  const Real* src[Q];
  for (int i = 0; i < Q; ++i) src[i] = rowSrc[i];
  const Real Fx = F[0], Fy = F[1], Fz = F[2];
  Real maxU2 = res.maxU2;
  std::size_t bad = 0;
  int x = x0;
  for (; x + 4 <= x1; x += 4) {
    std::array<Real4, Q> f, delta;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) f[i] = load4(src[i] + x);
    Real4 rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const Real4 inv = 1.0 / rho;
    const Real4 ux = (jx + 0.5 * Fx) * inv, uy = (jy + 0.5 * Fy) * inv, uz = (jz + 0.5 * Fz) * inv;
    collisionIncrement(rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) store4(buf + std::size_t(i) * nx + x, f[i] + delta[i]);
    const Real4 uu = ux * ux + uy * uy + uz * uz, fin = rho - rho;
    for (int l = 0; l < 4; ++l) {
      maxU2 = std::max(maxU2, uu[l]);
      bad += fin[l] == 0 ? 0 : 1;
    }
  }
  for (; x < x1; ++x) {
    Pops f, delta;
    for (int i = 0; i < Q; ++i) f[i] = src[i][x];
    Real rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const Real ux = (jx + 0.5 * Fx) / rho, uy = (jy + 0.5 * Fy) / rho, uz = (jz + 0.5 * Fz) / rho;
    collisionIncrement(rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
    for (int i = 0; i < Q; ++i) buf[std::size_t(i) * nx + x] = f[i] + delta[i];
    maxU2 = std::max(maxU2, ux * ux + uy * uy + uz * uz);
    bad += (rho - rho == 0) ? 0 : 1;
  }
  res.maxU2 = maxU2;
  res.nonFinite += bad;
}

//! Row scratch of psmRow(): per cell of the row the fluid fraction 1 - B and, per slot k, the weight,
//! the particle surface velocity, the lever arm and the momentum exchange (25 nx values; 0-3 unused).
struct PsmRowScratch {
  AlignedVector<Real> data;
  int nx = 0;
  void resize(int n) {
    nx = n;
    data.assign(std::size_t(25) * n, 0.0);
  }
  Real* at(int field) { return data.data() + std::size_t(field) * nx; }
  // fields: 4 fluid fraction 1 - B; slot k: 5 + 10 k + {0 B, 1-3 v_p, 4-6 r, 7-9 momentum}
};

//! PSM update of the cells x0 <= x < x1 of an interior row that holds PSM cells, four cells at a time like
//! fluidRow(): every cell is computed as f + (1 - B) Delta + sum_k B_k Omega^s_k, with B = 0 and no slots in
//! its fluid cells (the plain collision). Scalar pre-pass: slot weights and surface velocities; scalar
//! post-pass: forces and torques of the particles; the (x1 - x0) % 4 tail cells go through collideCell().
inline void psmRow(const SweepInput& in, int y, int z, const Real* const* rowSrc, Real* __restrict buf,
                   PsmRowScratch& sc, int x0, int x1, Real* load, SweepResult& res) {
  using d3q19::w;
  const Grid& g = *in.grid;
  const std::size_t N = g.cells(), base = g.rowIndex(y, z), np = in.particles->size();
  const PsmSlots& psm = *in.psm;
  const ParticleSet& ps = *in.particles;
  const SolverParams& prm = *in.params;
  const int nx = g.nx;
  Real* __restrict fl = sc.at(4);
  Real* __restrict B[kMaxOverlap];
  Real* __restrict V[kMaxOverlap][3];
  Real* __restrict R[kMaxOverlap][3];
  Real* __restrict M[kMaxOverlap][3];
  for (int k = 0; k < kMaxOverlap; ++k) {
    B[k] = sc.at(5 + 10 * k);
    for (int a = 0; a < 3; ++a) {
      V[k][a] = sc.at(6 + 10 * k + a);
      R[k][a] = sc.at(9 + 10 * k + a);
      M[k][a] = sc.at(12 + 10 * k + a);
    }
  }
  const int xv = x0 + (x1 - x0) / 4 * 4; // [x0, xv) vectorised, [xv, x1) scalar tail
  // Pre-pass: slot weights (renormalised), surface velocity v_p = V + W x r at the cell centre.
  int slots = 0; // most slots any cell of [x0, xv) uses: the main loop skips the unused ones
  for (int x = x0; x < xv; ++x) {
    const std::size_t n = base + x;
    const int nOver = psm.nOverlap[n];
    slots = std::max(slots, std::min(nOver, kMaxOverlap));
    Real scale = 1;
    const Real Bsum = nOver ? cellWeight(psm, N, n, scale) : 0;
    fl[x] = 1 - Bsum;
    const Real xc[3] = {x + 0.5, y + 0.5, z + 0.5};
    for (int k = 0; k < kMaxOverlap; ++k) {
      Real v[3] = {0, 0, 0}, r[3] = {0, 0, 0}, b = 0;
      if (k < nOver) {
        b = psm.B[k * N + n] * scale;
        const std::int32_t pid = psm.pid[k * N + n];
        if (pid >= 0) {
          leverArm(in, xc, &ps.pos[3 * pid], r);
          const Real* Vp = &ps.vel[3 * pid];
          const Real* W = &ps.angVel[3 * pid];
          v[0] = Vp[0] + W[1] * r[2] - W[2] * r[1];
          v[1] = Vp[1] + W[2] * r[0] - W[0] * r[2];
          v[2] = Vp[2] + W[0] * r[1] - W[1] * r[0];
        }
      }
      B[k][x] = b;
      for (int a = 0; a < 3; ++a) {
        V[k][a][x] = v[a];
        R[k][a][x] = r[a];
        M[k][a][x] = 0;
      }
    }
  }
  // Main loop, four cells per iteration: f + (1 - B) Delta + sum_k B_k Omega^s_k, momentum exchange per slot.
  const Real Fx = prm.bodyForce[0], Fy = prm.bodyForce[1], Fz = prm.bodyForce[2];
  const SolidOperator op = prm.solidOperator;
  Real maxU2 = res.maxU2;
  std::size_t bad = 0;
  for (int x = x0; x < xv; x += 4) {
    std::array<Real4, Q> f, delta, feqU, omS;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) f[i] = load4(rowSrc[i] + x);
    Real4 rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const Real4 inv = 1.0 / rho;
    const Real4 ux = (jx + 0.5 * Fx) * inv, uy = (jy + 0.5 * Fy) * inv, uz = (jz + 0.5 * Fz) * inv;
    collisionIncrement(in.rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
    const Real4 fluid = load4(fl + x);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) delta[i] = f[i] + fluid * delta[i]; // delta now holds the result
    equilibria(rho, ux, uy, uz, feqU);
    for (int k = 0; k < slots; ++k) {
      const Real4 b = load4(B[k] + x);
      solidOperator(op, f, feqU, rho, load4(V[k][0] + x), load4(V[k][1] + x), load4(V[k][2] + x), in.rel.omegaPlus,
                    omS);
      Real4 mx = b - b, my = mx, mz = mx;
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) {
        delta[i] += b * omS[i];
        if (c[i][0]) mx += c[i][0] > 0 ? omS[i] : -omS[i];
        if (c[i][1]) my += c[i][1] > 0 ? omS[i] : -omS[i];
        if (c[i][2]) mz += c[i][2] > 0 ? omS[i] : -omS[i];
      }
      store4(M[k][0] + x, b * mx);
      store4(M[k][1] + x, b * my);
      store4(M[k][2] + x, b * mz);
    }
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) store4(buf + std::size_t(i) * nx + x, delta[i]);
    const Real4 uu = ux * ux + uy * uy + uz * uz, fin = rho - rho;
    for (int l = 0; l < 4; ++l) {
      maxU2 = std::max(maxU2, uu[l]);
      bad += fin[l] == 0 ? 0 : 1;
    }
  }
  res.maxU2 = maxU2;
  res.nonFinite += bad;
  // Post-pass: force F = -sum B Omega^s c on each slot's particle, torque r x F.
  for (int x = x0; x < xv; ++x) {
    const std::size_t n = base + x;
    const int nOver = psm.nOverlap[n];
    for (int k = 0; k < nOver && k < kMaxOverlap; ++k) {
      const std::int32_t pid = psm.pid[k * N + n];
      const Real Fpx = -M[k][0][x], Fpy = -M[k][1][x], Fpz = -M[k][2][x];
      Real* L = load + 6 * (pid >= 0 ? std::size_t(pid) : np);
      L[0] += Fpx;
      L[1] += Fpy;
      L[2] += Fpz;
      if (prm.computeTorque && pid >= 0) {
        const Real rx = R[k][0][x], ry = R[k][1][x], rz = R[k][2][x];
        L[3] += ry * Fpz - rz * Fpy;
        L[4] += rz * Fpx - rx * Fpz;
        L[5] += rx * Fpy - ry * Fpx;
      }
    }
  }
  for (int x = xv; x < x1; ++x) { // scalar tail
    Pops f;
    for (int i = 0; i < Q; ++i) f[i] = rowSrc[i][x];
    collideCell(in, x, y, z, f, buf + x, std::size_t(nx), load, res);
  }
}


} // namespace lbm::detail
