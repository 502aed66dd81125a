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

#if defined(__AVX512F__)
inline constexpr int kLanes = 8; //!< cells per SIMD group: the host's full vector width (AVX-512: 8 doubles, 32 registers)
#else
inline constexpr int kLanes = 4; //!< cells per SIMD group: AVX2 (4 doubles), or SSE2 register pairs
#endif

//! kLanes doubles as one SIMD value (GCC/Clang vector extension): the cell formulas of Equilibrium.hpp
//! and Collision.hpp are templates, so the vector path runs exactly the scalar arithmetic on kLanes cells.
typedef Real RealV __attribute__((vector_size(kLanes * sizeof(Real))));

inline RealV loadV(const Real* p) {
  RealV v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void storeV(Real* p, RealV v) { std::memcpy(p, &v, sizeof v); }

typedef long long MaskV __attribute__((vector_size(kLanes * sizeof(long long)))); //!< lane mask (-1 true)

//! The sweep's reductions (largest |u|^2, count of non-finite densities) kept per lane inside a row kernel
//! and reduced once at its end, so the groups need no lane-by-lane extraction.
struct LaneReductions {
  RealV maxU2;
  MaskV bad;
  explicit LaneReductions(Real start) {
    for (int l = 0; l < kLanes; ++l) maxU2[l] = start;
    bad = bad ^ bad;
  }
  //! Adds one group: lanes below `first` were counted by the previous (overlapped) group.
  void add(RealV uu, RealV rho, int first) {
    maxU2 = maxU2 > uu ? maxU2 : uu;
    MaskV isNew;
    for (int l = 0; l < kLanes; ++l) isNew[l] = l >= first ? -1 : 0;
    bad -= ((rho - rho) != 0) & isNew; // rho - rho is NaN for a NaN or infinite density
  }
  void reduceInto(Real& maxOut, std::size_t& badOut) const {
    for (int l = 0; l < kLanes; ++l) {
      maxOut = std::max(maxOut, maxU2[l]);
      badOut += std::size_t(bad[l]);
    }
  }
};

//! Calls body(x, first) for SIMD groups [x, x + kLanes) covering [x0, x1): consecutive groups, then, if
//! cells are left, one group ending at x1 that overlaps the previous one (it recomputes those cells from
//! the same inputs, so they get the same values); lanes below `first` of a group were done before.
//! Returns false and does nothing when the range is shorter than kLanes (the caller's scalar loop).
template <class Body> inline bool forEachGroup(int x0, int x1, Body&& body) {
  if (x1 - x0 < kLanes) return false;
  int x = x0;
  for (; x + kLanes <= x1; x += kLanes) body(x, 0);
  if (x < x1) body(x1 - kLanes, kLanes - (x1 - x));
  return true;
}

//! Velocity u = (j + F / 2) / rho of the Guo scheme (Guo et al. 2002, Eq. 21), F compiled out if !Forced.
template <bool Forced, class T> inline T guoVelocity(T j, Real F, T inverseRho) {
  if constexpr (Forced) return (j + 0.5 * F) * inverseRho;
  else return j * inverseRho;
}

//! Pure-fluid update of the cells x0 <= x < x1 of a row whose neighbours all exist: kLanes cells per
//! group with all 19 populations in registers. Forced = false: no body force (its terms compiled out).
template <bool Forced>
inline void fluidRow(const Relaxation& rel, const Real* F, const Real* const* rowSrc, Real* __restrict buf, int nx,
                     int x0, int x1, SweepResult& res) {
  const Real* src[Q];
  for (int i = 0; i < Q; ++i) src[i] = rowSrc[i];
  const Real Fx = F[0], Fy = F[1], Fz = F[2];
  Real maxU2 = res.maxU2;
  std::size_t bad = 0;
  LaneReductions lanes(maxU2);
  const bool vectorised = forEachGroup(x0, x1, [&](int x, int first) {
    std::array<RealV, Q> f, delta;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) f[i] = loadV(src[i] + x);
    RealV rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const RealV inv = 1.0 / rho;
    const RealV ux = guoVelocity<Forced>(jx, Fx, inv), uy = guoVelocity<Forced>(jy, Fy, inv),
                uz = guoVelocity<Forced>(jz, Fz, inv);
    collisionIncrement<Forced>(rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) storeV(buf + std::size_t(i) * nx + x, f[i] + delta[i]);
    lanes.add(ux * ux + uy * uy + uz * uz, rho, first);
  });
  lanes.reduceInto(maxU2, bad);
  if (!vectorised)
    for (int x = x0; x < x1; ++x) {
      Pops f, delta;
      for (int i = 0; i < Q; ++i) f[i] = src[i][x];
      Real rho, jx, jy, jz;
      moments(f, rho, jx, jy, jz);
      const Real inv = 1 / rho;
      const Real ux = guoVelocity<Forced>(jx, Fx, inv), uy = guoVelocity<Forced>(jy, Fy, inv),
                 uz = guoVelocity<Forced>(jz, Fz, inv);
      collisionIncrement<Forced>(rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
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
  // fields: 4 fluid fraction 1 - B; slot k: 5 + 10 k + {0 B, 1-3 v_p, 4-6 r, 7-9 B sum_i Omega^s_i c_i}
};

//! PSM update of the cells x0 <= x < x1 of an interior row that holds PSM cells, kLanes at a time like
//! fluidRow(): every cell is computed as f + (1 - B) Delta + sum_k B_k Omega^s_k, the solid operator only for
//! as many slots as the group's cells use (none in a group of fluid cells: the plain collision). Scalar
//! pre-pass: slot weights and surface velocities (CellKernels.hpp); scalar post-pass: forces and torques
//! of the particles. Rows shorter than kLanes go through collideCell().
template <bool Forced>
inline void psmRow(const SweepInput& in, int y, int z, const Real* const* rowSrc, Real* __restrict buf,
                   PsmRowScratch& sc, int x0, int x1, Real* load, SweepResult& res) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells(), base = g.rowIndex(y, z);
  const PsmSlots& psm = *in.psm;
  const SolverParams& prm = *in.params;
  const int nx = g.nx;
  if (x1 - x0 < kLanes) {
    for (int x = x0; x < x1; ++x) {
      Pops f;
      for (int i = 0; i < Q; ++i) f[i] = rowSrc[i][x];
      collideCell(in, x, y, z, f, buf + x, std::size_t(nx), load, res);
    }
    return;
  }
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
  const std::uint8_t* over = psm.nOverlap.data() + base;
  // Pre-pass: slot weights (renormalised), surface velocity v_p = V + W x r at the cell centre.
  for (int x = x0; x < x1; ++x) {
    const std::size_t n = base + x;
    const int nOver = over[x];
    Real scale = 1;
    const Real Bsum = nOver ? cellWeight(psm, N, n, scale) : 0;
    fl[x] = 1 - Bsum;
    const Real xc[3] = {x + 0.5, y + 0.5, z + 0.5};
    for (int k = 0; k < kMaxOverlap; ++k) {
      Real v[3] = {0, 0, 0}, r[3] = {0, 0, 0}, b = 0;
      if (k < nOver) {
        b = psm.B[k * N + n] * scale;
        surfaceVelocity(in, xc, psm.pid[k * N + n], r, v);
      }
      B[k][x] = b;
      for (int a = 0; a < 3; ++a) {
        V[k][a][x] = v[a];
        R[k][a][x] = r[a];
        M[k][a][x] = 0;
      }
    }
  }
  // Main loop, kLanes cells per group: f + (1 - B) Delta + sum_k B_k Omega^s_k, momentum exchange per slot.
  const Real Fx = prm.bodyForce[0], Fy = prm.bodyForce[1], Fz = prm.bodyForce[2];
  const SolidOperator op = prm.solidOperator;
  Real maxU2 = res.maxU2;
  std::size_t bad = 0;
  LaneReductions lanes(maxU2);
  forEachGroup(x0, x1, [&](int x, int first) {
    int slots = 0; // most slots a cell of this group uses
    for (int l = 0; l < kLanes; ++l) slots = std::max(slots, std::min(int(over[x + l]), kMaxOverlap));
    std::array<RealV, Q> f, delta;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) f[i] = loadV(rowSrc[i] + x);
    RealV rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const RealV inv = 1.0 / rho;
    const RealV ux = guoVelocity<Forced>(jx, Fx, inv), uy = guoVelocity<Forced>(jy, Fy, inv),
                uz = guoVelocity<Forced>(jz, Fz, inv);
    collisionIncrement<Forced>(in.rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
    if (slots == 0) { // fluid cells only: 1 - B = 1
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) delta[i] = f[i] + delta[i];
    } else {
      std::array<RealV, Q> feqU, omS;
      const RealV fluid = loadV(fl + x);
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) delta[i] = f[i] + fluid * delta[i]; // delta now holds the result
      equilibria(rho, ux, uy, uz, feqU);
      for (int k = 0; k < slots; ++k) {
        const RealV b = loadV(B[k] + x);
        solidOperator(op, f, feqU, rho, loadV(V[k][0] + x), loadV(V[k][1] + x), loadV(V[k][2] + x),
                      in.rel.omegaPlus, omS);
        RealV mx, my, mz;
        momentumOfIncrement(omS, mx, my, mz);
#pragma GCC unroll 19
        for (int i = 0; i < Q; ++i) delta[i] += b * omS[i];
        storeV(M[k][0] + x, b * mx);
        storeV(M[k][1] + x, b * my);
        storeV(M[k][2] + x, b * mz);
      }
    }
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) storeV(buf + std::size_t(i) * nx + x, delta[i]);
    lanes.add(ux * ux + uy * uy + uz * uz, rho, first);
  });
  lanes.reduceInto(maxU2, bad);
  res.maxU2 = maxU2;
  res.nonFinite += bad;
  // Post-pass: force F = -sum B Omega^s c on each slot's particle, torque r x F.
  for (int x = x0; x < x1; ++x) {
    const std::size_t n = base + x;
    for (int k = 0; k < over[x] && k < kMaxOverlap; ++k) {
      const Real r[3] = {R[k][0][x], R[k][1][x], R[k][2][x]};
      addSlotLoad(in, psm.pid[k * N + n], -M[k][0][x], -M[k][1][x], -M[k][2][x], r, load);
    }
  }
}

} // namespace lbm::detail
