// SPDX-License-Identifier: MIT
/*! \file LiggghtsReader.hpp
    \brief LIGGGHTS 3.8 text dumps (dump custom atoms, dump local pair/gran/local and wall/gran/local)
    -> Snapshot. Plain or gzipped files (detected from the content; any name).

Conventions of the conversion (docs/design.md, "Snapshot format"):
- Atoms: columns found by header name: id, x, y, z, radius required; vx vy vz and omegax omegay
  omegaz optional (all three or none; zero when absent); mass, else density, else
  LiggghtsOptions::density. type and any other column are ignored.
- Several snapshots in one file: the atoms dump's LAST snapshot is taken; in the pair and wall
  dumps the first snapshot with the same timestep (an error when there is none, naming both
  files). Files are read up to that snapshot.
- Particle-particle contacts (pair/gran/local): id1, id2 from the id columns; normal =
  unit(x2 - x1) from the centres (pos columns, else the atoms dump); force on id1 = the dumped
  force (LIGGGHTS' force on id1 from id2, which pushes id1 away from id2: force_normal . normal
  < 0 in compression); force_normal / force_tangential as dumped, else the split of force along
  and across the normal (force = their sum when only they are dumped); contact point as dumped
  (contactPoint), else LIGGGHTS' own formula (x1 r2 + x2 r1) / (r1 + r2), the same point as
  when contactPoint is dumped. Contacts flagged periodic are refused (no periodic LIGGGHTS
  domains). Every dumped row is imported, also those with zero or attractive normal force.
- Wall contacts (wall/gran/local, needs pos): id1 = the particle id (third id column),
  id2 = -1, point = the contact point (cols 1-3), normal = unit(point - centre) (from the
  particle toward the wall), forces on the particle as above.
- Friction: LiggghtsOptions::friction for every contact. Box: LiggghtsOptions::box or the
  bounding box of the walls STL, never BOX BOUNDS (the simulation domain). time = step * timestep.
- Errors: ImportError "FILE:LINE: what" for truncated files, missing columns, non-numeric or
  non-finite fields, row counts differing from NUMBER OF ATOMS/ENTRIES, extra rows, timesteps
  differing between the files, contact ids naming no atom, duplicate atoms or contacts, bad ids,
  coincident centres; "liggghts import: what" for bad options. */
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace importer {

//! A problem in an input file ("FILE:LINE: what is wrong"; LINE 0 when the file cannot be opened)
//! or in the options ("liggghts import: what is wrong").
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
    //! Explicit layout of the pair dump's columns: the keywords given to compute pair/gran/local,
    //! e.g. "pos id force force_normal force_tangential delta contactPoint" (commas or blanks,
    //! any order, history=N for N history values; see ColumnLayout.hpp). "" = detect from K.
    std::string pairColumns;
    std::string wallColumns;     //!< the same for the wall dump (compute wall/gran/local)
    double timestep = 0.0;       //!< DEM time step [s]; Snapshot::time = TIMESTEP * timestep
    double density = 2650.0;     //!< [kg/m^3] used when the atoms dump has neither mass nor density
    snapshot::Vec3 gravity{0, 0, -9.81}; //!< [m/s^2]
};

//! Reads the dumps and returns a validated snapshot (source = "liggghts"). Throws ImportError.
snapshot::Snapshot readLiggghts(const LiggghtsOptions& opts);

//! Bounding box of an ASCII STL: {x0, x1, y0, y1, z0, z1}. Throws ImportError.
std::array<double, 6> readStlBox(const std::string& path);

} // namespace importer
