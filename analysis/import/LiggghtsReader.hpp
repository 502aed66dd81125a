// SPDX-License-Identifier: MIT
/*! \file LiggghtsReader.hpp
    \brief LIGGGHTS 3.8 text dumps (dump custom atoms, dump local pair/gran/local and wall/gran/local)
    -> Snapshot. Plain or gzipped (.gz) files. */
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace importer {

//! A problem in an input file; the message reads "FILE:LINE: what is wrong".
class ImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LiggghtsOptions {
    std::string atomsPath;       //!< dump custom with id, x, y, z, radius (+ vx.., omegax.., type, mass/density optional)
    std::string pairsPath;       //!< dump local of compute pair/gran/local
    std::string wallsPath;       //!< optional dump local of compute wall/gran/local ("" = none)
    double friction = -1.0;      //!< Coulomb mu of every contact (LIGGGHTS does not dump it); required, >= 0
    std::optional<std::array<double, 6>> box; //!< x0 x1 y0 y1 z0 z1 [m] of the walls' inner faces, or
    std::string wallsStlPath;    //!< an ASCII STL of the wall box (its bounding box); one of the two is required
    std::string pairColumns;     //!< optional explicit column mapping for other keyword sets ("" = detect from K)
    double density = 2650.0;     //!< [kg/m^3] used when the atoms dump has neither mass nor density
    snapshot::Vec3 gravity{0, 0, -9.81}; //!< [m/s^2]
};

//! Reads the dumps and returns a validated snapshot (source = "liggghts"). Throws ImportError.
snapshot::Snapshot readLiggghts(const LiggghtsOptions& opts);

//! Bounding box of an ASCII STL: {x0, x1, y0, y1, z0, z1}. Throws ImportError.
std::array<double, 6> readStlBox(const std::string& path);

} // namespace importer
