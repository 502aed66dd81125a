// SPDX-License-Identifier: MIT
/*! \file Grid.hpp
    \brief Lattice dimensions and the one linear cell index n = x + nx (y + ny z); no physics. */
#pragma once

#include <cstddef>

namespace lbm {

//! Cell (x, y, z), 0 <= x < nx, covers [x, x+1) in lattice coordinates; its centre is at x + 1/2.
struct Grid {
  int nx = 0, ny = 0, nz = 0;

  //! Number of cells.
  std::size_t cells() const { return std::size_t(nx) * std::size_t(ny) * std::size_t(nz); }
  //! Linear index of cell (x, y, z), x fastest.
  std::size_t index(int x, int y, int z) const {
    return std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * std::size_t(z));
  }
  //! Index of the first cell of row (y, z).
  std::size_t rowIndex(int y, int z) const { return std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * std::size_t(z)); }
  //! Extent along axis a (0 = x, 1 = y, 2 = z).
  int extent(int a) const { return a == 0 ? nx : (a == 1 ? ny : nz); }
  //! Inverse of index(): the cell coordinates of linear index n.
  void coordinates(std::size_t n, int& x, int& y, int& z) const {
    x = int(n % std::size_t(nx));
    y = int((n / std::size_t(nx)) % std::size_t(ny));
    z = int(n / (std::size_t(nx) * std::size_t(ny)));
  }
};

} // namespace lbm
