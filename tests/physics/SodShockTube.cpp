//! \brief Sod's shock tube against the exact Riemann solution (Toro 2009, ch. 4): the 1D tube
//! (gamma = 1.4) and SWIFT's periodic 3D tube (gamma = 5/3). Checks the star-region plateau,
//! the volume-weighted L1 errors of rho, v and P over |x - x0| < 0.5, their convergence order,
//! and conservation.
#include "analysis/ShockTube.hpp"
#include "support/SceneRun.hpp"
#include "support/ShockTubeErrors.hpp"
#include "support/Validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace billow;
using namespace billow::test;

TubeErrors sodErrors(const SnapshotData& s, double gamma, double x0) {
    return tubeErrors(s, kSodLeft, kSodRight, gamma, x0);
}

void checkSod(const std::string& deck, double gamma, const std::vector<double>& spacings,
              const std::vector<std::string>& extra, const std::string& tag) {
    const analysis::ShockTube exact(kSodLeft, kSodRight, gamma, 0.0);
    std::vector<double> l1_rho, l1_v, l1_P;
    for (std::size_t k = 0; k < spacings.size(); ++k) {
        auto overrides = extra;
        char spacing[64];
        std::snprintf(spacing, sizeof(spacing), "scene.initial_conditions.spacing=%.17g",
                      spacings[k]);
        overrides.push_back(spacing);
        overrides.push_back("time.step_mode=global");
        const auto run = runScene(deck, overrides, tag + std::to_string(k));
        const auto e = sodErrors(run.final, gamma, 1.0);
        std::printf("%s dx %.5f: L1 rho %.4e v %.4e P %.4e; plateau P %.5f (exact %.5f) "
                    "v %.5f (exact %.5f); %.1f s\n",
                    tag.c_str(), spacings[k], e.rho, e.v, e.P, e.plateau_P, exact.star().p,
                    e.plateau_v, exact.star().u, run.seconds);
        // The plateau between contact and shock: within 2% of the exact star state.
        EXPECT_NEAR(e.plateau_P, exact.star().p, 0.02 * exact.star().p) << "dx " << spacings[k];
        EXPECT_NEAR(e.plateau_v, exact.star().u, 0.02 * exact.star().u) << "dx " << spacings[k];
        // Global steps and pairwise antisymmetric forces: momentum to round-off; energy to the
        // time integrator's accuracy.
        EXPECT_LT(relativeMomentumError(run.final), 1e-12);
        EXPECT_LT(relativeEnergyError(run), 1e-3);
        l1_rho.push_back(e.rho);
        l1_v.push_back(e.v);
        l1_P.push_back(e.P);
    }
    for (const auto* l1 : {&l1_rho, &l1_v, &l1_P}) {
        // L1 must fall with resolution at the fitted order over the three runs (single steps
        // may not: on lattices each plane of right-state particles rings with its own phase).
        // Shocks limit any scheme to first order; SPH's smoothed contact gives about 0.5-1.
        const double order = convergenceOrder(spacings, *l1);
        std::printf("%s convergence order %.3f\n", tag.c_str(), order);
        EXPECT_GT(order, 0.5);
        EXPECT_LT(order, 1.2);
    }
}

TEST(SodShockTube, OneDimensionalMatchesExactSolution) {
    checkSod("sod/sod_1d.yaml", 1.4, {1.0 / 400, 1.0 / 800, 1.0 / 1600}, {}, "sod1d_");
}

// The thesis' configuration (Wendland C6, 295 neighbours). With 64-100 neighbours the two
// lattices (spacing ratio 2) meet across too few particles and the plateau comes out 15-25% low;
// below 40 particles per unit length the plateau holds only two or three ringing planes of the
// compressed right state (docs/schemes/sph.md).
TEST(SodShockTube, ThreeDimensionalPeriodicTubeMatchesExactSolution) {
    checkSod("sod/sod_3d.yaml", 5.0 / 3.0, {1.0 / 40, 1.0 / 48, 1.0 / 56}, {}, "sod3d_");
}

// Block steps with the limiter must keep the same accuracy (momentum is then conserved only
// to the time-integration error, since inactive neighbours receive their reaction later).
TEST(SodShockTube, BlockStepsKeepThePlateauAndEnergy) {
    const auto run = runScene("sod/sod_1d.yaml", {}, "sod1d_block");
    const analysis::ShockTube exact(kSodLeft, kSodRight, 1.4, 0.0);
    const auto e = sodErrors(run.final, 1.4, 1.0);
    EXPECT_NEAR(e.plateau_P, exact.star().p, 0.02 * exact.star().p);
    EXPECT_NEAR(e.plateau_v, exact.star().u, 0.02 * exact.star().u);
    EXPECT_LT(relativeEnergyError(run), 1e-3);
    std::printf("block steps: momentum error %.3e, energy error %.3e\n",
                relativeMomentumError(run.final), relativeEnergyError(run));
}

} // namespace
