// SPDX-License-Identifier: MIT
#include "lbm/SliceProfiles.hpp"

#include <algorithm>

namespace lbm {

SliceProfiles computeSliceProfiles(const Grid& grid, const std::vector<Real>& rho, const std::vector<Real>& u,
                                   const PsmSlots& psm, Real rho0) {
  const std::size_t N = grid.cells();
  SliceProfiles out;
  out.z.resize(grid.nz);
  out.pressure.assign(grid.nz, 0);
  out.superficialVelocity.assign(grid.nz, 0);
  out.porosity.assign(grid.nz, 0);
  const Real area = Real(grid.nx) * grid.ny;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < grid.nz; ++k) {
    Real sumPhi = 0, sumP = 0, sumU = 0;
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t n = grid.index(i, j, k);
        const Real phi = psm.nOverlap[n] ? 1 - std::min(psm.epsSum[n], Real(1)) : 1;
        sumPhi += phi;
        sumP += phi * d3q19::cs2 * (rho[n] - rho0);
        sumU += phi * u[2 * N + n];
      }
    out.z[k] = k + 0.5;
    out.pressure[k] = sumPhi > 0 ? sumP / sumPhi : 0;
    out.superficialVelocity[k] = sumU / area;
    out.porosity[k] = sumPhi / area;
  }
  return out;
}

} // namespace lbm
