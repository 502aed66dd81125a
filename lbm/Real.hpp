// SPDX-License-Identifier: MIT
/*! \file Real.hpp
    \brief The floating-point type of the solver and a few scalar helpers. */
#pragma once

#include <Eigen/Core>

namespace lbm {

using Real = double;              //!< the solver works in double precision throughout
using Vec3 = Eigen::Vector3d;     //!< a 3-vector in lattice units (positions, velocities, forces)

//! x squared.
constexpr Real sq(Real x) { return x * x; }

} // namespace lbm
