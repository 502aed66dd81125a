// SPDX-License-Identifier: MIT
#include "lbm/Sweep.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <omp.h>

#include "lbm/detail/NonTemporal.hpp"
#include "lbm/detail/RowKernels.hpp"

namespace lbm::detail {

namespace {

//! Wrapped neighbour coordinate along an axis, or -1 if it lies outside a non-periodic face.
inline int neighbour(int s, int n, bool periodic) {
  if (s >= 0 && s < n) return s;
  if (!periodic) return -1;
  return s < 0 ? s + n : s - n;
}

} // namespace

SweepResult streamCollide(const SweepInput& forced, std::vector<std::vector<Real>>& loads) {
  // Layers outside params.bodyForceLayers are swept with a copy of the parameters whose force is zero.
  SolverParams unforcedParams = *forced.params;
  for (Real& F : unforcedParams.bodyForce) F = 0;
  SweepInput unforced = forced;
  unforced.params = &unforcedParams;
  const int* layers = forced.params->bodyForceLayers;
  const Grid& g = *forced.grid;
  const std::size_t N = g.cells();
  const int nx = g.nx, rows = g.ny * g.nz;
  const std::size_t nLoad = 6 * (forced.particles->size() + 1);
  loads.resize(omp_get_max_threads());
  for (std::vector<Real>& L : loads) L.assign(nLoad, 0.0); // also threads that will not run this sweep
  // Direct streaming stores need every group of kLanes cells on a 64 B line: rows and arrays aligned.
  const bool aligned = nx % kLanes == 0 && N % kLanes == 0 && reinterpret_cast<std::uintptr_t>(forced.dst) % 64 == 0;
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
      const SweepInput& in = (z >= layers[0] && z < layers[1]) ? forced : unforced;
      bool interior = nx >= 3;
      for (int i = 0; i < Q && interior; ++i) {
        const int ys = neighbour(y - c[i][1], g.ny, in.periodic[1]);
        const int zs = neighbour(z - c[i][2], g.nz, in.periodic[2]);
        if (ys < 0 || zs < 0) interior = false;
        else rowSrc[i] = in.src + std::size_t(i) * N + g.rowIndex(ys, zs) - c[i][0];
      }
      const std::size_t base = g.rowIndex(y, z);
      if (interior) {
        const Real* F = in.params->bodyForce;
        const bool forced = F[0] != 0 || F[1] != 0 || F[2] != 0; // else the force terms are compiled out
        // Periodic x: the row kernels also pull the two edge cells (lane inserts); otherwise they are
        // computed one by one below (walls, velocity or pressure faces on x).
        const bool wrapX = in.periodic[0] && nx >= kLanes;
        const int x0 = wrapX ? 0 : 1, x1 = wrapX ? nx : nx - 1;
        // Whole rows of 64 B aligned groups are streamed straight to the destination (no row buffer).
        const bool direct = kDirectStores && wrapX && aligned;
        Real* out = direct ? in.dst + base : buf.data();
        const std::size_t stride = direct ? N : std::size_t(nx);
        auto sweepRow = [&](auto forcedTag, auto directTag) {
          constexpr bool Forced = decltype(forcedTag)::value, Direct = decltype(directTag)::value;
          if (in.psm->rowSolid[row])
            psmRowFor<Forced, Direct>(in, y, z, rowSrc, out, stride, psmScratch, x0, x1, wrapX, load.data(), res);
          else
            fluidRow<Forced, Direct>(in.rel, F, rowSrc, out, stride, nx, x0, x1, wrapX, res);
        };
        using True = std::true_type;
        using False = std::false_type;
        if (forced) {
          if (direct) sweepRow(True(), True());
          else sweepRow(True(), False());
        } else {
          if (direct) sweepRow(False(), True());
          else sweepRow(False(), False());
        }
        if (direct) continue;
        if (!wrapX)
          for (int x : {0, nx - 1}) {
            Pops f;
            if (gatherRowEdgeCell(in, x, y, z, rowSrc, f))
              collideCell(in, x, y, z, f, buf.data() + x, nx, load.data(), res);
            else
              updateCell(in, x, y, z, buf.data() + x, nx, load.data(), res);
          }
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
  const Real zero[3] = {0, 0, 0};
  const int* layers = in.params->bodyForceLayers;
#pragma omp parallel for schedule(static) if (N >= kParallelMinCells)
  for (int z = 0; z < g.nz; ++z) {
    const Real* F = (z >= layers[0] && z < layers[1]) ? in.params->bodyForce : zero;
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
}

std::vector<Real> sliceMassFlux(const SweepInput& in) {
  const Grid& g = *in.grid;
  const std::size_t N = g.cells();
  std::vector<Real> flux(g.nz, 0.0);
#pragma omp parallel for schedule(static) if (N >= kParallelMinCells)
  for (int z = 0; z < g.nz; ++z) {
    Real sum = 0;
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t n = g.index(x, y, z);
        Pops f;
        gatherCell(in, x, y, z, f); // pre-collision (streamed) populations of the next step
        Real pre = 0, post = 0;
        for (int i = 0; i < Q; ++i) {
          pre += c[i][2] * f[i];
          post += c[i][2] * in.src[std::size_t(i) * N + n]; // post-collision populations of the last step
        }
        sum += 0.5 * (pre + post);
      }
    flux[z] = sum;
  }
  return flux;
}

} // namespace lbm::detail
