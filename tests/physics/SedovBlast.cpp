//! \brief The Sedov-Taylor blast in 3D against the similarity solution (Sedov 1959; Kamm &
//! Timmes 2007, src/analysis/SedovSolution): the shock radius at t = 0.05, total energy with
//! global steps and with block steps plus the wake-up limiter, and the limiter's effect.
#include "analysis/SedovSolution.hpp"
#include "support/SceneRun.hpp"
#include "support/Validation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace billow;
using namespace billow::test;

// The shock radius as the R whose exact profile rho(r; R) = the similarity solution at the
// time its shock reaches R fits the particles' densities best in L1 (scanned in steps of
// 0.0005). Fitting the whole profile, rather than taking the smoothed peak (which SPH puts about
// h inside the shock), leaves the kernel's smoothing out of the estimate.
double shockRadius(const SnapshotData& s, const analysis::SedovSolution& exact) {
    const auto& rho = s["Density"];
    std::vector<double> r(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        double r2 = 0.0;
        for (int d = 0; d < 3; ++d)
            r2 += (s.x[3 * i + d] - 0.5) * (s.x[3 * i + d] - 0.5);
        r[i] = std::sqrt(r2);
    }
    double best = 0.0, best_error = 1e300;
    for (double R = 0.2; R < 0.45; R += 0.0005) {
        // R = xi0 (E t^2 / rho0)^(1/5) with E = rho0 = 1.
        const double t = std::pow(R / exact.xi0(), 2.5);
        double error = 0.0;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (r[i] < 0.45)
                error += std::abs(rho[i] - exact.at(r[i], t).rho);
        if (error < best_error) {
            best_error = error;
            best = R;
        }
    }
    return best;
}

TEST(SedovBlast, BlockStepsNeedTheLimiter) {
    const analysis::SedovSolution exact(3, 5.0 / 3.0, 1.0, 1.0);
    const auto run = runScene("sedov/sedov_3d.yaml", {}, "sedov_block");
    const double R = shockRadius(run.final, exact);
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
                shockRadius(without.final, exact), relativeEnergyError(without));
    EXPECT_GT(relativeEnergyError(without), 10.0 * relativeEnergyError(run));
}

TEST(SedovBlast, EnergyWithGlobalSteps) {
    const analysis::SedovSolution exact(3, 5.0 / 3.0, 1.0, 1.0);
    const auto run = runScene("sedov/sedov_3d.yaml", {"time.step_mode=global"}, "sedov_global");
    const double R = shockRadius(run.final, exact);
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
    const double R = shockRadius(run.final, exact);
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
    const double R_block = shockRadius(block.final, exact);
    std::printf("MFM block steps: shock radius %.4f, energy error %.3e, %.1f s\n", R_block,
                relativeEnergyError(block), block.seconds);
    EXPECT_NEAR(R_block, R_exact, 0.03 * R_exact);
    EXPECT_LT(relativeEnergyError(block), 1e-12);
    EXPECT_LT(relativeMomentumError(block.final), 1e-12);
}

} // namespace
