// SPDX-License-Identifier: MIT
/*! \file SnapshotArrays.hpp
    \brief Builds a schema-v1 Snapshot from flat arrays (as NumPy hands them over), checking every length. */
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace yade_engine {

//! A read-only view of a contiguous array: \p n rows of \p width values.
template <class T>
struct ArrayView {
    const T* data = nullptr;
    std::size_t rows = 0;
    std::size_t width = 1;
};

//! Everything a YADE script gathers for one snapshot; row-major (N,3) arrays for vectors, SI units.
struct SnapshotArrays {
    double time = 0;
    std::int64_t step = 0;
    std::string source = "yade";
    snapshot::Domain domain;
    ArrayView<std::int64_t> id;
    ArrayView<double> position, radius, velocity, angularVelocity, mass;
    ArrayView<std::int64_t> id1, id2;
    ArrayView<double> point, normal, forceNormal, forceTangential, friction;
    std::optional<snapshot::Fluid> fluid; //!< the coupled fluid's slice profile, when an engine is attached
};

//! Copies the arrays into a Snapshot; throws std::invalid_argument naming the array whose shape is wrong.
snapshot::Snapshot toSnapshot(const SnapshotArrays& a);

} // namespace yade_engine
