//! \brief The Gresho-Chan vortex in 2D (Gresho & Chan 1990; SWIFT's setup): a stationary,
//! pressure-supported vortex, so L1(v_phi - v_exact) at t = 1 is pure numerical error. It must
//! fall with resolution for Wendland C6 at a high neighbour number, and beat the cubic spline at
//! its usual neighbour number at equal resolution; MFM's must fall at a steeper slope.
#include "support/SceneErrors.hpp"
#include "support/Validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace billow;
using namespace billow::test;

std::string spacing(double dx) {
    char s[64];
    std::snprintf(s, sizeof(s), "scene.initial_conditions.spacing=%.17g", dx);
    return s;
}

// L1(v_phi) at t = 1 for each spacing, with global steps.
std::vector<double> greshoSeries(const std::vector<double>& dx,
                                 const std::vector<std::string>& options, const std::string& tag) {
    std::vector<double> l1;
    for (std::size_t k = 0; k < dx.size(); ++k) {
        auto overrides = options;
        overrides.push_back(spacing(dx[k]));
        overrides.push_back("time.step_mode=global");
        const auto run = runScene("gresho/gresho_2d.yaml", overrides, tag + std::to_string(k));
        l1.push_back(greshoL1(run.final));
        std::printf("%s, dx %.4f: L1(v_phi) %.4e (%.1f s)\n", tag.c_str(), dx[k], l1.back(),
                    run.seconds);
        EXPECT_LT(relativeMomentumError(run.final), 1e-12);
    }
    for (std::size_t k = 1; k < l1.size(); ++k)
        EXPECT_LT(l1[k], l1[k - 1]) << tag << ": L1 must fall with resolution";
    return l1;
}

// SPH with Wendland C6 at 60 neighbours converges and beats the cubic spline at 20; MFM at the
// same kernel and neighbour number converges at a steeper slope (no artificial viscosity
// acting on the shear; Hopkins 2015 fig. 4).
TEST(GreshoVortex, SphConvergesAndMfmConvergesFaster) {
    const std::vector<double> dx{1.0 / 24, 1.0 / 32, 1.0 / 48};
    const auto sph = greshoSeries(dx, {}, "gresho_sph_wc6");
    const double sph_slope = convergenceOrder(dx, sph);
    const auto cubic = runScene("gresho/gresho_2d.yaml",
                                {spacing(dx[1]), "time.step_mode=global",
                                 "hydro.kernel=cubic_spline", "hydro.neighbours=20"},
                                "gresho_cubic");
    const double l1_cubic = greshoL1(cubic.final);
    std::printf("SPH cubic spline, 20 neighbours, dx %.4f: L1(v_phi) %.4e\n", dx[1], l1_cubic);
    EXPECT_LT(sph[1], l1_cubic);

    const auto mfm = greshoSeries(dx, {"hydro.scheme=mfm"}, "gresho_mfm_wc6");
    const double mfm_slope = convergenceOrder(dx, mfm);
    std::printf("L1 slopes against dx, Wendland C6 60: SPH %.3f, MFM %.3f\n", sph_slope, mfm_slope);
    EXPECT_GT(mfm_slope, sph_slope);
}

} // namespace
