// SPDX-License-Identifier: MIT
/*! \file SliceProfiles.hpp
    \brief Horizontal (constant-z) slice averages for the seepage column. */
#pragma once

#include <vector>

#include "lbm/Fields.hpp"

namespace lbm {

//! One value per z slice k (cell layer k, centre z = k + 1/2), lattice units. With phi_n = 1 - min(eps_n, 1)
//! the fluid fraction of cell n and A = nx ny:
//!   pressure[k] = sum phi cs^2 (rho - rho0) / sum phi   (mean excess pressure over the fluid; 0 if no fluid)
//!   superficialVelocity[k] = sum phi u_z / A            (discharge per unit area, solid motion excluded)
//!   porosity[k] = sum phi / A
struct SliceProfiles {
  std::vector<Real> z, pressure, superficialVelocity, porosity;
};

//! Slice profiles from cell density rho (N), SoA velocity u (3 N) and the PSM slots.
SliceProfiles computeSliceProfiles(const Grid& grid, const std::vector<Real>& rho, const std::vector<Real>& u,
                                   const PsmSlots& psm, Real rho0);

} // namespace lbm
