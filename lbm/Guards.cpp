// SPDX-License-Identifier: MIT
#include "lbm/Guards.hpp"

#include <cmath>

#include "lbm/D3Q19.hpp"

namespace lbm {

std::string findNonFinite(const Grid& grid, const Real* f) {
  const std::size_t N = grid.cells();
  for (std::size_t n = 0; n < N; ++n)
    for (int i = 0; i < d3q19::Q; ++i)
      if (!std::isfinite(f[std::size_t(i) * N + n])) {
        int x, y, z;
        grid.coordinates(n, x, y, z);
        return "population f_" + std::to_string(i) + " = " + std::to_string(f[std::size_t(i) * N + n]) +
               " at cell (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + ")";
      }
  return {};
}

std::string nonFiniteMessage(std::uint64_t step, const std::string& where) {
  return "lbm: non-finite state in step " + std::to_string(step) + ": " +
         (where.empty() ? std::string("density (cell not located)") : where) +
         " (unstable: lower the velocity or raise tau)";
}

} // namespace lbm
