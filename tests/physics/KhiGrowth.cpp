//! \brief The linear Kelvin-Helmholtz instability on SWIFT's linear-ramp set-up
//! (inputs/khi/shear_ramp_2d.yaml, 2D 128^2): the seeded mode must grow at Rayleigh's rate
//! sigma = 3.173 of the piecewise-linear profile within 10%, in SPH (the thesis configuration:
//! Wendland C6, Cullen-Dehnen switch, time-dependent conductivity) and MFM; physical
//! viscosity must lower the rate, more for more viscosity (thesis eq. 2.1 in sign and trend).
#include "analysis/LinearTheory.hpp"
#include "support/SceneRun.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace billow;
using namespace billow::test;

const double kSigma = analysis::rayleighRampGrowthRate(0.5, 0.0317, 4.0 * M_PI);

// Growth rates fitted over t in [0.4, 1] (the deck's analysis window): of the mode amplitude
// M and of the v_y kinetic energy (half its log slope).
struct Growth {
    double mode, energy;
};

Growth growth(const std::vector<std::string>& options, const std::string& tag) {
    const auto run = runScene("khi/shear_ramp_2d.yaml", options, tag);
    const auto summary = readKhiSummary(run.directory);
    const Growth g{summary.at("mode_growth_rate"), summary.at("vy_energy_growth_rate")};
    std::printf("%s: sigma from M %.4f, from E_y %.4f; Rayleigh %.4f (%.1f s)\n", tag.c_str(),
                g.mode, g.energy, kSigma, run.seconds);
    return g;
}

TEST(KhiGrowth, SphGrowsAtRayleighsRate) {
    const Growth g = growth({}, "ramp_sph");
    EXPECT_NEAR(g.mode, kSigma, 0.1 * kSigma);
    EXPECT_NEAR(g.energy, kSigma, 0.1 * kSigma);
}

// MFM at 20 neighbours starts with a burst of lattice noise in v_y (E_y doubles by t = 0.1
// while the seeded mode falls), which the total E_y keeps; the mode amplitude M measures the
// seeded mode alone, so the bar applies to it (E_y's rate is printed for the record).
TEST(KhiGrowth, MfmGrowsAtRayleighsRate) {
    const Growth g = growth(
        {"hydro.scheme=mfm", "hydro.kernel=cubic_spline", "hydro.neighbours=20"}, "ramp_mfm");
    EXPECT_NEAR(g.mode, kSigma, 0.1 * kSigma);
}

// At 64^2 (cheaper; the comparison is between runs of one resolution) with nu = 0, 2e-4 and
// 1e-3. Viscosity both damps the mode (thesis eq. 2.1: by a few percent here) and widens the
// ramp (2 sqrt(nu t) against d = 0.0317: 0.028 and 0.063 at t = 1), which stabilises it
// (Chandrasekhar 1961: lambda < ~10 d is stable; thesis section 4.4), so the rate must fall,
// and fall further for more viscosity. Beyond nu ~ 0.003 it turns negative.
TEST(KhiGrowth, ViscosityLowersTheGrowthRate) {
    const std::vector<std::string> coarse{"scene.initial_conditions.spacing=0.015625"};
    std::vector<double> rates;
    for (const char* eta : {"0", "0.0002", "0.001"}) {
        auto options = coarse;
        if (std::string(eta) != "0") {
            options.push_back("physical_viscosity.mode=constant");
            options.push_back(std::string("physical_viscosity.shear_viscosity=") + eta);
        }
        rates.push_back(growth(options, std::string("ramp_viscous_") + eta).mode);
    }
    EXPECT_LT(rates[1], rates[0]);
    EXPECT_LT(rates[2], rates[1]);
    EXPECT_GT(rates[2], 0.0); // still below the threshold
}

} // namespace
