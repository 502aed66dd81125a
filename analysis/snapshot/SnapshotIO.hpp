// SPDX-License-Identifier: MIT
/*! \file SnapshotIO.hpp
    \brief Read, write and validate HDF5 snapshots (schema v1, docs/design.md, "Snapshot format"). */
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "snapshot/Snapshot.hpp"

namespace snapshot {

//! Any problem with a snapshot; the message names the file and the dataset (or attribute) at fault.
class SnapshotError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! A contact normal n is accepted as unit when | |n| - 1 | <= this (absolute).
inline constexpr double kUnitNormalTolerance = 1e-6;

//! Largest accepted extent nx, ny or nz of /fluid/field, and largest cell count nx ny nz.
inline constexpr std::int64_t kMaxFieldExtent = 2147483647;
inline constexpr std::int64_t kMaxFieldCells = std::int64_t{1} << 32;

//! Reads and validates a snapshot file. Throws SnapshotError ("FILE: OBJECT: what", OBJECT being
//! the group, dataset or "attribute NAME of GROUP" at fault); never crashes on a malformed file.
//! Checks before HDF5 sees the file: a regular file with the HDF5 signature (offset 0 or a user
//! block at 512, 1024, ...). Then: format == "fluidise-snapshot", schema_version == 1, every group,
//! dataset and attribute of the schema present (/fluid optional, all of it when present; /fluid/field
//! optional inside /fluid, all of it when present, each dataset of the shape its size attribute
//! gives; exactly one of density, mass) with the right type class (float, integer, string), rank and column
//! count, row counts equal within /particles, /contacts and /fluid, stored data present and not
//! implausibly small for the declared shape; then validate(). Float data of any width is converted
//! to double, integers of up to 64 bits to int64.
Snapshot readSnapshot(const std::string& path);

//! Validates then writes atomically: to "PATH.tmp.<pid>" in the same folder, fsync, then rename
//! over PATH; the temporary is removed on any failure (PATH is then untouched). The file format
//! is HDF5 1.8's (checksummed superblock and object headers; readable by HDF5 >= 1.8). Doubles are stored
//! as native double, ids as int64, periodic as int, strings as fixed-length NUL-terminated UTF-8
//! (read: fixed or variable length); empty contact
//! lists as (0) and (0,3) datasets.
void writeSnapshot(const std::string& path, const Snapshot& snap);

//! Checks the invariants of schema v1; \p where prefixes the message (usually the file name):
//! - sizes: every particle array has size() rows, every contact array too, /fluid arrays equal;
//!   exactly one of density and mass when there are particles;
//! - finite time, box, gravity, positions, velocities, contact points, normals, forces, fluid data;
//!   box_min < box_max per axis; radii, densities, masses > 0; friction >= 0; rho_f, nu_f > 0;
//!   dx, dt >= 0; profile_z strictly increasing;
//! - /fluid/field when present: 1 <= nx, ny, nz <= kMaxFieldExtent, nx ny nz <= kMaxFieldCells, arrays of
//!   nx ny nz (x3 for velocity) values, spacing > 0, finite origin, finite values, solid fraction >= 0;
//! - particle ids unique and >= 0 (-1 is the wall id); id1 names a particle, id2 a particle or -1;
//!   no self-contact;
//! - unit normals (kUnitNormalTolerance);
//! - no duplicate contacts: a particle pair is keyed by its unordered ids; a wall contact by
//!   (id1, contact point), as one particle may touch several walls (or one wall at several
//!   points), so only a repeated identical (id1, point) is a duplicate.
void validate(const Snapshot& snap, const std::string& where);

} // namespace snapshot
