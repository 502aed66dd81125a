// SPDX-License-Identifier: MIT
/*! \file Particles.hpp
    \brief The solver's copy of the spheres it maps, as flat arrays in lattice units. */
#pragma once

#include <cstddef>
#include <vector>

#include "lbm/Real.hpp"

namespace lbm {

//! Spheres in lattice units: position in lattice coordinates (the box is [0, nx] x [0, ny] x [0, nz],
//! cell (i, j, k) has its centre at (i + 1/2, j + 1/2, k + 1/2)), velocity [cells/step], angular
//! velocity [rad/step], radius [cells]. Vectors are stored (x, y, z) per particle: pos[3p + a].
struct ParticleSet {
  std::vector<Real> pos, vel, angVel, radius;
  std::size_t size() const { return radius.size(); }
};

} // namespace lbm
