// SPDX-License-Identifier: MIT
/*! \file Triad.hpp
    \brief STREAM-like triad a = b + s c with non-temporal stores (AVX-512 where the build targets it):
    the attainable memory bandwidth that bounds a streaming LBM sweep. Counted as STREAM does, 24 B per
    element (two loads, one store; the streaming store needs no read for ownership). */
#pragma once

#include <cstddef>

namespace lbm::bench {

//! Best-of-reps bandwidth in bytes/s of the triad over three 64-byte aligned arrays of n doubles each,
//! with the current OpenMP thread count.
double triadBandwidth(std::size_t n, int reps);

} // namespace lbm::bench
