// SPDX-License-Identifier: MIT
/*! \file TestUtil.hpp
    \brief Small helpers shared by the lbm tests (steady-state loop, norms). */
#pragma once

#include <cmath>
#include <vector>

#include "lbm/LbmSolver.hpp"
#include "lbm/cases/ValidationCases.hpp"

namespace lbm::test {

//! Runs until the L-infinity change of u over `every` steps falls below tol * max|u|; returns the steps
//! taken. Reaching maxSteps first throws lbm::cases::NotConverged (the test then fails with
//! "not converged after N steps, last relative change X" instead of checking an unconverged field).
inline int runToSteadyState(LbmSolver& s, int every, int maxSteps, Real tol) {
  return cases::runToSteadyVelocity(s, every, maxSteps, tol);
}

//! A body-force channel along z: walls on x, periodic y and z, nx = ny = n, force fz on every cell.
inline SolverParams channelParams(int n, int nz, Real tau, Real fz) {
  SolverParams p;
  p.nx = p.ny = n;
  p.nz = nz;
  p.tau = tau;
  p.face(Face::XMin).kind = p.face(Face::XMax).kind = BoundaryKind::Wall;
  p.bodyForce[2] = fz;
  return p;
}

//! Relative L2 norm sqrt(sum (a - b)^2 / sum b^2).
inline Real relativeL2(const std::vector<Real>& a, const std::vector<Real>& b) {
  Real num = 0, den = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    num += (a[k] - b[k]) * (a[k] - b[k]);
    den += b[k] * b[k];
  }
  return std::sqrt(num / den);
}

} // namespace lbm::test
