// SPDX-License-Identifier: MIT
/*! \file VtkWriter.hpp
    \brief Writes the solver's fields as a legacy VTK image (STRUCTURED_POINTS, big-endian binary)
    that ParaView opens directly: cell data density, excess pressure, velocity, solid fraction. */
#pragma once

#include <string>

#include "lbm/LbmSolver.hpp"

namespace lbm {

//! Writes path (throws std::runtime_error if it cannot be written). Lattice units; spacing 1, origin 0,
//! values on cells (cell (i, j, k) spans [i, i+1) ...).
void writeVtk(LbmSolver& solver, const std::string& path);

} // namespace lbm
