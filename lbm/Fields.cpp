// SPDX-License-Identifier: MIT
#include "lbm/Fields.hpp"

namespace lbm {

void PsmSlots::resize(const Grid& grid) {
  const std::size_t N = grid.cells();
  nOverlap.assign(N, 0);
  rowSolid.assign(std::size_t(grid.ny) * grid.nz, 0);
  pid.assign(std::size_t(kMaxOverlap) * N, -1);
  B.assign(std::size_t(kMaxOverlap) * N, 0);
  epsSum.assign(N, 0);
}

void PsmSlots::markRows(const Grid& grid) {
  const std::size_t rows = std::size_t(grid.ny) * grid.nz, nx = std::size_t(grid.nx);
  rowSolid.assign(rows, 0);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::uint8_t* o = nOverlap.data() + r * nx;
    std::uint8_t any = 0;
    for (std::size_t x = 0; x < nx; ++x) any |= o[x];
    rowSolid[r] = any != 0;
  }
}

Fields::Fields(const Grid& grid) : grid_(grid), N_(grid.cells()) {
  src_.resize(std::size_t(d3q19::Q) * N_);
  dst_.resize(std::size_t(d3q19::Q) * N_);
  psm_.resize(grid);
}

double Fields::bytesPerCell() const {
  const double pops = 2.0 * d3q19::Q * sizeof(Real);
  const double slots = sizeof(std::uint8_t) + kMaxOverlap * (sizeof(std::int32_t) + sizeof(Real)) + sizeof(Real);
  return pops + slots;
}

} // namespace lbm
