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
//!   throughput[k] = (lattice mass flux along z through the slice) / (rho0 A)   (LbmSolver::sliceProfiles,
//!                   detail::sliceMassFlux; empty from computeSliceProfiles alone)
//! In a steady flow throughput is the same in every slice (mass conservation), and in free fluid it equals
//! superficialVelocity up to rho / rho0. In a bed superficialVelocity is smaller: a partly solid PSM cell's
//! velocity u leaves out the solid operator's half momentum, and phi weights it down again, while the
//! lattice carries mass through the cell all the same (a test column's steady bed: 0.66 of throughput).
//! So throughput is the discharge of Darcy's law, superficialVelocity the pore flux of the cells' fluid.
struct SliceProfiles {
  std::vector<Real> z, pressure, superficialVelocity, porosity, throughput;
};

//! Slice profiles from cell density rho (N), SoA velocity u (3 N) and the PSM slots.
SliceProfiles computeSliceProfiles(const Grid& grid, const std::vector<Real>& rho, const std::vector<Real>& u,
                                   const PsmSlots& psm, Real rho0);

} // namespace lbm
