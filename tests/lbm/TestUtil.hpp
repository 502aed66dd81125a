// SPDX-License-Identifier: MIT
/*! \file TestUtil.hpp
    \brief Small helpers shared by the lbm tests (channel set-ups, steady-state loop, norms). */
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "lbm/LbmSolver.hpp"

namespace lbm::test {

//! Runs until the L-infinity change of u_z over `every` steps falls below tol * max|u_z|, or maxSteps.
//! Returns the number of steps taken.
inline int runToSteadyState(LbmSolver& s, int every, int maxSteps, Real tol) {
  std::vector<Real> last = s.velocity();
  int steps = 0;
  while (steps < maxSteps) {
    s.run(every);
    steps += every;
    const std::vector<Real>& u = s.velocity();
    Real change = 0, mag = 0;
    for (std::size_t k = 0; k < u.size(); ++k) {
      change = std::max(change, std::abs(u[k] - last[k]));
      mag = std::max(mag, std::abs(u[k]));
    }
    last = u;
    if (change <= tol * mag) break;
  }
  return steps;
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
