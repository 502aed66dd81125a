// SPDX-License-Identifier: MIT
// ContactNetwork: which contacts are kept, CSR incidences, id lookup, minimum image.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ContactNetwork.hpp"
#include "Fixtures.hpp"

using analysis::ContactNetwork;

// Reference: the hand network's construction (Fixtures.hpp): 7 kept contacts, 1 wall contact dropped,
// one tensile and one zero-force contact dropped. Counts are exact integers.
TEST(ContactNetwork, KeepsCompressiveParticleParticleContactsOnly) {
    const auto s = fixtures::makeHandNetwork();
    const ContactNetwork net(s);
    EXPECT_EQ(net.numParticles(), 6u);
    EXPECT_EQ(net.numContacts(), 7u);
    EXPECT_EQ(net.numWallContacts(), 1u);
    const unsigned expected[6] = {1, 4, 2, 2, 4, 1};
    for (std::size_t p = 0; p < 6; ++p) EXPECT_EQ(net.count(p), expected[p]) << "particle " << p;
    // every incidence of p names a contact with p as one of its two ends
    for (std::size_t p = 0; p < 6; ++p)
        for (const auto* k = net.begin(p); k != net.end(p); ++k)
            EXPECT_TRUE(net.first(*k) == p || net.second(*k) == p);
    EXPECT_TRUE(net.connected(1, 4));
    EXPECT_TRUE(net.connected(4, 1));
    EXPECT_FALSE(net.connected(0, 3)); // tensile contact dropped
    EXPECT_FALSE(net.connected(0, 4)); // zero normal force dropped
}

// Reference: ids 10..15 map to indices 0..5; sparse ids take the sorted-lookup path. Exact.
TEST(ContactNetwork, LooksUpDenseAndSparseIds) {
    auto s = fixtures::makeHandNetwork();
    const ContactNetwork dense(s);
    EXPECT_EQ(dense.indexOf(13), 3);
    EXPECT_EQ(dense.indexOf(9), -1);
    EXPECT_EQ(dense.indexOf(16), -1);
    for (auto& id : s.particles.id) id = id * 1000003;
    for (auto& id : s.contacts.id1) id = id * 1000003;
    for (auto& id : s.contacts.id2) id = id < 0 ? id : id * 1000003;
    const ContactNetwork sparse(s);
    EXPECT_EQ(sparse.indexOf(13 * 1000003), 3);
    EXPECT_EQ(sparse.indexOf(13), -1);
    EXPECT_EQ(sparse.numContacts(), 7u);
    EXPECT_TRUE(sparse.connected(1, 3));
}

// Reference: a contact naming an id absent from /particles is an input error, never a crash.
TEST(ContactNetwork, RejectsUnknownIds) {
    auto s = fixtures::makeHandNetwork();
    s.contacts.id2[0] = 99;
    EXPECT_THROW(ContactNetwork{s}, std::invalid_argument);
}

// Reference: forces are stored on id1 (docs/design.md, "Snapshot format"); id2 feels the opposite force. Exact.
TEST(ContactNetwork, ForceOnSecondParticleIsOpposite) {
    const auto s = fixtures::makeHandNetwork();
    const ContactNetwork net(s);
    const auto k = *net.begin(0); // c0, P0-P1, normal +x, fn 1
    const auto f0 = net.forceOn(k, 0), f1 = net.forceOn(k, 1);
    EXPECT_EQ(f0[0], -1.0);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(f1[i], -f0[i]);
    EXPECT_EQ(net.normalForce(k), 1.0);
    EXPECT_DOUBLE_EQ(net.tangentialForce(k), 0.5); // Si 1 * mu 0.5 * fn 1; 4-ulp tolerance
}

// Reference: on a periodic axis of length L the branch vector is the minimum image, |d| <= L/2.
// Geometry of the chosen values is exact in binary (L = 4, points 0.25 and 3.75): exact comparison.
TEST(ContactNetwork, BranchUsesMinimumImage) {
    snapshot::Domain d;
    d.boxMin = {0, 0, 0};
    d.boxMax = {4, 4, 4};
    d.periodic = {true, false, false};
    const auto v = analysis::minimumImage({3.75, 1, 1}, {0.25, 0, 0}, d);
    EXPECT_EQ(v[0], -0.5);
    EXPECT_EQ(v[1], 1.0);
    // a periodic sc lattice: the contact across the cell face has a branch of length r
    const auto s = fixtures::makeLattice(fixtures::Lattice::SC, 3, 2, 0.5, true);
    const ContactNetwork net(s);
    for (std::size_t p = 0; p < net.numParticles(); ++p)
        for (const auto* k = net.begin(p); k != net.end(p); ++k) {
            const auto b = net.branch(*k, p);
            EXPECT_NEAR(std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]), 0.5, 1e-12); // rounding of x +- L
        }
}
