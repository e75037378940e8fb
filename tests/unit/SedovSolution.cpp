//! \brief Sedov-Taylor solution: literature xi0, shock jump, Euler equations, energy, tables.
//!
//! References: xi0 = 1.15167 for gamma = 5/3 in 3D (the value billow's validation issue
//! quotes); alpha = 0.851072 for gamma = 1.4 in 3D (Kamm & Timmes 2007, LA-UR-07-2849, the
//! energy giving R_s = 1 at t = 1; ExactPack's default), i.e. xi0 = 1.0328 (Taylor 1950:
//! 1.033); Sedov's tables of the similarity functions for gamma = 1.4 as recomputed by Kamm
//! 2000 (LA-UR-00-6055, Tables 1-3).
#include "analysis/SedovSolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <stdexcept>

namespace {

using billow::analysis::SedovSolution;
constexpr double pi = 3.14159265358979323846;

struct Case {
    int dim;
    double gamma;
};
const Case all_cases[] = {{1, 1.4}, {1, 5.0 / 3.0}, {2, 1.4}, {2, 5.0 / 3.0},
                          {3, 1.4}, {3, 5.0 / 3.0}, {3, 2.0}, {2, 1.2}};

TEST(SedovSolution, Xi0Gamma53Spherical) {
    // 1.15167 is printed to six figures (half a unit is 4.3e-6 relative).
    const SedovSolution s(3, 5.0 / 3.0, 1.0, 1.0);
    EXPECT_NEAR(s.xi0(), 1.15167, 1e-5 * 1.15167);
}

TEST(SedovSolution, Xi0Gamma14Spherical) {
    // alpha = 0.851072 to six figures (half a unit 5.9e-7 relative); xi0 = alpha^(-1/5).
    const SedovSolution s(3, 1.4, 1.0, 1.0);
    EXPECT_NEAR(s.alpha(), 0.851072, 1e-6 * 0.851072);
    EXPECT_NEAR(s.xi0(), 1.0328, 1e-4);
    EXPECT_NEAR(s.xi0(), std::pow(s.alpha(), -0.2), 1e-14);
}

TEST(SedovSolution, ShockRadiusScaling) {
    // R_s = xi0 (E t^2 / rho0)^(1/(d+2)), dR_s/dt = 2 R_s / ((d+2) t) against a central
    // difference (step 1e-4 t: truncation ~ 1e-9 relative).
    for (const Case& c : all_cases) {
        const SedovSolution s(c.dim, c.gamma, 2.5, 0.7);
        const double t = 0.3;
        EXPECT_NEAR(s.shockRadius(t), s.xi0() * std::pow(2.5 * t * t / 0.7, 1.0 / (c.dim + 2)),
                    1e-14);
        const double dt = 1e-4 * t;
        const double fd = (s.shockRadius(t + dt) - s.shockRadius(t - dt)) / (2.0 * dt);
        EXPECT_NEAR(s.shockSpeed(t), fd, 1e-8 * fd);
    }
}

TEST(SedovSolution, StrongShockJumpBehindShock) {
    // Just behind the shock (1e-10 R_s inside, where the profile has moved by < 1e-8
    // relative) the strong-shock Rankine-Hugoniot state; ambient gas just outside.
    for (const Case& c : all_cases) {
        SCOPED_TRACE(c.dim);
        SCOPED_TRACE(c.gamma);
        const double rho0 = 0.7, t = 0.3, g = c.gamma;
        const SedovSolution s(c.dim, g, 2.5, rho0);
        const double R = s.shockRadius(t), U = s.shockSpeed(t);
        const SedovSolution::Profile in = s.at(R * (1.0 - 1e-10), t);
        EXPECT_NEAR(in.rho, rho0 * (g + 1.0) / (g - 1.0), 1e-7 * rho0 * (g + 1.0) / (g - 1.0));
        EXPECT_NEAR(in.v_r, 2.0 / (g + 1.0) * U, 1e-7 * U);
        EXPECT_NEAR(in.p, 2.0 / (g + 1.0) * rho0 * U * U, 1e-7 * rho0 * U * U);
        const SedovSolution::Profile out = s.at(R * (1.0 + 1e-10), t);
        EXPECT_EQ(out.rho, rho0);
        EXPECT_EQ(out.v_r, 0.0);
        EXPECT_EQ(out.p, 0.0);
    }
}

TEST(SedovSolution, EnergyIntegralRecoversE) {
    // sigma_d Int_0^R (rho v^2 / 2 + p / (gamma-1)) r^(d-1) dr with sigma = 2 (both sides of
    // the plane), 2 pi, 4 pi, by composite Simpson on 20000 intervals in r (independent of the
    // solver's own quadrature in V): the profile's steepest scale near the shock is ~0.02 R_s,
    // so the quadrature error is < 1e-9; 1e-7 relative.
    for (const Case& c : all_cases) {
        SCOPED_TRACE(c.dim);
        SCOPED_TRACE(c.gamma);
        const double E = 2.5, rho0 = 0.7, t = 0.3;
        const SedovSolution s(c.dim, c.gamma, E, rho0);
        const double R = s.shockRadius(t);
        const int n = 20000;
        const double dr = R / n;
        double sum = 0.0;
        for (int k = 0; k <= n; ++k) {
            const double r = R * k / n; // exactly R at k = n (k * dr may land outside)
            const SedovSolution::Profile q = s.at(r, t);
            const double e = 0.5 * q.rho * q.v_r * q.v_r + q.p / (c.gamma - 1.0);
            const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
            sum += w * e * std::pow(r, c.dim - 1);
        }
        const double sigma = c.dim == 1 ? 2.0 : (c.dim == 2 ? 2.0 * pi : 4.0 * pi);
        EXPECT_NEAR(sigma * sum * dr / 3.0, E, 1e-7 * E);
    }
}

TEST(SedovSolution, SatisfiesEulerEquations) {
    // Central differences of the profile in r and t (steps 1e-5 R_s and 1e-5 t: truncation
    // ~ (1e-5 / 0.02)^2 < 1e-6 of each term, round-off ~ 1e-11) must satisfy continuity,
    // momentum and entropy advection in d dimensions; residuals below 1e-5 of the largest term.
    for (const Case& c : all_cases) {
        SCOPED_TRACE(c.dim);
        SCOPED_TRACE(c.gamma);
        const double g = c.gamma, t = 0.3;
        const SedovSolution s(c.dim, g, 2.5, 0.7);
        const double R = s.shockRadius(t);
        for (const double lambda : {0.3, 0.6, 0.85, 0.95, 0.99}) {
            SCOPED_TRACE(lambda);
            const double r = lambda * R, dr = 1e-5 * R, dt = 1e-5 * t;
            const SedovSolution::Profile q = s.at(r, t);
            const SedovSolution::Profile rp = s.at(r + dr, t), rm = s.at(r - dr, t);
            const SedovSolution::Profile tp = s.at(r, t + dt), tm = s.at(r, t - dt);
            const double jm = c.dim - 1;
            const auto flux = [&](const SedovSolution::Profile& x, double rr) {
                return std::pow(rr, jm) * x.rho * x.v_r;
            };
            const double drho_dt = (tp.rho - tm.rho) / (2.0 * dt);
            const double div = (flux(rp, r + dr) - flux(rm, r - dr)) / (2.0 * dr) / std::pow(r, jm);
            EXPECT_LT(std::abs(drho_dt + div), 1e-5 * (std::abs(drho_dt) + std::abs(div)));

            const double dv_dt = (tp.v_r - tm.v_r) / (2.0 * dt);
            const double adv = q.v_r * (rp.v_r - rm.v_r) / (2.0 * dr);
            const double grad = (rp.p - rm.p) / (2.0 * dr) / q.rho;
            EXPECT_LT(std::abs(dv_dt + adv + grad),
                      1e-5 * (std::abs(dv_dt) + std::abs(adv) + std::abs(grad)));

            const auto entropy = [&](const SedovSolution::Profile& x) {
                return std::log(x.p) - g * std::log(x.rho);
            };
            const double ds_dt = (entropy(tp) - entropy(tm)) / (2.0 * dt);
            const double ds_adv = q.v_r * (entropy(rp) - entropy(rm)) / (2.0 * dr);
            EXPECT_LT(std::abs(ds_dt + ds_adv), 1e-5 * (std::abs(ds_dt) + std::abs(ds_adv)));
        }
    }
}

TEST(SedovSolution, SedovTablesGamma14) {
    // f = v / v_2, g = rho / rho_2, h = p / p_2 against Kamm 2000's recomputation of Sedov's
    // tables (four decimals). lambda is printed to four decimals too, so the bound is half a
    // unit in f, g, h plus 5e-5 times the slope (<= 20 near the shock): 1.1e-3 there,
    // 2e-4 where lambda < 0.9.
    struct Row {
        int dim;
        double lambda, f, g, h;
    };
    const Row rows[] = {
        {3, 0.9913, 0.9814, 0.8388, 0.9116}, {3, 0.9342, 0.8745, 0.3248, 0.5929},
        {3, 0.8359, 0.7398, 0.0968, 0.4273}, {3, 0.6788, 0.5844, 0.0174, 0.3732},
        {3, 0.4560, 0.3909, 0.0009, 0.3656}, {3, 0.2000, 0.1714, 0.0000, 0.3655},
        {2, 0.9802, 0.9645, 0.7651, 0.8658}, {2, 0.9295, 0.8812, 0.4233, 0.6513},
        {2, 0.8442, 0.7638, 0.1892, 0.4884}, {2, 0.6390, 0.5521, 0.0362, 0.3867},
        {2, 0.3654, 0.3133, 0.0021, 0.3732}, {2, 0.1000, 0.0857, 0.0000, 0.3729},
        {1, 0.9797, 0.9699, 0.8620, 0.9159}, {1, 0.9013, 0.8598, 0.5159, 0.6922},
        {1, 0.7419, 0.6677, 0.2201, 0.4905}, {1, 0.5396, 0.4682, 0.0826, 0.4112},
        {1, 0.3480, 0.2988, 0.0263, 0.3929}, {1, 0.1040, 0.0891, 0.0013, 0.3900},
    };
    for (const Row& row : rows) {
        SCOPED_TRACE(row.dim);
        SCOPED_TRACE(row.lambda);
        const double g = 1.4, t = 1.0;
        const SedovSolution s(row.dim, g, 1.0, 1.0);
        const double R = s.shockRadius(t), U = s.shockSpeed(t);
        const SedovSolution::Profile q = s.at(row.lambda * R, t);
        const double tol = row.lambda > 0.9 ? 1.1e-3 : 2e-4;
        EXPECT_NEAR(q.v_r / (2.0 * U / (g + 1.0)), row.f, tol);
        EXPECT_NEAR(q.rho / ((g + 1.0) / (g - 1.0)), row.g, tol);
        EXPECT_NEAR(q.p / (2.0 * U * U / (g + 1.0)), row.h, tol);
    }
}

TEST(SedovSolution, CentreLimit) {
    // At the centre the gas is at rest and empty, with finite pressure (h = 0.3655 for
    // gamma = 1.4 in 3D, Sedov's table); points near the centre approach that limit.
    const SedovSolution s(3, 1.4, 1.0, 1.0);
    const double U = s.shockSpeed(1.0);
    const double p_2 = 2.0 * U * U / 2.4;
    const SedovSolution::Profile c = s.at(0.0, 1.0);
    EXPECT_EQ(c.rho, 0.0);
    EXPECT_EQ(c.v_r, 0.0);
    EXPECT_NEAR(c.p / p_2, 0.3655, 5e-5);
    const SedovSolution::Profile near = s.at(1e-8 * s.shockRadius(1.0), 1.0);
    EXPECT_NEAR(near.p, c.p, 1e-12 * c.p);
    EXPECT_LT(near.rho, 1e-50);
}

TEST(SedovSolution, GammaTwoIsContinuous) {
    // gamma = 2 takes Kamm & Timmes's special-exponent branch; alpha there must match the
    // cubic through the general formula's values at gamma = 2 -+ 1e-3, 2e-3 (interpolation
    // error ~ 1e-12 times the fourth derivative; the general branch loses ~ eps / |2 - gamma|).
    for (int dim = 1; dim <= 3; ++dim) {
        SCOPED_TRACE(dim);
        const auto alpha = [dim](double g) { return SedovSolution(dim, g, 1.0, 1.0).alpha(); };
        const double cubic = (2.0 / 3.0) * (alpha(1.999) + alpha(2.001)) -
                             (1.0 / 6.0) * (alpha(1.998) + alpha(2.002));
        EXPECT_NEAR(alpha(2.0), cubic, 1e-9 * cubic);
    }
}

TEST(SedovSolution, RejectsUnsupportedParameters) {
    EXPECT_THROW(SedovSolution(4, 1.4, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(SedovSolution(3, 1.0, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(SedovSolution(3, 7.0, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(SedovSolution(3, 1.4, -1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(SedovSolution(3, 1.4, 1.0, 1.0).at(0.1, 0.0), std::invalid_argument);
}

} // namespace
