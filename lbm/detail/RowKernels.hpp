// SPDX-License-Identifier: MIT
/*! \file RowKernels.hpp
    \brief Vectorised row kernels of the sweep for rows whose neighbours all exist: fluidRow() (pure
    fluid) and psmRow() (rows holding PSM cells), kLanes cells per iteration with all 19 populations in
    SIMD registers. */
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || defined(__AVX__)
#include <immintrin.h>
#endif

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

#if defined(__AVX512F__)
inline constexpr bool kDirectStores = true; //!< row kernels may stream their results straight to the destination
#else
inline constexpr bool kDirectStores = false; //!< (AVX2: a 64 B line would take two 32 B streaming stores, groups apart)
#endif

//! Stores one group's result of a direction: Direct = a streaming store of a whole 64 B line straight into
//! the destination population array (p 64 B aligned; no read for ownership, no row buffer), else a
//! plain store into the L1 row buffer that the sweep copies out with streaming stores after the row.
template <bool Direct> inline void putV(Real* p, RealV v) {
#if defined(__AVX512F__)
  if constexpr (Direct) {
    _mm512_stream_pd(p, reinterpret_cast<__m512d>(v));
    return;
  }
#endif
  storeV(p, v);
}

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

inline constexpr int kPrefetchAhead = 32; //!< doubles ahead of the group that loadGroup() prefetches (4 lines of 64 B)

//! Pulls the 19 populations of the group [x, x + kLanes) of a row (rowSrc as in fluidRow()). wrapX: x is
//! periodic and the kernel covers the whole row, so cell 0 takes its directions with c_ix = +1 from the
//! end of the source row (rowSrc[i][nx]) and cell nx - 1 those with c_ix = -1 from its start
//! (rowSrc[i][-1]), as gatherRowEdgeCell() does; the plain loads there read the neighbouring rows' cells
//! (inside the population array), which the lane inserts replace.
inline void loadGroup(const Real* const* rowSrc, int x, int nx, bool wrapX, std::array<RealV, Q>& f) {
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) f[i] = loadV(rowSrc[i] + x);
  // Software prefetch 4 lines ahead in each of the 19 source streams: the hardware prefetchers do not
  // keep 19 load and 19 store streams ahead (measured, 1 thread: PSM bed -15 %, fluid box -9 % time per cell).
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) __builtin_prefetch(rowSrc[i] + x + kPrefetchAhead);
  if (wrapX) {
    if (x == 0)
      for (int i = 1; i < Q; ++i)
        if (c[i][0] > 0) f[i][0] = rowSrc[i][nx];
    if (x + kLanes == nx)
      for (int i = 1; i < Q; ++i)
        if (c[i][0] < 0) f[i][kLanes - 1] = rowSrc[i][-1];
  }
}

//! Pure-fluid update of the cells x0 <= x < x1 of a row whose neighbours all exist: kLanes cells per
//! group with all 19 populations in registers. Forced = false: no body force (its terms compiled out).
template <bool Forced, bool Direct>
inline void fluidRow(const Relaxation& rel, const Real* F, const Real* const* rowSrc, Real* __restrict out,
                     std::size_t stride, int nx, int x0, int x1, bool wrapX, SweepResult& res) {
  const Real* src[Q];
  for (int i = 0; i < Q; ++i) src[i] = rowSrc[i];
  const Real Fx = F[0], Fy = F[1], Fz = F[2];
  Real maxU2 = res.maxU2;
  std::size_t bad = 0;
  LaneReductions lanes(maxU2);
  const bool vectorised = forEachGroup(x0, x1, [&](int x, int first) {
    std::array<RealV, Q> f, delta;
    loadGroup(src, x, nx, wrapX, f);
    RealV rho, jx, jy, jz;
    moments(f, rho, jx, jy, jz);
    const RealV inv = 1.0 / rho;
    const RealV ux = guoVelocity<Forced>(jx, Fx, inv), uy = guoVelocity<Forced>(jy, Fy, inv),
                uz = guoVelocity<Forced>(jz, Fz, inv);
    collisionIncrement<Forced>(rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) putV<Direct>(out + i * stride + x, f[i] + delta[i]);
    lanes.add(ux * ux + uy * uy + uz * uz, rho, first);
  });
  lanes.reduceInto(maxU2, bad);
  if (!vectorised) // rows shorter than kLanes (never with wrapX)
    for (int x = x0; x < x1; ++x) {
      Pops f, delta;
      for (int i = 0; i < Q; ++i) f[i] = src[i][x];
      Real rho, jx, jy, jz;
      moments(f, rho, jx, jy, jz);
      const Real inv = 1 / rho;
      const Real ux = guoVelocity<Forced>(jx, Fx, inv), uy = guoVelocity<Forced>(jy, Fy, inv),
                 uz = guoVelocity<Forced>(jz, Fz, inv);
      collisionIncrement<Forced>(rel, f, rho, ux, uy, uz, Fx, Fy, Fz, delta);
      for (int i = 0; i < Q; ++i) out[i * stride + x] = f[i] + delta[i];
      maxU2 = std::max(maxU2, ux * ux + uy * uy + uz * uz);
      bad += (rho - rho == 0) ? 0 : 1;
    }
  res.maxU2 = maxU2;
  res.nonFinite += bad;
}

typedef std::int32_t IndexV __attribute__((vector_size(kLanes * sizeof(std::int32_t)))); //!< particle ids of a group
typedef std::uint8_t CountV __attribute__((vector_size(kLanes)));                        //!< slot counts of a group

//! Bit l set where lane l of m is set.
inline unsigned laneBits(MaskV m) {
#if defined(__AVX512F__)
  return _mm512_cmpneq_epi64_mask(reinterpret_cast<__m512i>(m), _mm512_setzero_si512());
#elif defined(__AVX__)
  return unsigned(_mm256_movemask_pd(reinterpret_cast<__m256d>(m)));
#else
  unsigned bits = 0;
  for (int l = 0; l < kLanes; ++l) bits |= m[l] ? 1u << l : 0u;
  return bits;
#endif
}

//! surfaceVelocity() of the kLanes cells (x + l + 1/2, yc, zc) of a group for the particles pid[l] (lanes
//! where `particle` is false: empty slot or fixed solid, v = r = 0). Neighbouring cells mostly share their
//! particle (measured on lbm-bench's bed, 8 lanes: 1 particle in 45 % of the groups' slots, 2 in 46 %, 3 in
//! 9 %), so each particle's centre, velocity and spin are broadcast into the lanes that hold it, once
//! per particle of the group (cheaper here than a hardware gather per component). The minimum image of
//! leverArm() changes r only where |r| > L/2 (elsewhere r - L nearbyint(r / L) = r exactly), so it runs
//! only if a lane needs it.
inline void groupSurfaceVelocity(const SweepInput& in, int x, Real yc, Real zc, const std::int32_t* pid,
                                 MaskV particle, RealV r[3], RealV v[3]) {
  const ParticleSet& ps = *in.particles;
  const RealV zero = RealV{} * 0;
  RealV X[3] = {zero, zero, zero}, V[3] = {zero, zero, zero}, W[3] = {zero, zero, zero};
  IndexV ids;
  std::memcpy(&ids, pid, sizeof ids);
  const MaskV idsWide = __builtin_convertvector(ids, MaskV);
  for (unsigned todo = laneBits(particle); todo;) {
    const std::int32_t p = pid[__builtin_ctz(todo)];
    const MaskV same = (idsWide == p) & particle;
    const Real* Xp = &ps.pos[3 * std::size_t(p)];
    const Real* Vp = &ps.vel[3 * std::size_t(p)];
    const Real* Wp = &ps.angVel[3 * std::size_t(p)];
    for (int a = 0; a < 3; ++a) {
      X[a] = same ? zero + Xp[a] : X[a];
      V[a] = same ? zero + Vp[a] : V[a];
      W[a] = same ? zero + Wp[a] : W[a];
    }
    todo &= ~laneBits(same);
  }
  RealV xc[3] = {zero + (x + 0.5), zero + yc, zero + zc};
  for (int l = 0; l < kLanes; ++l) xc[0][l] += l;
  for (int a = 0; a < 3; ++a) {
    r[a] = xc[a] - X[a];
    if (in.periodic[a]) {
      const Real L = in.grid->extent(a);
      const MaskV far = ((r[a] < 0 ? -r[a] : r[a]) > 0.5 * L) & particle;
      if (laneBits(far))
        for (int l = 0; l < kLanes; ++l)
          if (far[l]) r[a][l] -= L * std::nearbyint(r[a][l] / L);
    }
    r[a] = particle ? r[a] : zero;
  }
  v[0] = V[0] + W[1] * r[2] - W[2] * r[1];
  v[1] = V[1] + W[2] * r[0] - W[0] * r[2];
  v[2] = V[2] + W[0] * r[1] - W[1] * r[0];
}

//! Row scratch of psmRow(): per cell of the row and slot k, the force on the slot's particle (3 values)
//! and its torque (3), for the scatter after the row (12 nx values).
struct PsmRowScratch {
  AlignedVector<Real> data;
  int nx = 0;
  void resize(int n) {
    nx = n;
    data.assign(std::size_t(6 * kMaxOverlap) * n, 0.0);
  }
  Real* at(int slot, int component) { return data.data() + std::size_t(6 * slot + component) * nx; }
};

//! Sum of the loads (force 3, torque 3) of a run of consecutive cells whose slot holds the same particle
//! (neighbouring cells mostly do), added to the particle once per run.
struct LoadRun {
  std::int32_t pid = -2; //!< -2: empty; -1: the fixed solids
  Real sum[6] = {0, 0, 0, 0, 0, 0};
  //! Adds cell x's load (scratch `out`, 3 or 6 components) for particle p, flushing the previous run if p differs.
  template <bool Torque> void add(const SweepInput& in, std::int32_t p, Real* const* out, int x, Real* load) {
    if (p != pid) {
      flush(in, load);
      pid = p;
    }
    for (int a = 0; a < (Torque ? 6 : 3); ++a) sum[a] += out[a][x];
  }
  void flush(const SweepInput& in, Real* load) {
    if (pid == -2) return;
    Real* L = load + 6 * (pid >= 0 ? std::size_t(pid) : in.particles->size());
    for (int a = 0; a < 3; ++a) L[a] += sum[a];
    if (in.params->computeTorque && pid >= 0)
      for (int a = 3; a < 6; ++a) L[a] += sum[a];
    for (Real& s : sum) s = 0;
    pid = -2;
  }
};

//! Adds the loads stored by psmRow() for the cells x0 <= x < x1 of a row to their particles, one addition
//! per run of cells holding the same particle in a slot (kMaxOverlap = 2 slots, each its own run).
template <bool Torque>
inline void scatterRowLoads(const SweepInput& in, std::size_t base, int x0, int x1, Real* const (*out)[6], Real* load) {
  static_assert(kMaxOverlap == 2, "scatterRowLoads: one run per slot");
  const std::size_t N = in.grid->cells();
  const PsmSlots& psm = *in.psm;
  const std::uint8_t* over = psm.nOverlap.data() + base;
  const std::int32_t* pid0 = psm.pid.data() + base;
  const std::int32_t* pid1 = psm.pid.data() + N + base;
  LoadRun run0, run1;
  for (int x = x0; x < x1; ++x) {
    const int nOver = over[x];
    if (nOver > 0) run0.add<Torque>(in, pid0[x], out[0], x, load);
    if (nOver > 1) run1.add<Torque>(in, pid1[x], out[1], x, load);
  }
  run0.flush(in, load);
  run1.flush(in, load);
}

//! PSM update of the cells x0 <= x < x1 of an interior row that holds PSM cells, kLanes at a time like
//! fluidRow(): the cell formula of collidePsmCell() (psmCollision(), solidMomentum()) on kLanes cells, the slot
//! weights, particle ids and surface velocities loaded and gathered per lane (masked where a cell has fewer
//! slots; a group of fluid cells takes the plain collision). Forces and torques are stored per cell and slot
//! and added to the particles after the row, once per run of cells of the same particle. Rows shorter than
//! kLanes go through collideCell().
template <bool Forced, SolidOperator Op, bool Direct>
inline void psmRow(const SweepInput& in, int y, int z, const Real* const* rowSrc, Real* __restrict dst,
                   std::size_t stride, PsmRowScratch& sc, int x0, int x1, bool wrapX, Real* load, SweepResult& res) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells(), base = g.rowIndex(y, z);
  const PsmSlots& psm = *in.psm;
  const SolverParams& prm = *in.params;
  const int nx = g.nx;
  if (x1 - x0 < kLanes) { // (never with wrapX)
    for (int x = x0; x < x1; ++x) {
      Pops f;
      for (int i = 0; i < Q; ++i) f[i] = rowSrc[i][x];
      collideCell(in, x, y, z, f, dst + x, stride, load, res);
    }
    return;
  }
  Real* out[kMaxOverlap][6];
  for (int k = 0; k < kMaxOverlap; ++k)
    for (int a = 0; a < 6; ++a) out[k][a] = sc.at(k, a);
  const std::uint8_t* over = psm.nOverlap.data() + base;
  const bool torque = prm.computeTorque;
  const Real Fx = prm.bodyForce[0], Fy = prm.bodyForce[1], Fz = prm.bodyForce[2];
  const Real yc = y + 0.5, zc = z + 0.5;
  Real maxU2 = res.maxU2;
  std::size_t bad = 0;
  LaneReductions lanes(maxU2);
  forEachGroup(x0, x1, [&](int x, int first) {
    CountV count;
    std::memcpy(&count, over + x, sizeof count);
    for (int k = 0; k < kMaxOverlap; ++k) { // the slot streams too (measured: -7 % time per cell)
      __builtin_prefetch(psm.B.data() + k * N + base + x + kPrefetchAhead);
      __builtin_prefetch(psm.pid.data() + k * N + base + x + kPrefetchAhead);
    }
    int slots = 0; // most slots a cell of this group uses
    for (int l = 0; l < kLanes; ++l) slots = std::max(slots, std::min(int(count[l]), kMaxOverlap));
    std::array<RealV, Q> f;
    loadGroup(rowSrc, x, nx, wrapX, f);
    RealV rho, j[3];
    moments(f, rho, j[0], j[1], j[2]);
    const RealV inv = 1.0 / rho;
    const RealV u[3] = {guoVelocity<Forced>(j[0], Fx, inv), guoVelocity<Forced>(j[1], Fy, inv),
                        guoVelocity<Forced>(j[2], Fz, inv)};
    lanes.add(u[0] * u[0] + u[1] * u[1] + u[2] * u[2], rho, first);
    if (slots == 0) { // fluid cells only
      std::array<RealV, Q> delta;
      collisionIncrement<Forced>(in.rel, f, rho, u[0], u[1], u[2], Fx, Fy, Fz, delta);
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) putV<Direct>(dst + i * stride + x, f[i] + delta[i]);
      return;
    }
    // Slot weights as cellWeight(): renormalised where sum B > 1.
    const MaskV nOver = __builtin_convertvector(count, MaskV);
    const RealV zero = RealV{} * 0;
    RealV B[kMaxOverlap], b = zero;
    for (int k = 0; k < slots; ++k) {
      B[k] = nOver > k ? loadV(psm.B.data() + k * N + base + x) : zero;
      b = k ? b + B[k] : B[k];
    }
    const RealV scale = b > 1 ? 1.0 / b : zero + 1, fluid = 1 - (b > 1 ? zero + 1 : b);
    SlotSums<RealV> m;
    RealV v[kMaxOverlap][3], r[kMaxOverlap][3];
    for (int k = 0; k < slots; ++k) {
      B[k] *= scale;
      const std::int32_t* pid = psm.pid.data() + k * N + base + x;
      IndexV ids;
      std::memcpy(&ids, pid, sizeof ids);
      const MaskV particle = (nOver > k) & __builtin_convertvector(ids >= 0, MaskV);
      groupSurfaceVelocity(in, x, yc, zc, pid, particle, r[k], v[k]);
      m.add(B[k], v[k][0], v[k][1], v[k][2]);
    }
    std::array<RealV, Q> post;
    psmCollision<Op, Forced>(in.rel, f, rho, u[0], u[1], u[2], Fx, Fy, Fz, fluid, m, post);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) putV<Direct>(dst + i * stride + x, post[i]);
    // Force on each slot's particle, -B sum_i Omega^s_i c_i, and its torque r x F (collidePsmCell()).
    for (int k = 0; k < slots; ++k) {
      RealV F[3];
      for (int a = 0; a < 3; ++a) {
        F[a] = -(B[k] * solidMomentum<Op>(rho, u[a], j[a], v[k][a], in.rel.omegaPlus));
        storeV(out[k][a] + x, F[a]);
      }
      if (torque) {
        storeV(out[k][3] + x, r[k][1] * F[2] - r[k][2] * F[1]);
        storeV(out[k][4] + x, r[k][2] * F[0] - r[k][0] * F[2]);
        storeV(out[k][5] + x, r[k][0] * F[1] - r[k][1] * F[0]);
      }
    }
  });
  lanes.reduceInto(maxU2, bad);
  res.maxU2 = maxU2;
  res.nonFinite += bad;
  // Scatter the loads: per slot, one addition to the particle per run of cells holding it.
  if (torque) scatterRowLoads<true>(in, base, x0, x1, out, load);
  else scatterRowLoads<false>(in, base, x0, x1, out, load);
}

//! psmRow() for the run-time solid operator of the parameters.
template <bool Forced, bool Direct>
inline void psmRowFor(const SweepInput& in, int y, int z, const Real* const* rowSrc, Real* __restrict dst,
                      std::size_t stride, PsmRowScratch& sc, int x0, int x1, bool wrapX, Real* load, SweepResult& res) {
  switch (in.params->solidOperator) {
  case SolidOperator::NobleTorczynski:
    psmRow<Forced, SolidOperator::NobleTorczynski, Direct>(in, y, z, rowSrc, dst, stride, sc, x0, x1, wrapX, load, res);
    break;
  case SolidOperator::Superposition:
    psmRow<Forced, SolidOperator::Superposition, Direct>(in, y, z, rowSrc, dst, stride, sc, x0, x1, wrapX, load, res);
    break;
  case SolidOperator::SolidEquilibrium:
    psmRow<Forced, SolidOperator::SolidEquilibrium, Direct>(in, y, z, rowSrc, dst, stride, sc, x0, x1, wrapX, load, res);
    break;
  }
}

} // namespace lbm::detail
