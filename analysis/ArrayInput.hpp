// SPDX-License-Identifier: MIT
/*! \file ArrayInput.hpp
    \brief A snapshot from plain arrays (positions, radii, contact pairs, forces, friction; walls
    optional), as a script or NumPy holds them, with every argument checked and named in the error. */
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace analysis {

//! A read-only view of a row-major array of \p rows x \p cols values (cols 0: one-dimensional).
template <class T>
struct ArrayArg {
    const T* data = nullptr;
    std::size_t rows = 0;
    std::size_t cols = 0;  //!< 0 for an (n,) array
    bool present = false;  //!< the argument was given (possibly empty)
    bool given() const { return present; }
};

//! The arrays of one packing, SI units. Required: position (N,3) [m], radius (N,) [m], pairs (M,2)
//! (particle ids; an empty (0,2) for none), force_normal, friction. The rest is optional:
//! - id (N,): particle ids, unique, >= 0; default 0..N-1 (pairs then hold row numbers);
//! - force_normal: (M,3) the normal force on the first particle of the pair [N], or (M,) the
//!   compressive magnitude f_n [N] (the force on the first particle is then -f_n n);
//! - force_tangential (M,3): tangential force on the first particle [N]; default 0;
//! - friction: (M,) or (1,) Coulomb coefficient mu [-];
//! - normal (M,3): unit normal from the first to the second particle; default unit(x2 - x1), the
//!   minimum image on periodic axes;
//! - point (M,3): contact point [m]; default (x1 r2 + x2 r1) / (r1 + r2) along the normal (LIGGGHTS's
//!   contact point);
//! - velocity, angular_velocity (N,3) [m/s, rad/s]: default 0; density (N,) or (1,) [kg/m^3], default
//!   kDefaultDensity (uniform: only the mass-based d50/d85 use it, and they do not depend on its value);
//!   or mass (N,) [kg] instead of density;
//! - wall contacts: wall_particle (W,) ids, wall_point (W,3), wall_force_normal (W,3) or (W,), and
//!   wall_force_tangential (W,3); the normal points from the particle centre to the point. The
//!   metrics exclude wall contacts: they only count for the snapshot's completeness;
//! - box: {x0, x1, y0, y1, z0, z1} of the walls' inner faces [m], default the spheres' bounding box
//!   (min of x - r to max of x + r per axis); periodic axes; gravity [m/s^2].
struct ArrayInput {
    ArrayArg<double> position, radius;
    ArrayArg<std::int64_t> id, pairs;
    ArrayArg<double> forceNormal, forceTangential, friction, normal, point;
    ArrayArg<double> velocity, angularVelocity, density, mass;
    ArrayArg<std::int64_t> wallParticle;
    ArrayArg<double> wallPoint, wallForceNormal, wallForceTangential;
    std::optional<std::array<double, 6>> box;
    std::array<bool, 3> periodic{false, false, false};
    snapshot::Vec3 gravity{0, 0, -9.81};
    double time = 0.0;
    std::string source = "arrays";
};

inline constexpr double kDefaultDensity = 2650.0; //!< [kg/m^3], quartz sand

//! Builds the snapshot. Throws std::invalid_argument naming the argument and the row at fault, e.g.
//! "radius[3]: must be finite and positive, is -0.001", "position: shape (5,2), expected (N,3)",
//! "pairs[7, 1]: id 42 names no particle", "force_normal[2]: non-finite value".
snapshot::Snapshot snapshotFromArrays(const ArrayInput& in);

} // namespace analysis
