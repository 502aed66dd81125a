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
void triad(double* a, const double* b, const double* c, double s, std::size_t lo, std::size_t hi) {
#if defined(__AVX__)
  const __m256d vs = _mm256_set1_pd(s);
  std::size_t i = lo;
  for (; i < hi && (reinterpret_cast<std::uintptr_t>(a + i) & 31u); ++i) a[i] = b[i] + s * c[i];
  for (; i + 4 <= hi; i += 4)
    _mm256_stream_pd(a + i, _mm256_add_pd(_mm256_loadu_pd(b + i), _mm256_mul_pd(vs, _mm256_loadu_pd(c + i))));
  for (; i < hi; ++i) a[i] = b[i] + s * c[i];
#else
  for (std::size_t i = lo; i < hi; ++i) a[i] = b[i] + s * c[i];
#endif
}
} // namespace

double triadBandwidth(std::size_t n, int reps) {
  detail::AlignedVector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i) { // first touch by the thread that streams it
    a[i] = 0;
    b[i] = 1;
    c[i] = 2;
  }
  double best = 0;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel
    {
      const std::size_t T = omp_get_num_threads(), t = omp_get_thread_num();
      triad(a.data(), b.data(), c.data(), 0.5, n * t / T, n * (t + 1) / T);
      detail::streamingFence();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, 24.0 * n / s);
  }
  return best;
}

} // namespace lbm::bench
