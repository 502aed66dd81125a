// SPDX-License-Identifier: MIT
// Coupler without YADE: one sphere; buoyancy, force sign and SI units, sub-cycling, guards, resume.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/LbmSolver.hpp"
#include "lbm/Units.hpp"
#include "yade_engine/Coupler.hpp"

using namespace yade_engine;
using ::testing::HasSubstr;

namespace {

constexpr double kPi = 3.14159265358979323846;

//! 16 mm periodic cube at 0.5 mm cells (32^3), water, tau 0.8 -> dt = 0.025 s.
CouplerParams periodicBox() {
    CouplerParams p;
    p.boxMin = {0, 0, 0};
    p.boxMax = {0.016, 0.016, 0.016};
    p.dx = 0.5e-3;
    p.tau = 0.8;
    p.boundary = {AxisBoundary::Periodic, AxisBoundary::Periodic, AxisBoundary::Periodic};
    return p;
}

struct OneSphere {
    double pos[3] = {0.008, 0.008, 0.008};
    double vel[3] = {0, 0, 0};
    double ang[3] = {0, 0, 0};
    double radius = 2e-3;
};

} // namespace

TEST(Coupler, StillFluidGivesExactlyTheBuoyancy) {
    // Reference: Archimedes, F = -rho_f V g. Fluid and sphere at rest: the PSM operator vanishes
    // identically (f = feq at rest), so only round-off may differ: tolerance 1e-12 relative.
    CouplerParams p = periodicBox();
    p.boundary = {AxisBoundary::Walls, AxisBoundary::Walls, AxisBoundary::Walls};
    p.gravity = {0, 0, -9.81};
    Coupler c(p);
    OneSphere s;
    c.step(1, s.pos, s.vel, s.ang, &s.radius, 3);
    const double expected = 1000.0 * 4.0 / 3.0 * kPi * std::pow(s.radius, 3) * 9.81;
    EXPECT_NEAR(c.forces()[2], expected, 1e-12 * expected);
    EXPECT_NEAR(c.forces()[0], 0.0, 1e-12 * expected);
    EXPECT_NEAR(c.forces()[1], 0.0, 1e-12 * expected);
}

TEST(Coupler, DragIsDownstreamAndConvertedWithRhoDx4OverDt2) {
    // Reference: the lattice solver run directly with the same lattice parameters; the SI force must be
    // F_lattice rho_f dx^4 / dt^2 (docs/design.md, "Units and the converter"). Same arithmetic on both
    // sides: tolerance 1e-12 relative.
    CouplerParams p = periodicBox();
    p.gravity = {0, 0, 0};
    p.bodyAcceleration = {1e-4, 0, 0};
    Coupler c(p);
    OneSphere s;
    c.step(1, s.pos, s.vel, s.ang, &s.radius, 30);
    EXPECT_GT(c.forces()[0], 0.0) << "a fixed sphere in a stream along +x must be dragged along +x";

    const lbm::Units u = lbm::Units::fromViscosity(p.dx, p.nuF, p.tau, p.rhoF);
    EXPECT_DOUBLE_EQ(c.dtLbm(), 0.3 * p.dx * p.dx / (3 * p.nuF));
    lbm::SolverParams sp;
    sp.nx = sp.ny = sp.nz = 32;
    sp.tau = p.tau;
    sp.bodyForce[0] = u.forceDensityToLattice(p.rhoF * 1e-4);
    lbm::LbmSolver solver(sp);
    const double lp[3] = {16, 16, 16}, lv[3] = {0, 0, 0}, lw[3] = {0, 0, 0}, lr = 4;
    solver.setParticles(1, lp, lv, lw, &lr);
    solver.run(30);
    const double fLattice = solver.particleForces()[0];
    const double fSI = fLattice * p.rhoF * std::pow(p.dx, 4) / (c.dtLbm() * c.dtLbm());
    EXPECT_NEAR(c.forces()[0], fSI, 1e-12 * std::abs(fSI));
}

TEST(Coupler, SubstepsRoundAndNeverLengthenTheDemStep) {
    Coupler c(periodicBox()); // dt_LBM = 0.025 s
    EXPECT_EQ(c.substeps(0.025 / 400), 400);
    EXPECT_EQ(c.substeps(0.025 / 399.6), 400);  // rounds to 400: dt_LBM/400 is shorter than asked
    EXPECT_EQ(c.substeps(0.025 / 400.3), 401);  // round gives 400, which would lengthen the step: 401
    EXPECT_EQ(c.substeps(0.025), 1);
    try {
        c.substeps(0.06);
        FAIL() << "n_sub = 0 must be refused";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("lower O.dt"));
    }
}

TEST(Coupler, RefusesBadParameters) {
    CouplerParams p = periodicBox();
    p.tau = 0.5;
    EXPECT_THROW({ Coupler c(p); }, std::invalid_argument);
    p = periodicBox();
    p.boxMax[1] = 0.01601; // not a multiple of dx
    try {
        Coupler c(p);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("not a multiple of resolution"));
    }
    p = periodicBox();
    p.boundary[0] = AxisBoundary::Pressure;
    EXPECT_THROW({ Coupler c(p); }, std::invalid_argument);
    EXPECT_THROW(axisBoundaryFromString("wal"), std::invalid_argument);
}

TEST(Coupler, ParticleEscapingTheBoxStopsTheRun) {
    CouplerParams p = periodicBox();
    p.boundary = {AxisBoundary::Walls, AxisBoundary::Walls, AxisBoundary::Pressure};
    Coupler c(p);
    OneSphere s;
    s.pos[2] = 0.0165; // above the outlet
    try {
        c.step(1, s.pos, s.vel, s.ang, &s.radius);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("escaped the fluid box"));
    }
}

TEST(Coupler, StateRestoresTheRunBitIdentically) {
    // Reference: an unbroken run. The state holds every population and the step count, so the resumed
    // run must be bit-identical (tolerance 0).
    CouplerParams p = periodicBox();
    p.bodyAcceleration = {1e-4, 0, 0};
    OneSphere s;
    Coupler a(p);
    a.step(1, s.pos, s.vel, s.ang, &s.radius, 10);
    const std::vector<double> saved = a.state();
    a.step(1, s.pos, s.vel, s.ang, &s.radius, 5);

    Coupler b(p);
    b.setState(saved);
    b.step(1, s.pos, s.vel, s.ang, &s.radius, 5);
    EXPECT_EQ(a.lbmStep(), b.lbmStep());
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.forces()[k], b.forces()[k]);
}

TEST(Coupler, FluidProfileIsInSI) {
    // A column with an imposed excess pressure drop and no grains: the inlet/outlet values come back
    // unchanged and every slice lies inside the box (profile z in m, increasing).
    CouplerParams p = periodicBox();
    p.boundary = {AxisBoundary::Walls, AxisBoundary::Walls, AxisBoundary::Pressure};
    p.inletPressure = 1e-3;
    p.outletPressure = 0;
    Coupler c(p);
    c.step(0, nullptr, nullptr, nullptr, nullptr, 2);
    const snapshot::Fluid f = c.fluidProfile();
    ASSERT_EQ(f.profileZ.size(), 32u);
    EXPECT_DOUBLE_EQ(f.profileZ.front(), 0.25e-3);
    EXPECT_DOUBLE_EQ(f.inletPressure, 1e-3);
    EXPECT_DOUBLE_EQ(f.dt, c.dtLbm());
    EXPECT_GT(f.pressure.front(), f.pressure.back());
}

TEST(Coupler, SeepageMomentumBalanceInsideAndAboveTheForcedLayers) {
    // Reference: momentum balance. Fully periodic column (16 x 16 x 24 cells of 0.5 mm, no walls), a fixed
    // sphere, seepage G over the lowest 6 mm. The only momentum input is G on the fluid of the forced
    // layers, plus V_p G on a sphere whose centre lies in them; the sphere is the only sink. At steady
    // state its force is therefore G A H (A H = volume of the forced layers) whether the sphere sits inside
    // the layers (lattice share G (A H - sum B) + G sum B) or above them (lattice share G A H, nothing
    // added). Tolerance 1e-3: the unconverged tail after 2500 steps (relaxation ~230 steps, e^-10) and
    // the Mach 0.1 compressibility of the transient.
    CouplerParams p = periodicBox();
    p.boxMax = {0.008, 0.008, 0.012};
    p.gravity = {0, 0, 0};
    const double G = 0.1, A = 0.008 * 0.008, H = 0.006; // Pa/m; lattice velocity ~0.015
    for (const double zc : {0.003, 0.009}) {
        Coupler c(p);
        c.setSeepage(G, 0.0, H);
        EXPECT_DOUBLE_EQ(c.seepage()[2], H);
        OneSphere s;
        s.pos[2] = zc;
        c.step(1, s.pos, s.vel, s.ang, &s.radius, 2500);
        EXPECT_NEAR(c.forces()[2] / (G * A * H), 1.0, 1e-3) << "sphere at z = " << zc;
        EXPECT_NEAR(c.forces()[0] / (G * A * H), 0.0, 1e-6);
        // Excess pressure: the whole drop G H appears between the bottom and the top slice (periodic
        // lattice pressure); 2 %: the lattice pressure differs between the two end slices by its small
        // gradient over one cell.
        const snapshot::Fluid f = c.fluidProfile();
        EXPECT_NEAR((f.pressure.front() - f.pressure.back()) / (G * H), 1.0, 0.02);
        // The discharge per slice (Coupler::throughput, lbm::SliceProfiles::throughput): the same in every
        // slice of the steady flow (mass conservation; 1e-3, the same unconverged tail), the sphere's
        // slices included, where the fluid-fraction-weighted discharge velocity is lower; and in m/s: in the
        // slices clear of the sphere it equals the discharge velocity to rho / rho_f (5e-3: the lattice
        // density varies by ~Ma^2 = 1 % at Mach 0.1; measured at most 0.21 %).
        const std::vector<double> q = c.throughput();
        ASSERT_EQ(q.size(), f.profileZ.size());
        ASSERT_GT(q.front(), 0.0);
        const int sphereSlice = int(zc / 0.5e-3);
        EXPECT_LT(f.dischargeVelocity[sphereSlice], 0.99 * q[sphereSlice]) << "sphere at z = " << zc;
        for (std::size_t k = 0; k < q.size(); ++k) {
            EXPECT_NEAR(q[k] / q.front(), 1.0, 1e-3) << "slice " << k << ", sphere at z = " << zc;
            if (std::abs(f.profileZ[k] - zc) > s.radius + 0.5e-3) {
                EXPECT_NEAR(f.dischargeVelocity[k] / q[k], 1.0, 5e-3) << "slice " << k << ", sphere at z = " << zc;
            }
        }
    }
    Coupler c(p);
    EXPECT_THROW(c.setSeepage(G, 0.006, 0.001), std::invalid_argument);
}

TEST(Coupler, RemapToleranceReachesTheLatticeInCells) {
    // CouplerParams.remapTolerance is a fraction of dx, handed to lbm::SolverParams::remapTolerance (cells).
    // Reference: the lattice solver run directly with the same tolerance; a grain moving 0.02 dx per step
    // keeps its cells under 0.05 dx, so the forces of both must agree to round-off of the SI conversion
    // (1e-12 relative), and differ from the tolerance-0 run (where the cells follow the grain).
    CouplerParams p = periodicBox();
    p.gravity = {0, 0, 0};
    p.remapTolerance = 0.05;
    Coupler c(p), exact([&] { CouplerParams q = p; q.remapTolerance = 0; return q; }());
    lbm::SolverParams sp;
    sp.nx = sp.ny = sp.nz = 32;
    sp.tau = p.tau;
    sp.remapTolerance = 0.05;
    lbm::LbmSolver solver(sp);
    const lbm::Units u = lbm::Units::fromViscosity(p.dx, p.nuF, p.tau, p.rhoF);
    OneSphere s;
    s.vel[0] = 0.02 * p.dx / c.dtLbm();
    const double lv[3] = {0.02, 0, 0}, lw[3] = {0, 0, 0}, lr = 4;
    for (int k = 0; k < 3; ++k) {
        const double pos[3] = {s.pos[0] + k * 0.02 * p.dx, s.pos[1], s.pos[2]};
        const double lp[3] = {16 + k * 0.02, 16, 16};
        c.step(1, pos, s.vel, s.ang, &s.radius);
        exact.step(1, pos, s.vel, s.ang, &s.radius);
        solver.setParticles(1, lp, lv, lw, &lr);
        solver.step();
        EXPECT_EQ(solver.resampledParticles(), k == 0 ? 1u : 0u) << "step " << k;
    }
    const double fSI = u.forceToSI(solver.particleForces()[0]);
    EXPECT_NEAR(c.forces()[0], fSI, 1e-12 * std::abs(fSI));
    EXPECT_NE(c.forces()[0], exact.forces()[0]);
    p.remapTolerance = 0.6; // more than half a cell is refused
    try {
        Coupler bad(p);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("remapTolerance"));
    }
}
