// SPDX-License-Identifier: MIT
/*! \file Units.hpp
    \brief The one converter between lattice units (dx = dt = 1, density 1) and SI, built from the
    cell size dx [m], the time step dt [s] and the fluid density rho_f [kg/m^3]. */
#pragma once

#include "lbm/Real.hpp"

namespace lbm {

//! Lattice <-> SI conversion. A lattice quantity q_L of dimension m^a s^b kg^c has the SI value
//! q_L dx^a dt^b (rho_f dx^3)^c. Pressure is the excess p = cs^2 (rho - rho0) of the lattice.
class Units {
public:
  //! dx [m], dt [s], rhoF [kg/m^3], all > 0 (throws std::invalid_argument otherwise).
  Units(Real dx, Real dt, Real rhoF);

  //! Time step that gives kinematic viscosity nuSI [m^2/s] at relaxation time tau:
  //! dt = (tau - 1/2) dx^2 / (3 nu) (Kruger et al. 2017, Eq. 7.14; docs/design.md, "Units and the
  //! converter"). Throws if tau <= 1/2.
  static Real dtFromTau(Real tau, Real nuSI, Real dx);
  //! Units for given dx, viscosity nuSI, tau and rhoF (dt from dtFromTau).
  static Units fromViscosity(Real dx, Real nuSI, Real tau, Real rhoF);

  Real dx() const { return dx_; }    //!< cell size [m]
  Real dt() const { return dt_; }    //!< time step [s]
  Real rhoF() const { return rhoF_; } //!< fluid density [kg/m^3]

  //! tau = 1/2 + 3 nu dt / dx^2 for viscosity nuSI [m^2/s]; throws std::invalid_argument if the
  //! result is <= 1/2 (nuSI <= 0).
  Real tauFromViscosity(Real nuSI) const;
  //! Lattice kinematic viscosity of tau, (tau - 1/2)/3, converted to m^2/s.
  Real viscosityFromTau(Real tau) const;

  Real lengthToSI(Real l) const { return l * dx_; }                      //!< [m]
  Real lengthToLattice(Real m) const { return m / dx_; }
  Real timeToSI(Real t) const { return t * dt_; }                        //!< [s]
  Real timeToLattice(Real s) const { return s / dt_; }
  Real velocityToSI(Real u) const { return u * dx_ / dt_; }              //!< [m/s]
  Real velocityToLattice(Real v) const { return v * dt_ / dx_; }
  Real accelerationToSI(Real a) const { return a * dx_ / (dt_ * dt_); }  //!< [m/s^2]
  Real accelerationToLattice(Real g) const { return g * dt_ * dt_ / dx_; }
  Real viscosityToSI(Real nu) const { return nu * dx_ * dx_ / dt_; }     //!< [m^2/s]
  Real viscosityToLattice(Real nu) const { return nu * dt_ / (dx_ * dx_); }
  //! Pressure (or stress) [Pa] = p rho_f dx^2 / dt^2; lattice p = cs^2 (rho - rho0).
  Real pressureToSI(Real p) const { return p * rhoF_ * dx_ * dx_ / (dt_ * dt_); }
  Real pressureToLattice(Real pa) const { return pa * dt_ * dt_ / (rhoF_ * dx_ * dx_); }
  //! Lattice density rho0 + p / cs^2 that carries an SI excess pressure pa [Pa], rho0 = 1.
  Real densityForPressure(Real pa) const { return 1 + 3 * pressureToLattice(pa); }
  //! Force [N] = F rho_f dx^4 / dt^2, the PSM force with lattice populations (docs/design.md, "Units and
  //! the converter").
  Real forceToSI(Real f) const { return f * rhoF_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_); }
  Real forceToLattice(Real n) const { return n * dt_ * dt_ / (rhoF_ * dx_ * dx_ * dx_ * dx_); }
  //! Torque [N m] = T rho_f dx^5 / dt^2.
  Real torqueToSI(Real t) const { return forceToSI(t) * dx_; }
  Real torqueToLattice(Real nm) const { return forceToLattice(nm) / dx_; }
  //! Force density [N/m^3] = F rho_f dx / dt^2 (the Guo body force, e.g. rho_f g).
  Real forceDensityToSI(Real f) const { return f * rhoF_ * dx_ / (dt_ * dt_); }
  Real forceDensityToLattice(Real nPerM3) const { return nPerM3 * dt_ * dt_ / (rhoF_ * dx_); }

  //! Mach number u / c_s of a lattice speed u, c_s = 1/sqrt(3).
  static Real mach(Real uLattice);

private:
  Real dx_, dt_, rhoF_;
};

} // namespace lbm
