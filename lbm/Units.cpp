// SPDX-License-Identifier: MIT
#include "lbm/Units.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lbm {

Units::Units(Real dx, Real dt, Real rhoF) : dx_(dx), dt_(dt), rhoF_(rhoF) {
  if (!(dx > 0) || !(dt > 0) || !(rhoF > 0) || !std::isfinite(dx * dt * rhoF))
    throw std::invalid_argument("lbm::Units: dx, dt and rhoF must be finite and > 0");
}

Real Units::dtFromTau(Real tau, Real nuSI, Real dx) {
  if (!(tau > 0.5)) throw std::invalid_argument("lbm::Units: tau = " + std::to_string(tau) + " must exceed 1/2");
  if (!(nuSI > 0) || !(dx > 0)) throw std::invalid_argument("lbm::Units: nu and dx must be > 0");
  return (tau - 0.5) * dx * dx / (3 * nuSI);
}

Units Units::fromViscosity(Real dx, Real nuSI, Real tau, Real rhoF) {
  return Units(dx, dtFromTau(tau, nuSI, dx), rhoF);
}

Real Units::tauFromViscosity(Real nuSI) const {
  const Real tau = 0.5 + 3 * viscosityToLattice(nuSI);
  if (!(tau > 0.5))
    throw std::invalid_argument("lbm::Units: viscosity " + std::to_string(nuSI) + " m^2/s gives tau <= 1/2");
  return tau;
}

Real Units::viscosityFromTau(Real tau) const { return viscosityToSI((tau - 0.5) / 3); }

Real Units::mach(Real uLattice) { return std::abs(uLattice) * std::sqrt(3.0); }

} // namespace lbm
