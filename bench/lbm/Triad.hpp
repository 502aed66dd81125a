// SPDX-License-Identifier: MIT
/*! \file Triad.hpp
    \brief STREAM-like triad a = b + s c with non-temporal stores: the attainable memory bandwidth that
    bounds a streaming LBM sweep (each element moves 24 B: two loads, one streaming store). */
#pragma once

#include <cstddef>

namespace lbm::bench {

//! Best-of-reps bandwidth in bytes/s of the triad over three arrays of n doubles each, with the
//! current OpenMP thread count.
double triadBandwidth(std::size_t n, int reps);

} // namespace lbm::bench
