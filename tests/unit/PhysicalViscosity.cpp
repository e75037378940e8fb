//! \brief The physical-viscosity coefficients and stress: the unit conversions of thesis table
//! 4.1 (eta fraction 1e-3 at 3e7 K is 0.288 g cm^-1 s^-1 = 1.379e-6 internal units, nu = 29.38
//! at the mean density), the T^(5/2) scaling, the stress of eq. 4.21 for known gradients,
//! and the linear-theory references (Rayleigh's ramp rate, eq. 2.5 and 4.36-4.42).
#include "analysis/LinearTheory.hpp"
#include "core/Units.hpp"
#include "hydro/PhysicalViscosityModel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace billow;

kernels::PhysicalViscosityOptions braginskii(double fraction, double temperature) {
    kernels::PhysicalViscosityOptions o;
    o.mode = kernels::PhysicalViscosityMode::Braginskii;
    o.shear_fraction = fraction;
    o.temperature = temperature;
    return o;
}

// The coefficients in the deck's default units (thesis table 2.1) for gamma = 5/3.
kernels::PhysicalViscosity coefficientsOf(const kernels::PhysicalViscosityOptions& options) {
    return physicalViscosityOf(options, Units{}, 5.0 / 3.0);
}

// Table 4.1 quotes three or four significant digits; 0.1% covers that rounding and the
// constants' vintage (CODATA 2018 here).
TEST(PhysicalViscosity, ReproducesThesisTable41) {
    EXPECT_NEAR(1e-3 * braginskiiEtaCgs(3e7, 37.8) / 0.288, 1.0, 1e-3);
    const Units units;
    const double rho_mean = 0.5 * (6.26e-8 + 3.13e-8);
    const struct {
        double fraction, eta, nu;
    } rows[] = {{1e-4, 1.379e-7, 2.938},
                {2.5e-4, 3.449e-7, 7.345},
                {1e-3, 1.379e-6, 29.380},
                {2e-3, 2.759e-6, 58.761},
                {1e-2, 1.379e-5, 293.804}};
    for (const auto& row : rows) {
        const auto v = coefficientsOf(braginskii(row.fraction, 3e7));
        const double eta = v.shear(123.0); // fixed T: u does not matter
        EXPECT_NEAR(eta / row.eta, 1.0, 1e-3) << "fraction " << row.fraction;
        EXPECT_NEAR(eta / rho_mean / row.nu, 1.0, 1e-3) << "fraction " << row.fraction;
    }
    EXPECT_NEAR(units.viscosityInCgs(), 1.989e43 / (3.086e21 * 3.086e16), 1e-9 * 2.1e5);
}

TEST(PhysicalViscosity, TemperatureFromParticlesScalesAsT52) {
    const auto v = coefficientsOf(braginskii(1.0, 0.0));
    // u at 1e7 K: k T / ((gamma - 1) mu m_p) in (km/s)^2.
    const Units units;
    const double u = 1e7 / units.temperaturePerEnergy(5.0 / 3.0);
    EXPECT_NEAR(u,
                cgs::boltzmann * 1e7 /
                    (2.0 / 3.0 * units.mean_molecular_weight * cgs::proton_mass * 1e10),
                1e-9 * u);
    const double eta_cgs = v.shear(u) * units.viscosityInCgs();
    EXPECT_NEAR(eta_cgs / braginskiiEtaCgs(1e7, 37.8), 1.0, 1e-12);
    EXPECT_NEAR(v.shear(4.0 * u) / v.shear(u), 32.0, 1e-9);
    EXPECT_EQ(v.shear(-1.0), 0.0);
}

TEST(PhysicalViscosity, StressOfKnownGradients) {
    // Simple shear dv_x/dy = s: S_xy = S_yx = eta s, no normal stress.
    const double s = 0.7, eta = 2.0, zeta = 0.5;
    double G[3][3] = {{0.0, s, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    double S[3][3];
    kernels::viscousStress<3>(G, eta, zeta, S);
    EXPECT_DOUBLE_EQ(S[0][1], eta * s);
    EXPECT_DOUBLE_EQ(S[1][0], eta * s);
    EXPECT_DOUBLE_EQ(S[0][0], 0.0);
    EXPECT_DOUBLE_EQ(kernels::contract<3>(S, G), eta * s * s); // eq. 4.29: eta sigma^2 / 2
    // Isotropic compression div v = 3 q: the shear part is traceless, the bulk one zeta div v.
    const double q = -0.3;
    double C[3][3] = {{q, 0.0, 0.0}, {0.0, q, 0.0}, {0.0, 0.0, q}};
    kernels::viscousStress<3>(C, eta, zeta, S);
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(S[a][a], zeta * 3.0 * q, 1e-15);
    EXPECT_NEAR(kernels::contract<3>(S, C), zeta * 9.0 * q * q, 1e-15);
}

TEST(PhysicalViscosity, DiffusionStepIsLongitudinal) {
    kernels::PhysicalViscosity v;
    v.diffusion_courant = 0.125;
    v.bulk_ratio = 0.0;
    // nu = (4/3) eta / rho: dt = 0.125 h^2 / nu.
    EXPECT_DOUBLE_EQ(v.diffusionStep(3.0, 2.0, 0.5), 0.125 * 0.25 / 2.0);
    EXPECT_EQ(v.diffusionStep(0.0, 2.0, 0.5), 1e300);
}

TEST(LinearTheory, MatchesThePublishedNumbers) {
    // SWIFT's ramp (U_0 = 0.5, d = 0.0317, lambda = 0.5): sigma = 3.173 (issue, SWIFT's docs).
    EXPECT_NEAR(analysis::rayleighRampGrowthRate(0.5, 0.0317, 4.0 * M_PI), 3.173, 1e-3);
    // Thesis eq. 2.5 and 4.36, 4.39, 4.42 for the Beck et al. (2015) set-up.
    const double r1 = 6.26e-8, r2 = 3.13e-8;
    EXPECT_NEAR(analysis::khTime(128.0, 80.0, r1, r2), 3.39, 5e-3);
    EXPECT_NEAR(analysis::viscosityThreshold(128.0, 80.0, r1, r2, 400.0), 12.07, 5e-3);
    EXPECT_NEAR(analysis::viscosityThreshold(128.0, 80.0, r1, r2, 100.0), 48.27, 5e-3);
    EXPECT_NEAR(analysis::viscosityThreshold(128.0, 80.0, r1, r2, 16.0), 301.70, 5e-3);
    // Eq. 2.1: nu = 0 gives 2 k dv sqrt(a1 a2); viscosity only lowers it.
    const double k = 2.0 * M_PI / 128.0;
    const double inviscid = analysis::viscousInterfaceGrowthRate(k, 80.0, r1, r2, 0.0);
    EXPECT_NEAR(inviscid, 2.0 * k * 80.0 * std::sqrt(r1 * r2) / (r1 + r2), 1e-12);
    EXPECT_LT(analysis::viscousInterfaceGrowthRate(k, 80.0, r1, r2, 29.38), inviscid);
}

} // namespace
