// SPDX-License-Identifier: MIT
/*! \file HugePages.hpp
    \brief Transparent huge pages for the large arrays of a snapshot and of the analysis. On the
    project's machines a first touch of fresh memory costs one page fault per 4 kB page, and those
    faults, not the copies, dominated reading the 452 MB bench snapshot (1.4-1.9 s with 4 kB pages,
    0.36 s with 2 MB pages). */
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace snapshot {

//! Asks the kernel for transparent huge pages over the whole 2 MB pages inside [p, p + bytes)
//! (madvise MADV_HUGEPAGE: a hint, ignored where THP is off). Effective before the memory is touched.
inline void adviseHugePages(const void* p, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = (begin + bytes) & ~(kHuge - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

//! v.reserve(n) on fresh storage with the huge-page hint; then fill it with resize, assign or push_back.
template <class T, class A>
void reserveHuge(std::vector<T, A>& v, std::size_t n) {
    if (v.capacity() >= n) return;
    std::vector<T, A> fresh;
    fresh.reserve(n);
    adviseHugePages(fresh.data(), n * sizeof(T));
    fresh.assign(v.begin(), v.end());
    v.swap(fresh);
}

} // namespace snapshot
