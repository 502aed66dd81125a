// SPDX-License-Identifier: MIT
/*! \file Guards.hpp
    \brief Run-time checks of a step: non-finite populations and the Mach number. */
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "lbm/Grid.hpp"
#include "lbm/Real.hpp"

namespace lbm {

//! Thrown when a step produced an unusable state (non-finite population, Mach above the limit).
class SolverError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

//! Describes the first non-finite population of f (Q x N, SoA) as "population f_i at cell (x, y, z)";
//! returns an empty string if all are finite.
std::string findNonFinite(const Grid& grid, const Real* f);

//! Message for a step whose sweep saw a non-finite density: names the step, the cell and the field.
std::string nonFiniteMessage(std::uint64_t step, const std::string& where);

} // namespace lbm
