//! \brief Full runs with Braginskii viscosity against exact viscous solutions, in the thesis'
//! units and at the kinematic viscosities of thesis table 4.1 (7.345, 29.38, 58.76):
//! - the decaying shear wave v_x = A sin(k y): the amplitude falls as exp(-nu k^2 t), within
//!   5%, for SPH (Wendland C6) and MFM (cubic spline);
//! - the shear layer v_x = 40 erf(y / (2 sqrt(nu t))) (eq. 3.5): the erf-fit nu less the
//!   scheme's own nu (the same run without physical viscosity) is within 5% of the input.
#include "support/SceneRun.hpp"
#include "support/Validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace billow::test;

// The thesis' table 4.1 at 3e7 K: shear fractions and nu at the mean density.
struct TableRow {
    const char* fraction;
    double nu;
};
const TableRow kRows[] = {{"2.5e-4", 7.345}, {"1e-3", 29.38}, {"2e-3", 58.76}};

const std::vector<std::string> kMfm{"hydro.scheme=mfm", "hydro.kernel=cubic_spline",
                                    "hydro.neighbours=20"};

std::vector<std::string> with(std::vector<std::string> options, const std::string& more) {
    options.push_back(more);
    return options;
}

// The fitted decay rate of the wave's amplitude 2 <v_x sin k y> over its exact nu k^2.
double shearWaveRate(const std::vector<std::string>& scheme, const TableRow& row,
                     const std::string& tag) {
    const auto run = runScene(
        "khi/shear_wave_2d.yaml",
        with(scheme, std::string("physical_viscosity.shear_fraction=") + row.fraction), tag);
    const auto& s = run.final;
    const double L = 64.0, k = 2.0 * M_PI / L, A0 = 1.0;
    double A = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
        A += 2.0 * s.v[3 * i] * std::sin(k * s.x[3 * i + 1]) / s.size();
    const double rate = -std::log(A / A0) / s.time;
    std::printf("%s nu %.3f: decay rate / (nu k^2) = %.4f (%.1f s)\n", tag.c_str(), row.nu,
                rate / (row.nu * k * k), run.seconds);
    EXPECT_LT(relativeMomentumError(s), 1e-12);
    return rate / (row.nu * k * k);
}

TEST(ViscousFlows, ShearWaveDecaysAtTheViscousRate) {
    for (const auto& row : kRows) {
        EXPECT_NEAR(shearWaveRate({}, row, std::string("wave_sph_") + row.fraction), 1.0, 0.05);
        EXPECT_NEAR(shearWaveRate(kMfm, row, std::string("wave_mfm_") + row.fraction), 1.0, 0.05);
    }
}

// The mean erf-fit nu of t = 1..4 (thesis section 3.6) of the shear-layer deck at the
// thesis' resolution (spacing 1 kpc) in a narrow box.
double fittedNu(const std::vector<std::string>& scheme, const char* fraction,
                const std::string& tag) {
    auto options = with(scheme, std::string("physical_viscosity.shear_fraction=") + fraction);
    options.push_back("scene.box=[8.0, 256.0]"); // > the search radius (4.6)
    options.push_back("scene.initial_conditions.spacing=1.0");
    const auto run = runScene("khi/shear_layer_2d.yaml", options, tag);
    const double nu = readKhiSummary(run.directory).at("nu_mean");
    std::printf("%s: erf-fit nu = %.3f (%.1f s)\n", tag.c_str(), nu, run.seconds);
    return nu;
}

void checkShearLayer(const std::vector<std::string>& scheme, const std::string& name) {
    const double own = fittedNu(scheme, "0", "layer_" + name + "_0");
    const double fitted = fittedNu(scheme, "1e-3", "layer_" + name + "_1e-3");
    const double nu = 29.38;
    std::printf("%s shear layer: numerical nu %.3f; fitted %.3f for input %.2f, less the "
                "numerical one %.3f (%+.1f%%)\n",
                name.c_str(), own, fitted, nu, fitted - own, 100.0 * ((fitted - own) / nu - 1.0));
    EXPECT_NEAR(fitted - own, nu, 0.05 * nu);
}

TEST(ViscousFlows, SphShearLayerErfFitRecoversNu) {
    checkShearLayer({}, "sph");
}

TEST(ViscousFlows, MfmShearLayerErfFitRecoversNu) {
    checkShearLayer(kMfm, "mfm");
}

} // namespace
