// SPDX-License-Identifier: MIT
/*! \file SnapshotIO.hpp
    \brief Read, write and validate HDF5 snapshots (schema v1, DESIGN.md "Snapshot format"). */
#pragma once

#include <stdexcept>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace snapshot {

//! Any problem with a snapshot; the message names the file and the dataset (or attribute) at fault.
class SnapshotError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! Reads and validates a snapshot file. Throws SnapshotError; never crashes on a malformed file.
Snapshot readSnapshot(const std::string& path);

//! Validates then writes atomically (to a temporary name in the same folder, then rename).
void writeSnapshot(const std::string& path, const Snapshot& snap);

//! Checks sizes, finiteness, unit normals, ids (unique, contacts naming known particles, no duplicate
//! contact pairs), positive radii and masses. \p where prefixes the message (usually the file name).
void validate(const Snapshot& snap, const std::string& where);

} // namespace snapshot
