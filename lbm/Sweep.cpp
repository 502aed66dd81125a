// SPDX-License-Identifier: MIT
#include "lbm/Sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <omp.h>

#include "lbm/Boundary.hpp"
#include "lbm/detail/NonTemporal.hpp"

namespace lbm::detail {

using d3q19::Q;
using d3q19::c;

namespace {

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

//! Collision of one cell (PSM or not) from its streamed populations f; writes the 19 results to
//! out[i * stride] and adds the momentum exchange of its slots to load.
inline void collideCell(const SweepInput& in, int x, int y, int z, const Pops& f, Real* out, std::size_t stride,
                        Real* load, SweepResult& res) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells(), n = g.index(x, y, z);
  const SolverParams& prm = *in.params;
  Pops delta;
  Real rho, jx, jy, jz;
  moments(f, rho, jx, jy, jz);
  const PsmSlots& psm = *in.psm;
  const int nOver = psm.nOverlap[n];
  Real scale = 1;
  const Real Bsum = nOver ? cellWeight(psm, N, n, scale) : 0;
  const Real fluid = 1 - Bsum;
  const Real* F = prm.bodyForce;
  // Guo velocity with the full force: then (1 - B) Delta adds exactly (1 - B) F of momentum (walberla PSMSweep).
  const Real ux = (jx + 0.5 * F[0]) / rho, uy = (jy + 0.5 * F[1]) / rho, uz = (jz + 0.5 * F[2]) / rho;
  if (!(rho - rho == 0)) ++res.nonFinite;
  res.maxU2 = std::max(res.maxU2, ux * ux + uy * uy + uz * uz);
  collisionIncrement(in.rel, f, rho, ux, uy, uz, F[0], F[1], F[2], delta);
  if (nOver == 0) {
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) out[i * stride] = f[i] + delta[i];
    return;
  }
  Pops acc, feqU, omS;
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) acc[i] = f[i] + fluid * delta[i];
  equilibria(rho, ux, uy, uz, feqU);
  const Real xc[3] = {x + 0.5, y + 0.5, z + 0.5};
  const std::size_t np = in.particles->size();
  for (int k = 0; k < nOver; ++k) {
    const std::int32_t pid = psm.pid[k * N + n];
    const Real Bk = psm.B[k * N + n] * scale;
    Real v[3] = {0, 0, 0}, r[3] = {0, 0, 0};
    if (pid >= 0) { // surface velocity v_p = V + W x (x_cell - X)
      const ParticleSet& ps = *in.particles;
      leverArm(in, xc, &ps.pos[3 * pid], r);
      const Real* V = &ps.vel[3 * pid];
      const Real* W = &ps.angVel[3 * pid];
      v[0] = V[0] + W[1] * r[2] - W[2] * r[1];
      v[1] = V[1] + W[2] * r[0] - W[0] * r[2];
      v[2] = V[2] + W[0] * r[1] - W[1] * r[0];
    }
    solidOperator(prm.solidOperator, f, feqU, rho, v[0], v[1], v[2], in.rel.omegaPlus, omS);
    Real mx = 0, my = 0, mz = 0; // sum_i Omega^s_i c_i
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) {
      acc[i] += Bk * omS[i];
      mx += omS[i] * c[i][0];
      my += omS[i] * c[i][1];
      mz += omS[i] * c[i][2];
    }
    // Force on the solid: minus the momentum the solid operator gives the fluid (DESIGN.md; walberla PSMSweep).
    const Real Fx = -Bk * mx, Fy = -Bk * my, Fz = -Bk * mz;
    Real* L = load + 6 * (pid >= 0 ? std::size_t(pid) : np);
    L[0] += Fx;
    L[1] += Fy;
    L[2] += Fz;
    if (prm.computeTorque && pid >= 0) { // T = (x_cell - X) x F
      L[3] += r[1] * Fz - r[2] * Fy;
      L[4] += r[2] * Fx - r[0] * Fz;
      L[5] += r[0] * Fy - r[1] * Fx;
    }
  }
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) out[i * stride] = acc[i];
}

//! Full update of one cell with the boundary-aware gather.
inline void updateCell(const SweepInput& in, int x, int y, int z, Real* out, std::size_t stride, Real* load,
                       SweepResult& res) {
  Pops f;
  gatherCell(in, x, y, z, f);
  collideCell(in, x, y, z, f, out, stride, load, res);
}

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

//! Wrapped neighbour coordinate along an axis, or -1 if it lies outside a non-periodic face.
inline int neighbour(int s, int n, bool periodic) {
  if (s >= 0 && s < n) return s;
  if (!periodic) return -1;
  return s < 0 ? s + n : s - n;
}

} // namespace

SweepResult streamCollide(const SweepInput& in, std::vector<std::vector<Real>>& loads) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells();
  const int nx = g.nx, rows = g.ny * g.nz;
  const std::size_t nLoad = 6 * (in.particles->size() + 1);
  loads.resize(omp_get_max_threads());
  for (std::vector<Real>& L : loads) L.assign(nLoad, 0.0); // also threads that will not run this sweep
  Real maxU2 = 0;
  std::size_t nonFinite = 0;
#pragma omp parallel reduction(max : maxU2) reduction(+ : nonFinite) if (N >= kParallelMinCells)
  {
    std::vector<Real>& load = loads[omp_get_thread_num()];
    AlignedVector<Real> buf(std::size_t(Q) * nx);
    PsmRowScratch psmScratch;
    psmScratch.resize(nx);
    SweepResult res;
    const Real* rowSrc[Q];
#pragma omp for schedule(static)
    for (int row = 0; row < rows; ++row) {
      const int y = row % g.ny, z = row / g.ny;
      bool interior = nx >= 3;
      for (int i = 0; i < Q && interior; ++i) {
        const int ys = neighbour(y - c[i][1], g.ny, in.periodic[1]);
        const int zs = neighbour(z - c[i][2], g.nz, in.periodic[2]);
        if (ys < 0 || zs < 0) interior = false;
        else rowSrc[i] = in.src + std::size_t(i) * N + g.rowIndex(ys, zs) - c[i][0];
      }
      const std::size_t base = g.rowIndex(y, z);
      const std::uint8_t* over = in.psm->nOverlap.data() + base;
      if (interior) {
        bool anySolid = false;
        for (int x = 1; x < nx - 1 && !anySolid; ++x) anySolid = over[x] != 0;
        if (anySolid)
          psmRow(in, y, z, rowSrc, buf.data(), psmScratch, 1, nx - 1, load.data(), res);
        else
          fluidRow(in.rel, in.params->bodyForce, rowSrc, buf.data(), nx, 1, nx - 1, res);
        updateCell(in, 0, y, z, buf.data(), nx, load.data(), res);
        updateCell(in, nx - 1, y, z, buf.data() + nx - 1, nx, load.data(), res);
      } else {
        for (int x = 0; x < nx; ++x) updateCell(in, x, y, z, buf.data() + x, nx, load.data(), res);
      }
      for (int i = 0; i < Q; ++i) streamingCopy(in.dst + std::size_t(i) * N + base, buf.data() + std::size_t(i) * nx, nx);
    }
    streamingFence();
    maxU2 = std::max(maxU2, res.maxU2);
    nonFinite += res.nonFinite;
  }
  SweepResult out;
  out.maxU2 = maxU2;
  out.nonFinite = nonFinite;
  return out;
}

void macroscopic(const SweepInput& in, std::vector<Real>& rho, std::vector<Real>& u) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells();
  rho.resize(N);
  u.resize(3 * N);
  const Real* F = in.params->bodyForce;
#pragma omp parallel for schedule(static) if (N >= kParallelMinCells)
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t n = g.index(x, y, z);
        Pops f;
        gatherCell(in, x, y, z, f);
        Real r, jx, jy, jz;
        moments(f, r, jx, jy, jz);
        rho[n] = r;
        u[n] = (jx + 0.5 * F[0]) / r;
        u[N + n] = (jy + 0.5 * F[1]) / r;
        u[2 * N + n] = (jz + 0.5 * F[2]) / r;
      }
}

} // namespace lbm::detail
