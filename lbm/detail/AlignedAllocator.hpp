// SPDX-License-Identifier: MIT
/*! \file AlignedAllocator.hpp
    \brief 64-byte aligned std::vector storage (cache-line and AVX-512 aligned population rows). */
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace lbm::detail {

//! Minimal allocator returning 64-byte aligned memory.
template <class T> struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U> AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = ((n * sizeof(T) + 63) / 64) * 64;
    void* p = std::aligned_alloc(64, bytes == 0 ? 64 : bytes);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U> bool operator==(const AlignedAllocator<U>&) const { return true; }
  template <class U> bool operator!=(const AlignedAllocator<U>&) const { return false; }
};

template <class T> using AlignedVector = std::vector<T, AlignedAllocator<T>>;

} // namespace lbm::detail
