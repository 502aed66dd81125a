// SPDX-License-Identifier: MIT
#include "Triad.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <omp.h>

#include "lbm/detail/AlignedAllocator.hpp"
#include "lbm/detail/NonTemporal.hpp"

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace lbm::bench {

namespace {
//! a[lo, hi) = b + s c with non-temporal stores of the widest vector the build targets; lo is a multiple
//! of 8 (64 B), so every streamed store fills whole cache lines.
void triad(double* a, const double* b, const double* c, double s, std::size_t lo, std::size_t hi) {
  std::size_t i = lo;
#if defined(__AVX512F__)
  const __m512d vs = _mm512_set1_pd(s);
  for (; i + 8 <= hi; i += 8)
    _mm512_stream_pd(a + i, _mm512_fmadd_pd(vs, _mm512_load_pd(c + i), _mm512_load_pd(b + i)));
#elif defined(__AVX__)
  const __m256d vs = _mm256_set1_pd(s);
  for (; i + 4 <= hi; i += 4)
    _mm256_stream_pd(a + i, _mm256_add_pd(_mm256_load_pd(b + i), _mm256_mul_pd(vs, _mm256_load_pd(c + i))));
#endif
  for (; i < hi; ++i) a[i] = b[i] + s * c[i];
}
} // namespace

double triadBandwidth(std::size_t n, int reps) {
  n = n / 8 * 8;
  detail::AlignedVector<double> a(n), b(n), c(n);
  // Static 64-byte aligned chunks, the same for the first touch and the timed loop (each thread streams
  // the pages it placed).
  auto chunk = [n](std::size_t t, std::size_t T) { return n / 8 * t / T * 8; };
#pragma omp parallel
  {
    const std::size_t T = omp_get_num_threads(), t = omp_get_thread_num();
    for (std::size_t i = chunk(t, T); i < chunk(t + 1, T); ++i) {
      a[i] = 0;
      b[i] = 1;
      c[i] = 2;
    }
  }
  double best = 0;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel
    {
      const std::size_t T = omp_get_num_threads(), t = omp_get_thread_num();
      triad(a.data(), b.data(), c.data(), 0.5, chunk(t, T), chunk(t + 1, T));
      detail::streamingFence();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, 24.0 * n / s);
  }
  return best;
}

} // namespace lbm::bench
