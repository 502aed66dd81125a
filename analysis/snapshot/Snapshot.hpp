// SPDX-License-Identifier: MIT
/*! \file Snapshot.hpp
    \brief In-memory particle/contact snapshot (schema v1, SI units), structure-of-arrays. */
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snapshot {

using Vec3 = std::array<double, 3>; //!< x, y, z; a std::vector<Vec3> is laid out as an (N,3) row-major array

//! The box: walls' inner faces (or the cell bounds on a periodic axis), gravity, periodicity.
struct Domain {
    Vec3 boxMin{0, 0, 0};                      //!< [m]
    Vec3 boxMax{0, 0, 0};                      //!< [m]
    Vec3 gravity{0, 0, -9.81};                 //!< [m/s^2]
    std::array<bool, 3> periodic{false, false, false}; //!< per axis; minimum image on periodic axes
};

//! Per-particle arrays, all of length size().
struct Particles {
    std::vector<std::int64_t> id;      //!< unique ids (any order)
    std::vector<Vec3> position;        //!< centre [m]
    std::vector<double> radius;        //!< [m]
    std::vector<Vec3> velocity;        //!< [m/s]
    std::vector<Vec3> angularVelocity; //!< [rad/s]
    std::vector<double> density;       //!< [kg/m^3]; empty when mass is given
    std::vector<double> mass;          //!< [kg]; empty when density is given

    std::size_t size() const { return id.size(); } //!< number of particles
    //! Mass of particle i [kg], from mass or from density and radius.
    double massOf(std::size_t i) const;
};

//! Per-contact arrays, all of length size(). Forces are those exerted ON particle id1.
struct Contacts {
    std::vector<std::int64_t> id1;      //!< particle id
    std::vector<std::int64_t> id2;      //!< particle id, or kWallId for a wall
    std::vector<Vec3> point;            //!< contact point [m]
    std::vector<Vec3> normal;           //!< unit normal, from 1 to 2
    std::vector<Vec3> forceNormal;      //!< normal force on id1 [N]
    std::vector<Vec3> forceTangential;  //!< tangential force on id1 [N]
    std::vector<double> friction;       //!< Coulomb coefficient mu [-]

    static constexpr std::int64_t kWallId = -1; //!< id2 of a particle-wall contact
    std::size_t size() const { return id1.size(); } //!< number of contacts (walls included)
    //! Appends one contact to every array (fn, ft: the forces on id1).
    void add(std::int64_t a, std::int64_t b, const Vec3& p, const Vec3& n, const Vec3& fn, const Vec3& ft, double mu);
    void reserve(std::size_t m); //!< reserves m contacts in every array
};

//! Optional 3D fields of the pore fluid on the lattice (/fluid/field), single precision, SI. Arrays are
//! row-major over (nx, ny, nz) as in the file: cell (i, j, k) at index(i, j, k) = (i ny + j) nz + k, z
//! fastest; velocity holds 3 values per cell. Point (i, j, k) is the centre of lattice cell (i, j, k):
//! origin + spacing (i, j, k).
struct FluidField {
    Vec3 origin{0, 0, 0};                  //!< centre of cell (0, 0, 0) [m]
    double spacing = 0.0;                  //!< lattice spacing dx [m] (cubic cells)
    std::array<std::int64_t, 3> size{0, 0, 0}; //!< nx, ny, nz
    std::vector<float> velocity;           //!< (nx, ny, nz, 3) fluid velocity [m/s]
    std::vector<float> pressure;           //!< (nx, ny, nz) excess pore pressure [Pa] (as /fluid/pressure)
    std::vector<float> solidFraction;      //!< (nx, ny, nz) PSM solid fraction eps [-] (> 1 where grains overlap)

    //! nx ny nz.
    std::size_t cells() const { return static_cast<std::size_t>(size[0] * size[1] * size[2]); }
    //! Index of cell (i, j, k) in pressure and solidFraction (times 3 in velocity).
    std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return static_cast<std::size_t>((i * size[1] + j) * size[2] + k);
    }
};

//! Optional horizontal-slice profile of the pore fluid.
struct Fluid {
    std::vector<double> profileZ;          //!< slice centres [m], increasing
    std::vector<double> pressure;          //!< excess pore pressure averaged over each slice's fluid [Pa]
    std::vector<double> dischargeVelocity; //!< superficial (Darcy) velocity along z per slice [m/s]
    double rhoF = 1000.0;                  //!< fluid density [kg/m^3]
    double nuF = 1e-6;                     //!< kinematic viscosity [m^2/s]
    double inletPressure = 0.0;            //!< excess pressure at the inlet (bottom) [Pa]
    double outletPressure = 0.0;           //!< excess pressure at the outlet (top) [Pa]
    double dx = 0.0;                       //!< lattice spacing [m]
    double dt = 0.0;                       //!< LBM time step [s]
    std::optional<FluidField> field;       //!< 3D fields, present when the file has /fluid/field
};

//! One snapshot: the state of the grains (and optionally of the fluid) at one time.
struct Snapshot {
    double time = 0.0;          //!< simulated time [s]
    std::int64_t step = 0;      //!< DEM step
    std::string source;         //!< "yade", "liggghts", "synthetic", ...
    Domain domain;
    Particles particles;
    Contacts contacts;
    std::optional<Fluid> fluid; //!< present when the file has /fluid
};

} // namespace snapshot
