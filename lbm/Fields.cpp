// SPDX-License-Identifier: MIT
#include "lbm/Fields.hpp"

namespace lbm {

void PsmSlots::resize(std::size_t N) {
  nOverlap.assign(N, 0);
  pid.assign(std::size_t(kMaxOverlap) * N, -1);
  B.assign(std::size_t(kMaxOverlap) * N, 0);
  epsSum.assign(N, 0);
}

Fields::Fields(const Grid& grid) : grid_(grid), N_(grid.cells()) {
  src_.resize(std::size_t(d3q19::Q) * N_);
  dst_.resize(std::size_t(d3q19::Q) * N_);
  psm_.resize(N_);
}

double Fields::bytesPerCell() const {
  const double pops = 2.0 * d3q19::Q * sizeof(Real);
  const double slots = sizeof(std::uint8_t) + kMaxOverlap * (sizeof(std::int32_t) + sizeof(Real)) + sizeof(Real);
  return pops + slots;
}

} // namespace lbm
