// SPDX-License-Identifier: MIT
// PSM limits (docs/design.md, "Lattice Boltzmann with partially saturated cells"): eps = 0 reproduces plain BGK/TRT; a plug of eps = 1 stops the flow;
// the weighting B(eps, tau) of Noble & Torczynski (1998); renormalisation of overlapping slots.
#include <gtest/gtest.h>

#include <random>

#include "TestUtil.hpp"

namespace lbm {
namespace {

SolverParams box(CollisionModel m) {
  SolverParams p;
  p.nx = 12;
  p.ny = 10;
  p.nz = 14;
  p.collision = m;
  p.tau = 0.7;
  p.face(Face::XMin).kind = p.face(Face::XMax).kind = BoundaryKind::Wall;
  p.bodyForce[2] = 1e-5;
  return p;
}

void perturb(LbmSolver& s) {
  const Grid& g = s.grid();
  for (std::size_t n = 0; n < g.cells(); ++n)
    s.setCellEquilibrium(n, 1 + 0.01 * std::sin(0.37 * n), Vec3(0.01 * std::cos(0.11 * n), 0.005, -0.003));
}

TEST(Psm, ZeroSolidFractionEverywhereEqualsPlainCollision) {
  // Every cell holds a fixed-solid slot with eps = 0, so every cell takes the PSM path; B = 0 must give
  // the plain collision. Tolerance 1e-14 absolute on O(0.1) populations: round-off only (the vectorised
  // and the PSM path order their floating-point operations differently).
  for (CollisionModel m : {CollisionModel::BGK, CollisionModel::TRT}) {
    LbmSolver plain(box(m)), psm(box(m));
    perturb(plain);
    perturb(psm);
    std::vector<Real> zero(psm.grid().cells(), 0.0);
    psm.setFixedSolid(zero);
    plain.run(20);
    psm.run(20);
    Real diff = 0;
    for (std::size_t k = 0; k < plain.populations().size(); ++k)
      diff = std::max(diff, std::abs(plain.populations()[k] - psm.populations()[k]));
    EXPECT_LT(diff, 1e-14);
    EXPECT_EQ(psm.fixedSolidForce().norm(), 0.0);
  }
}

TEST(Psm, WeightingFunctions) {
  // Noble & Torczynski (1998): B(0) = 0, B(1) = 1, B(eps) < eps inside, monotonic in eps;
  // B(0.3, tau = 1) = 0.3 * 0.5 / (0.7 + 0.5) = 0.125.
  EXPECT_EQ(psmWeight(PsmWeighting::TauDependent, 0.0, 0.6), 0.0);
  EXPECT_EQ(psmWeight(PsmWeighting::TauDependent, 1.0, 0.6), 1.0);
  EXPECT_NEAR(psmWeight(PsmWeighting::TauDependent, 0.3, 1.0), 0.125, 1e-15);
  for (Real e = 0.05; e < 1; e += 0.05) {
    EXPECT_LT(psmWeight(PsmWeighting::TauDependent, e, 0.8), e);
    EXPECT_LT(psmWeight(PsmWeighting::TauDependent, e, 0.8), psmWeight(PsmWeighting::TauDependent, e + 0.05, 0.8));
  }
  EXPECT_NEAR(psmWeight(PsmWeighting::TauDependent, 0.5, 0.6), 0.5 * 0.1 / 0.6, 1e-15);
  EXPECT_EQ(psmWeight(PsmWeighting::SolidFraction, 0.42, 0.6), 0.42);
}

TEST(Psm, AllSolidOperatorsConserveMass) {
  // sum_i Omega^s_i = 0 for every variant (Owen et al. 2011): mass is conserved to round-off in a
  // closed box with a spinning, moving sphere. Tolerance 1e-13 relative (measured drift 7e-15 in 100 steps).
  for (SolidOperator op : {SolidOperator::NobleTorczynski, SolidOperator::Superposition, SolidOperator::SolidEquilibrium}) {
    SolverParams p;
    p.nx = p.ny = p.nz = 14;
    for (auto& f : p.faces) f.kind = BoundaryKind::Wall;
    p.solidOperator = op;
    p.tau = 0.65;
    LbmSolver s(p);
    const Real pos[3] = {7.1, 6.8, 7.3}, vel[3] = {0.01, -0.004, 0.006}, w[3] = {0.0, 0.003, 0.002}, r[1] = {3.3};
    s.setParticles(1, pos, vel, w, r);
    auto mass = [&] { // long double: a plain double sum of Q N values has ~1e-12 relative error itself
      long double m = 0;
      for (Real f : s.populations()) m += f;
      return Real(m);
    };
    const Real m0 = mass();
    s.run(100);
    EXPECT_NEAR(mass() / m0, 1.0, 1e-13) << int(op);
  }
}

TEST(Psm, OverlapRenormalisesWeightsAboveOne) {
  // Two coincident spheres in a uniform stream. Interior cells hold B = 1 + 1, renormalised to 1/2 + 1/2
  // (the single-sphere weight 1); cut cells with 2 B <= 1 keep 2 B. References: symmetry (F_1 = F_2 to
  // round-off, 1e-14 relative) and bounds single <= F_1 + F_2 <= 2 single for the single-sphere force.
  SolverParams p;
  p.nx = p.ny = p.nz = 16;
  p.tau = 0.8;
  const Real pos[6] = {8, 8, 8, 8, 8, 8}, vel[6] = {}, r[2] = {3.5, 3.5};
  LbmSolver two(p), one(p);
  two.initialiseEquilibrium(1.0, Vec3(0.02, 0, 0));
  one.initialiseEquilibrium(1.0, Vec3(0.02, 0, 0));
  two.setParticles(2, pos, vel, nullptr, r);
  one.setParticles(1, pos, vel, nullptr, r);
  two.run(5);
  one.run(5);
  const std::vector<Real>& F = two.particleForces();
  const Real single = one.particleForces()[0];
  EXPECT_GT(single, 0);
  EXPECT_NEAR(F[0], F[3], 1e-14 * std::abs(F[0]));
  EXPECT_GE(F[0] + F[3], single);
  EXPECT_LE(F[0] + F[3], 2 * single);
}

TEST(Psm, MomentFormEqualsTheSumOfTheSolidOperators) {
  // The sweep's cell update (psmCollision: slot sums and the collision's pair parts) against its
  // definition, f_i + (1 - sum B) Delta_i + sum_k B_k Omega^s_i(v_k) with solidOperator() per slot and
  // collisionIncrement(); and the closed-form momentum (solidMomentum) against sum_i Omega^s_i c_i.
  // Random O(0.05) populations, two slots with moving and spinning surface velocities, with and without a
  // body force, all three operators. Tolerance 1e-15 absolute on O(0.05) populations and 1e-15 on the
  // momenta: round-off only (the two forms sum the same terms in another order).
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> pert(-0.01, 0.01), weight(0, 0.6);
  const Relaxation rel = Relaxation::make(CollisionModel::TRT, 0.7, 3.0 / 16);
  for (SolidOperator op : {SolidOperator::NobleTorczynski, SolidOperator::Superposition, SolidOperator::SolidEquilibrium})
    for (int trial = 0; trial < 20; ++trial) {
      Pops f;
      equilibria(1.02, 0.03, -0.01, 0.02, f);
      for (Real& x : f) x += pert(rng) * x;
      const Real F[3] = {trial % 2 ? 1e-4 : 0.0, trial % 2 ? -2e-5 : 0.0, trial % 2 ? 3e-5 : 0.0};
      Real rho, j[3];
      moments(f, rho, j[0], j[1], j[2]);
      const Real u[3] = {(j[0] + 0.5 * F[0]) / rho, (j[1] + 0.5 * F[1]) / rho, (j[2] + 0.5 * F[2]) / rho};
      const Real B[2] = {weight(rng), weight(rng)};
      const Real v[2][3] = {{pert(rng), pert(rng), pert(rng)}, {pert(rng), pert(rng), pert(rng)}};
      Pops delta, feqU, reference;
      collisionIncrement(rel, f, rho, u[0], u[1], u[2], F[0], F[1], F[2], delta);
      equilibria(rho, u[0], u[1], u[2], feqU);
      for (int i = 0; i < d3q19::Q; ++i) reference[i] = f[i] + (1 - B[0] - B[1]) * delta[i];
      SlotSums<Real> m;
      for (int k = 0; k < 2; ++k) {
        Pops omS;
        solidOperator(op, f, feqU, rho, v[k][0], v[k][1], v[k][2], rel.omegaPlus, omS);
        Real M[3] = {0, 0, 0};
        for (int i = 0; i < d3q19::Q; ++i) {
          reference[i] += B[k] * omS[i];
          for (int a = 0; a < 3; ++a) M[a] += omS[i] * d3q19::c[i][a];
        }
        for (int a = 0; a < 3; ++a) {
          Real closed = 0;
          if (op == SolidOperator::NobleTorczynski) closed = solidMomentum<SolidOperator::NobleTorczynski>(rho, u[a], j[a], v[k][a], rel.omegaPlus);
          if (op == SolidOperator::Superposition) closed = solidMomentum<SolidOperator::Superposition>(rho, u[a], j[a], v[k][a], rel.omegaPlus);
          if (op == SolidOperator::SolidEquilibrium) closed = solidMomentum<SolidOperator::SolidEquilibrium>(rho, u[a], j[a], v[k][a], rel.omegaPlus);
          EXPECT_NEAR(closed, M[a], 1e-15) << int(op);
        }
        m.add(B[k], v[k][0], v[k][1], v[k][2]);
      }
      Pops post;
      const Real fluid = 1 - (B[0] + B[1]);
      if (op == SolidOperator::NobleTorczynski)
        psmCollision<SolidOperator::NobleTorczynski, true>(rel, f, rho, u[0], u[1], u[2], F[0], F[1], F[2], fluid, m, post);
      if (op == SolidOperator::Superposition)
        psmCollision<SolidOperator::Superposition, true>(rel, f, rho, u[0], u[1], u[2], F[0], F[1], F[2], fluid, m, post);
      if (op == SolidOperator::SolidEquilibrium)
        psmCollision<SolidOperator::SolidEquilibrium, true>(rel, f, rho, u[0], u[1], u[2], F[0], F[1], F[2], fluid, m, post);
      for (int i = 0; i < d3q19::Q; ++i) EXPECT_NEAR(post[i], reference[i], 1e-15) << int(op) << " i=" << i;
    }
}

} // namespace
} // namespace lbm
