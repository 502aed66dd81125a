// SPDX-License-Identifier: MIT
/*! \file SnapshotSchema.hpp
    \brief Names of the groups, datasets and attributes of the HDF5 snapshot, schema version 1.
    The single source of truth for the format (docs/design.md, "Snapshot format"). */
#pragma once

namespace snapshot::schema {

inline constexpr int kVersion = 1;
inline constexpr const char* kFormat = "fluidise-snapshot";

// root attributes
inline constexpr const char* kAttrFormat = "format";
inline constexpr const char* kAttrVersion = "schema_version";
inline constexpr const char* kAttrTime = "time";     // [s]
inline constexpr const char* kAttrStep = "step";
inline constexpr const char* kAttrSource = "source";

// /domain attributes
inline constexpr const char* kDomain = "/domain";
inline constexpr const char* kAttrBoxMin = "box_min";   // [m] (3)
inline constexpr const char* kAttrBoxMax = "box_max";   // [m] (3)
inline constexpr const char* kAttrGravity = "gravity";  // [m/s^2] (3)
inline constexpr const char* kAttrPeriodic = "periodic"; // 0/1 (3)

// /particles datasets
inline constexpr const char* kParticles = "/particles";
inline constexpr const char* kId = "id";                           // (N) int64
inline constexpr const char* kPosition = "position";               // (N,3) [m]
inline constexpr const char* kRadius = "radius";                   // (N) [m]
inline constexpr const char* kVelocity = "velocity";               // (N,3) [m/s]
inline constexpr const char* kAngularVelocity = "angular_velocity"; // (N,3) [rad/s]
inline constexpr const char* kDensity = "density";                 // (N) [kg/m^3], or
inline constexpr const char* kMass = "mass";                       // (N) [kg]

// /contacts datasets
inline constexpr const char* kContacts = "/contacts";
inline constexpr const char* kId1 = "id1";                          // (M) int64
inline constexpr const char* kId2 = "id2";                          // (M) int64, -1 = wall
inline constexpr const char* kPoint = "point";                      // (M,3) [m]
inline constexpr const char* kNormal = "normal";                    // (M,3) unit, 1 -> 2
inline constexpr const char* kForceNormal = "force_normal";         // (M,3) [N] on id1
inline constexpr const char* kForceTangential = "force_tangential"; // (M,3) [N] on id1
inline constexpr const char* kFriction = "friction";                // (M) [-]

// /fluid (optional)
inline constexpr const char* kFluid = "/fluid";
inline constexpr const char* kProfileZ = "profile_z";                   // (K) [m]
inline constexpr const char* kPressure = "pressure";                    // (K) [Pa] excess
inline constexpr const char* kDischargeVelocity = "discharge_velocity"; // (K) [m/s]
inline constexpr const char* kAttrRhoF = "rho_f";                       // [kg/m^3]
inline constexpr const char* kAttrNuF = "nu_f";                         // [m^2/s]
inline constexpr const char* kAttrInletPressure = "inlet_pressure";     // [Pa]
inline constexpr const char* kAttrOutletPressure = "outlet_pressure";   // [Pa]
inline constexpr const char* kAttrDx = "dx";                            // [m]
inline constexpr const char* kAttrDt = "dt";                            // [s]

// /fluid/field (optional inside /fluid): 3D fields on the lattice, float32, deflate-compressed
inline constexpr const char* kField = "field";                          // the group, child of /fluid
inline constexpr const char* kFieldPath = "/fluid/field";
inline constexpr const char* kAttrOrigin = "origin";                    // [m] (3) centre of cell (0,0,0)
inline constexpr const char* kAttrSpacing = "spacing";                  // [m] scalar
inline constexpr const char* kAttrSize = "size";                        // (3) integer nx, ny, nz
inline constexpr const char* kFieldVelocity = "velocity";               // (nx,ny,nz,3) [m/s]
inline constexpr const char* kFieldPressure = "pressure";               // (nx,ny,nz) [Pa] excess
inline constexpr const char* kFieldSolidFraction = "solid_fraction";    // (nx,ny,nz) [-]

} // namespace snapshot::schema
