//! \brief The Sedov-Taylor blast in 3D against the similarity solution (Sedov 1959; Kamm &
//! Timmes 2007, src/analysis/SedovSolution): the shock radius at t = 0.05, total energy with
//! global steps and with block steps plus the wake-up limiter, and the limiter's effect.
#include "analysis/SedovSolution.hpp"
#include "support/SceneErrors.hpp"
#include "support/Validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace billow;
using namespace billow::test;

TEST(SedovBlast, BlockStepsNeedTheLimiter) {
    const analysis::SedovSolution exact(3, 5.0 / 3.0, 1.0, 1.0);
    const auto run = runScene("sedov/sedov_3d.yaml", {}, "sedov_block");
    const double R = sedovShockRadius(run.final, exact);
    const double R_exact = exact.shockRadius(0.05);
    std::printf("block steps + limiter: shock radius %.4f (exact %.4f), energy error %.3e, "
                "%.1f s\n",
                R, R_exact, relativeEnergyError(run), run.seconds);
    EXPECT_NEAR(R_exact, 0.3475, 1e-4); // the number the issue quotes
    EXPECT_NEAR(R, R_exact, 0.03 * R_exact);
    EXPECT_LT(relativeEnergyError(run), 1e-3);

    // The hard case the limiter exists for: cold gas on long steps does not notice the blast.
    const auto without = runScene("sedov/sedov_3d.yaml", {"time.wake_up=false"}, "sedov_free");
    std::printf("without the limiter: shock radius %.4f, energy error %.3e\n",
                sedovShockRadius(without.final, exact), relativeEnergyError(without));
    EXPECT_GT(relativeEnergyError(without), 10.0 * relativeEnergyError(run));
}

TEST(SedovBlast, EnergyWithGlobalSteps) {
    const analysis::SedovSolution exact(3, 5.0 / 3.0, 1.0, 1.0);
    const auto run = runScene("sedov/sedov_3d.yaml", {"time.step_mode=global"}, "sedov_global");
    const double R = sedovShockRadius(run.final, exact);
    std::printf("global steps: shock radius %.4f, energy error %.3e, momentum %.3e, %.1f s\n", R,
                relativeEnergyError(run), relativeMomentumError(run.final), run.seconds);
    EXPECT_NEAR(R, exact.shockRadius(0.05), 0.03 * exact.shockRadius(0.05));
    EXPECT_LT(relativeEnergyError(run), 1e-3);
    EXPECT_LT(relativeMomentumError(run.final), 1e-12);
}

// MFM with the thesis' kernel (cubic spline, 32 neighbours), global and block steps: the shock
// radius within 3% of the similarity solution's, energy conserved to round-off by the pairwise
// fluxes (the u = e - v^2/2 floor never acts: the cold gas has v = 0 until the shock arrives).
TEST(SedovBlast, MfmShockRadiusAndEnergyConservation) {
    const analysis::SedovSolution exact(3, 5.0 / 3.0, 1.0, 1.0);
    const auto run = runScene("mfm/sedov_3d.yaml", {}, "sedov_mfm_global");
    const double R = sedovShockRadius(run.final, exact);
    const double R_exact = exact.shockRadius(run.final.time);
    std::printf("MFM global steps: shock radius %.4f (exact %.4f), energy error %.3e, %.1f s\n", R,
                R_exact, relativeEnergyError(run), run.seconds);
    EXPECT_NEAR(R, R_exact, 0.03 * R_exact);
    EXPECT_LT(relativeEnergyError(run), 1e-12);
    EXPECT_LT(relativeMomentumError(run.final), 1e-12);
    // Block steps with the wake-up limiter: each pair acts over its owner's half steps and the
    // partner gets the same impulse (kernels/mfm/Reaction.hpp), so energy is still conserved
    // to round-off.
    const auto block = runScene("mfm/sedov_3d.yaml", {"time.step_mode=block"}, "sedov_mfm_block");
    const double R_block = sedovShockRadius(block.final, exact);
    std::printf("MFM block steps: shock radius %.4f, energy error %.3e, %.1f s\n", R_block,
                relativeEnergyError(block), block.seconds);
    EXPECT_NEAR(R_block, R_exact, 0.03 * R_exact);
    EXPECT_LT(relativeEnergyError(block), 1e-12);
    EXPECT_LT(relativeMomentumError(block.final), 1e-12);
}

} // namespace
