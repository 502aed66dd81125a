// SPDX-License-Identifier: MIT
/*! \file SnapshotViews.hpp
    \brief The ParaView views of one snapshot (`fluidise export`): grains, contact network, fluid fields,
    as VTK datasets whose arrays come from the analysis's own objects (ContactNetwork, LayerBinning,
    StableFraction, SlidingIndex, BrokenContacts), so a view and a table never disagree. */
#pragma once

#include <memory>
#include <optional>

#include "LayerBinning.hpp"
#include "export/VtkXml.hpp"
#include "snapshot/Snapshot.hpp"

namespace analysis {

//! Builds, per snapshot (freud style: construct with parameters, compute(snap), then get*()):
//! - particles: one VTK_VERTEX per grain at its centre. Point data: id, radius [m], velocity [m/s],
//!   angular_velocity [rad/s], coordination_number n_c (ContactNetwork: compressive particle-particle
//!   contacts), stable (1 when n_c >= 4, StableFraction's rule), layer (LayerBinning: 1 top .. n_L
//!   bottom, 0 outside the counted slabs; with a reference its slab bounds, as `fluidise analyse`), and
//!   with a reference broken_contacts (BrokenContacts::getBrokenOf: the reference's contacts of the
//!   grain, matched by ids, that are no longer in contact).
//! - contacts: one VTK_LINE per snapshot contact row, from the centre of id1 to the centre of id2
//!   (minimum image on periodic axes, so the line may leave the box), or to the contact point for a
//!   wall contact. Cell data: id1, id2, normal_force f_n = -F_n . n [N] (compression positive),
//!   tangential_force |F_t| [N], network (1 for the contacts the analysis counts: particle-particle with
//!   f_n > 0), wall, sliding_index Si, sliding (Si >= 1 - tolerance), strong (f_n above the mean f_n of
//!   the bed's incidences, SlidingIndex's threshold for the whole-bed group). For rows outside the
//!   network Si is NaN and sliding, strong are 0.
//! - fluid (when the snapshot has /fluid/field): the lattice as image data, point (i, j, k) at the cell
//!   centre origin + dx (i, j, k); point data velocity [m/s], pressure (excess) [Pa], solid_fraction.
class SnapshotViews {
public:
    struct Params {
        LayerBinning::Params layers;  //!< slabs, as for `fluidise analyse`
        double slideTolerance = 1e-3; //!< sliding when Si >= 1 - tolerance
    };

    //! Throws std::invalid_argument on bad layer or sliding parameters.
    explicit SnapshotViews(const Params& params);
    ~SnapshotViews();
    SnapshotViews(const SnapshotViews&) = delete;
    SnapshotViews& operator=(const SnapshotViews&) = delete;

    //! Uses \p ref (kept by reference: it must outlive this object) for the slab bounds and the broken
    //! contacts. Throws std::invalid_argument when its layers cannot be built.
    void setReference(const snapshot::Snapshot& ref);
    //! Builds the views of \p snap. Throws std::invalid_argument on inconsistent input.
    void compute(const snapshot::Snapshot& snap);

    const vtk::UnstructuredGrid& getParticles() const { return particles_; } //!< grains
    const vtk::UnstructuredGrid& getContacts() const { return contacts_; }   //!< contact lines
    const std::optional<vtk::ImageData>& getFluid() const { return fluid_; } //!< fluid fields, if any

private:
    struct Reference;
    Params params_;
    std::unique_ptr<Reference> ref_;
    vtk::UnstructuredGrid particles_, contacts_;
    std::optional<vtk::ImageData> fluid_;
};

//! The fluid fields of a snapshot as VTK image data (x-fastest point order, see SnapshotViews).
vtk::ImageData fluidImage(const snapshot::FluidField& field);

} // namespace analysis
