//! \brief Meshless finite mass on shock tubes against the exact Riemann solution (Toro 2009,
//! ch. 4): Sod in 1D (gamma = 1.4, against SPH at equal particle number) and SWIFT's 3D tube
//! (gamma = 5/3), Toro's test 3 (a strong shock) and the 123 problem (near-vacuum), both slope
//! limiters and both Riemann solvers, and conservation with global steps.
#include "analysis/ShockTube.hpp"
#include "support/SceneRun.hpp"
#include "support/ShockTubeErrors.hpp"
#include "support/Validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace billow;
using namespace billow::test;
using kernels::riemann::Primitive1d;

// The mass of every particle, unchanged by MFM (its faces carry no mass).
void expectMassesUnchanged(const SceneRun& run) {
    const double m0 = run.diagnostics.front().at("mass");
    const double m1 = run.diagnostics.back().at("mass");
    EXPECT_EQ(m0, m1);
}

struct TubeRun {
    TubeErrors errors;
    SceneRun run;
};

TubeRun runTube(const std::string& deck, const std::vector<std::string>& overrides,
                const std::string& tag, const Primitive1d& L, const Primitive1d& R, double gamma) {
    TubeRun t;
    t.run = runScene(deck, overrides, tag);
    t.errors = tubeErrors(t.run.final, L, R, gamma, 1.0);
    const auto& e = t.errors;
    std::printf("%s: L1 rho %.4e v %.4e P %.4e; plateau P %.6g v %.6g; min P %.3g; momentum "
                "%.2e energy %.2e; %.1f s\n",
                tag.c_str(), e.rho, e.v, e.P, e.plateau_P, e.plateau_v, e.min_P,
                relativeMomentumError(t.run.final), relativeEnergyError(t.run), t.run.seconds);
    return t;
}

// Plateau within 1% of the exact star state (the bar), conservation to round-off.
void expectSodPlateauAndConservation(const TubeRun& t, double gamma) {
    const analysis::ShockTube exact(kSodLeft, kSodRight, gamma, 0.0);
    EXPECT_NEAR(t.errors.plateau_P, exact.star().p, 0.01 * exact.star().p);
    EXPECT_NEAR(t.errors.plateau_v, exact.star().u, 0.01 * exact.star().u);
    // Global steps and pairwise antisymmetric fluxes: sums change only by round-off.
    EXPECT_LT(relativeMomentumError(t.run.final), 1e-12);
    EXPECT_LT(relativeEnergyError(t.run), 1e-12);
    expectMassesUnchanged(t.run);
}

// Both limiters and both Riemann solvers on the 1D tube; MFM's density error must be below
// SPH's (the thesis configuration of sod/sod_1d.yaml) with the same particles.
TEST(MfmShockTube, OneDimensionalSodBeatsSph) {
    const auto sph = runTube("sod/sod_1d.yaml", {"time.step_mode=global"}, "mfm_sod1d_sph",
                             kSodLeft, kSodRight, 1.4);
    for (const std::string limiter : {"springel", "gizmo"})
        for (const std::string riemann : {"hllc", "exact"}) {
            const auto mfm =
                runTube("mfm/sod_1d.yaml", {"mfm.limiter=" + limiter, "mfm.riemann=" + riemann},
                        "mfm_sod1d_" + limiter + "_" + riemann, kSodLeft, kSodRight, 1.4);
            expectSodPlateauAndConservation(mfm, 1.4);
            std::printf("L1(rho) MFM / SPH = %.3f\n", mfm.errors.rho / sph.errors.rho);
            EXPECT_LT(mfm.errors.rho, sph.errors.rho) << limiter << " " << riemann;
        }
}

// Block steps with the wake-up limiter conserve too: each pair acts over its owner's half steps
// and the partner receives the same impulse (kernels/mfm/Reaction.hpp).
TEST(MfmShockTube, BlockStepsConserveToRoundOff) {
    const auto t = runTube("mfm/sod_1d.yaml", {"time.step_mode=block"}, "mfm_sod1d_block", kSodLeft,
                           kSodRight, 1.4);
    expectSodPlateauAndConservation(t, 1.4);
}

// SWIFT's 3D tube with the thesis' MFM kernel (cubic spline, 32 neighbours) at 200 particles per
// unit length in a narrow periodic channel (the lattice tube is planar). At 40-56 per unit length
// the plateau holds three or four ringing planes and misses 1% by a few per cent for any scheme.
// (The default Springel limiter only: 45 s a run; the GIZMO limiter meets the same bar,
// docs/schemes/mfm.md, and is exercised by the 1D tubes.)
TEST(MfmShockTube, ThreeDimensionalSodPlateau) {
    const auto mfm =
        runTube("mfm/sod_3d_channel.yaml", {}, "mfm_sod3d", kSodLeft, kSodRight, 5.0 / 3.0);
    expectSodPlateauAndConservation(mfm, 5.0 / 3.0);
}

// Toro's test 3 (p_L / p_R = 1e5: a Mach ~ 200 shock): no NaN, no negative pressure, star state
// within 5%.
TEST(MfmShockTube, StrongShockKeepsPositivityAndStarState) {
    const Primitive1d L{1.0, 0.0, 1000.0}, R{1.0, 0.0, 0.01};
    const analysis::ShockTube exact(L, R, 1.4, 0.0);
    for (const std::string limiter : {"springel", "gizmo"}) {
        const auto t = runTube("mfm/toro_test3.yaml", {"mfm.limiter=" + limiter},
                               "mfm_toro3_" + limiter, L, R, 1.4);
        EXPECT_GT(t.errors.min_P, 0.0);
        EXPECT_NEAR(t.errors.plateau_P, exact.star().p, 0.05 * exact.star().p);
        EXPECT_NEAR(t.errors.plateau_v, exact.star().u, 0.05 * exact.star().u);
        EXPECT_LT(relativeEnergyError(t.run), 1e-12);
    }
}

// The 123 problem: two rarefactions leave p* = 0.00189 (a two-hundredth of p) between them. No
// NaN and no negative pressure anywhere. The star region (|x - 1| < 0.052 at t = 0.15) holds
// 0.002 of mass, less than one particle (0.0025) at 400 per unit length, so its state cannot be
// resolved here: the two central particles, whose cells reach into the fans, must show a
// pressure within a factor two of p* (at 3200 per unit length they are 15% below it).
TEST(MfmShockTube, NearVacuumStaysPositive) {
    const Primitive1d L{1.0, -2.0, 0.4}, R{1.0, 2.0, 0.4};
    const analysis::ShockTube exact(L, R, 1.4, 0.0);
    for (const std::string limiter : {"springel", "gizmo"}) {
        const auto t = runTube("mfm/toro_123.yaml", {"mfm.limiter=" + limiter},
                               "mfm_toro123_" + limiter, L, R, 1.4);
        EXPECT_GT(t.errors.min_P, 0.0);
        const auto& s = t.run.final;
        const auto& P = s["Pressure"];
        double centre = 1e300, P_centre = 0.0;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (std::abs(s.x[3 * i] - 1.0) < centre) {
                centre = std::abs(s.x[3 * i] - 1.0);
                P_centre = P[i];
            }
        std::printf("123 (%s): central pressure %.4g, exact p* %.4g\n", limiter.c_str(), P_centre,
                    exact.star().p);
        EXPECT_GT(P_centre, 0.5 * exact.star().p);
        EXPECT_LT(P_centre, 2.0 * exact.star().p);
        EXPECT_LT(relativeEnergyError(t.run), 1e-12);
        EXPECT_LT(relativeMomentumError(s), 1e-12);
    }
}

} // namespace
