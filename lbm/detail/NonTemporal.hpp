// SPDX-License-Identifier: MIT
/*! \file NonTemporal.hpp
    \brief Copy with non-temporal (streaming) stores, so that writing the destination population
    array costs no read-for-ownership traffic (304 B per cell update instead of 456 B). */
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__AVX__) || defined(__AVX512F__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lbm::detail {

//! dst[0..n) = src[0..n) with streaming stores where the target is aligned (whole 64 B lines with
//! AVX-512); src may be unaligned.
inline void streamingCopy(double* dst, const double* src, std::size_t n) {
#if defined(__AVX512F__)
  std::size_t k = 0;
  while (k < n && (reinterpret_cast<std::uintptr_t>(dst + k) & 63u) != 0) { dst[k] = src[k]; ++k; }
  for (; k + 8 <= n; k += 8) _mm512_stream_pd(dst + k, _mm512_loadu_pd(src + k));
  for (; k < n; ++k) dst[k] = src[k];
#elif defined(__AVX__)
  std::size_t k = 0;
  while (k < n && (reinterpret_cast<std::uintptr_t>(dst + k) & 31u) != 0) { dst[k] = src[k]; ++k; }
  for (; k + 4 <= n; k += 4) _mm256_stream_pd(dst + k, _mm256_loadu_pd(src + k));
  for (; k < n; ++k) dst[k] = src[k];
#elif defined(__SSE2__)
  std::size_t k = 0;
  if (k < n && (reinterpret_cast<std::uintptr_t>(dst) & 15u) != 0) { dst[0] = src[0]; k = 1; }
  for (; k + 2 <= n; k += 2) _mm_stream_pd(dst + k, _mm_loadu_pd(src + k));
  for (; k < n; ++k) dst[k] = src[k];
#else
  std::memcpy(dst, src, n * sizeof(double));
#endif
}

//! Orders preceding streaming stores before later loads/stores of other threads.
inline void streamingFence() {
#if defined(__SSE2__) || defined(__AVX__)
  _mm_sfence();
#endif
}

} // namespace lbm::detail
