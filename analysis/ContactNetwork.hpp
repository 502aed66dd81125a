// SPDX-License-Identifier: MIT
/*! \file ContactNetwork.hpp
    \brief The particle-particle contact network of one snapshot in CSR form, built once and shared
    by every metric (freud NeighborList style). */
#pragma once

#include <cstdint>
#include <vector>

#include "snapshot/Snapshot.hpp"

namespace analysis {

//! Contacts of one snapshot that the metrics use (docs/design.md, "Metric conventions"): particle-particle
//! contacts with a positive (compressive) normal force, fn = -F_n . n > 0 with F_n the normal force
//! on id1 and n the unit normal from id1 to id2. Wall contacts and contacts carrying no or a tensile
//! normal force are dropped. Incidences are stored per particle in CSR form (offsets + contact ids).
//! The network keeps a pointer to the snapshot it was built from: the snapshot must outlive it.
class ContactNetwork {
public:
    //! Builds the network. Throws std::invalid_argument when a contact names an unknown particle id.
    explicit ContactNetwork(const snapshot::Snapshot& snap);

    const snapshot::Snapshot& snapshot() const { return *snap_; } //!< the source snapshot
    std::size_t numParticles() const { return offsets_.size() - 1; } //!< N_p
    std::size_t numContacts() const { return source_.size(); }       //!< kept contacts N_c
    std::size_t numWallContacts() const { return numWall_; }         //!< dropped particle-wall contacts

    //! n_c(p): number of kept contacts of particle index p.
    std::uint32_t count(std::size_t p) const { return offsets_[p + 1] - offsets_[p]; }
    //! Kept-contact indices incident to particle p: [begin(p), end(p)).
    const std::uint32_t* begin(std::size_t p) const { return incident_.data() + offsets_[p]; }
    const std::uint32_t* end(std::size_t p) const { return incident_.data() + offsets_[p + 1]; }

    std::uint32_t first(std::size_t k) const { return i_[k]; }       //!< particle index of id1
    std::uint32_t second(std::size_t k) const { return j_[k]; }      //!< particle index of id2
    std::size_t source(std::size_t k) const { return source_[k]; }   //!< row in snapshot().contacts
    double normalForce(std::size_t k) const { return fn_[k]; }       //!< fn = -F_n . n > 0 [N]
    double tangentialForce(std::size_t k) const { return ft_[k]; }   //!< |F_t| [N]

    //! Force exerted on particle p (one of the two of contact k), total normal + tangential [N].
    snapshot::Vec3 forceOn(std::size_t k, std::size_t p) const;
    //! Branch vector x_c - x_p from particle p to the contact point, minimum image on periodic axes [m].
    snapshot::Vec3 branch(std::size_t k, std::size_t p) const;

    //! The CSR arrays themselves (for zero-copy views): offsets (N_p + 1), incident contacts (2 N_c),
    //! the particle indices of each kept contact, its snapshot row and its force magnitudes [N].
    const std::vector<std::uint32_t>& offsets() const { return offsets_; }
    const std::vector<std::uint32_t>& incident() const { return incident_; }
    const std::vector<std::uint32_t>& firsts() const { return i_; }
    const std::vector<std::uint32_t>& seconds() const { return j_; }
    const std::vector<std::uint32_t>& sources() const { return source_; }
    const std::vector<double>& normalForces() const { return fn_; }
    const std::vector<double>& tangentialForces() const { return ft_; }

    //! Particle index of an id, or -1 when the snapshot has no such particle.
    std::int64_t indexOf(std::int64_t id) const;
    //! True when particles of indices a and b share a kept contact.
    bool connected(std::size_t a, std::size_t b) const;

private:
    const snapshot::Snapshot* snap_;
    std::vector<std::uint32_t> offsets_;  //!< N_p + 1 CSR offsets into incident_
    std::vector<std::uint32_t> incident_; //!< 2 N_c kept-contact indices, grouped by particle
    std::vector<std::uint32_t> i_, j_;    //!< particle indices of each kept contact
    std::vector<std::uint32_t> source_;   //!< snapshot contact row of each kept contact
    std::vector<double> fn_, ft_;         //!< normal and tangential force magnitudes
    std::size_t numWall_ = 0;
    // id -> index: a dense table when the ids span <= 4 N values, otherwise a sorted (id, index) list
    std::int64_t idMin_ = 0;
    std::vector<std::int32_t> dense_;
    std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_;
};

//! Compressive normal force of snapshot contact row \p c, fn = -F_n . n [N] (positive in compression;
//! F_n the normal force on id1, n the unit normal from id1 to id2). The network keeps the
//! particle-particle rows with fn > 0.
double compressiveNormalForce(const snapshot::Contacts& contacts, std::size_t c);

//! Minimum-image difference a - b on the periodic axes of \p domain.
snapshot::Vec3 minimumImage(const snapshot::Vec3& a, const snapshot::Vec3& b, const snapshot::Domain& domain);

} // namespace analysis
