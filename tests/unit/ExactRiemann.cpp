//! \brief Exact Riemann solver against Toro's tables, jump conditions and vacuum cases.
//!
//! Reference values: E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics",
//! 3rd ed. (2009), Table 4.1 (initial data) and Table 4.3 (exact p*, u*, rho*_L, rho*_R),
//! gamma = 1.4; SWIFT's gamma = 5/3 Sod tube (p* = 0.293945, u* = 0.841195).
#include "analysis/ShockTube.hpp"
#include "riemann/Exact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

namespace {

using billow::kernels::riemann::Primitive1d;
using billow::kernels::riemann::sample;
using billow::kernels::riemann::StarRegion;
using billow::kernels::riemann::starRegion;
namespace Impl = billow::kernels::riemann::Impl;

struct ToroCase {
    const char* name;
    Primitive1d L, R;
    double p, u, rho_L, rho_R; // Toro Table 4.3
};

// Toro prints six significant figures; test 5's inputs are test 3 and 4 star states rounded to
// six figures, which moves its answer by up to 3e-6 relative (u* = 8.689774 against 8.68975).
// 2e-5 relative covers both; test 2's values have fewer figures and use an absolute bound.
constexpr double table_rel = 2e-5;

void expectRel(double actual, double expected, double rel) {
    EXPECT_NEAR(actual, expected, rel * std::abs(expected));
}

TEST(ExactRiemann, ToroTable43) {
    const ToroCase cases[] = {
        {"1 (Sod)", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557},
        {"3", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924},
        {"4", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511},
        {"5",
         {5.99924, 19.5975, 460.894},
         {5.99242, -6.19633, 46.0950},
         1691.64,
         8.68975,
         14.2823,
         31.0426},
    };
    for (const ToroCase& c : cases) {
        SCOPED_TRACE(c.name);
        const StarRegion s = starRegion(c.L, c.R, 1.4);
        EXPECT_TRUE(s.converged);
        EXPECT_FALSE(s.vacuum);
        EXPECT_LE(s.iterations, 10);
        expectRel(s.p, c.p, table_rel);
        expectRel(s.u, c.u, table_rel);
        expectRel(s.rho_L, c.rho_L, table_rel);
        expectRel(s.rho_R, c.rho_R, table_rel);
    }
}

TEST(ExactRiemann, ToroTest2StrongRarefactions) {
    // The "123 problem": p* = 0.00189, u* = 0, rho* = 0.02185 (printed to 5e-6); u* = 0 holds
    // to round-off by symmetry.
    const StarRegion s = starRegion({1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 1.4);
    EXPECT_TRUE(s.converged);
    EXPECT_FALSE(s.vacuum);
    EXPECT_NEAR(s.p, 0.00189, 5e-6);
    EXPECT_NEAR(s.u, 0.0, 1e-14);
    EXPECT_NEAR(s.rho_L, 0.02185, 5e-6);
    EXPECT_NEAR(s.rho_R, 0.02185, 5e-6);
}

TEST(ExactRiemann, GalileanInvariance) {
    // Toro's test 3 seen from the frame moving at u = -19.59745 (his stationary-contact
    // variant): the same p* and densities, u* shifted by the frame velocity, so |u*| is below
    // the 5e-5 to which Table 4.3 prints 19.5975. Agreement to 1e-10 is the solver tolerance.
    const double w = -19.59745;
    const StarRegion a = starRegion({1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 1.4);
    const StarRegion b = starRegion({1.0, w, 1000.0}, {1.0, w, 0.01}, 1.4);
    expectRel(b.p, a.p, 1e-10);
    EXPECT_NEAR(b.u, a.u + w, 1e-9);
    expectRel(b.rho_L, a.rho_L, 1e-10);
    expectRel(b.rho_R, a.rho_R, 1e-10);
    EXPECT_LT(std::abs(b.u), 5e-5);
}

TEST(ExactRiemann, SodGamma53) {
    // SWIFT's gamma = 5/3 Sod values, printed to six figures (half a unit <= 1.7e-6 relative).
    const StarRegion s = starRegion({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 5.0 / 3.0);
    EXPECT_TRUE(s.converged);
    expectRel(s.p, 0.293945, 2e-6);
    expectRel(s.u, 0.841195, 2e-6);
}

// |f(p*)| (Toro eq. 4.5) relative to the size of its terms.
double relativeResidual(const Primitive1d& L, const Primitive1d& R, double gamma, double p) {
    const auto f_L = Impl::pressureFunction(p, L, Impl::soundSpeed(L, gamma), gamma);
    const auto f_R = Impl::pressureFunction(p, R, Impl::soundSpeed(R, gamma), gamma);
    const double du = R.u - L.u;
    const double scale = std::abs(f_L.f) + std::abs(f_R.f) + std::abs(du);
    return scale > 0.0 ? std::abs(f_L.f + f_R.f + du) / scale : 0.0; // 0: equal states
}

TEST(ExactRiemann, ConvergesAcrossParameterSweep) {
    // gamma 1.1 to 3, pressure ratios 1e-10 to 1e10, density ratios 1e-8 to 1e8, velocity
    // jumps from a head-on collision at 100 sound speeds to 0.999999 of the vacuum threshold
    // (p* down to ~1e-45 p_L): every case converges in a few Newton steps to the root of f
    // (relative residual 1e-10: cancellation near vacuum costs ~1e-11) and samples physically.
    int cases = 0;
    for (const double gamma : {1.1, 1.4, 5.0 / 3.0, 3.0}) {
        for (int ip = -10; ip <= 10; ip += 2) {
            for (int ir = -8; ir <= 8; ir += 2) {
                for (const double jump : {-100.0, -10.0, -1.0, 0.0, 0.5, 0.99, 0.999999}) {
                    const Primitive1d L = {1.0, 0.0, 1.0};
                    Primitive1d R = {std::pow(10.0, ir), 0.0, std::pow(10.0, ip)};
                    const double a_sum = Impl::soundSpeed(L, gamma) + Impl::soundSpeed(R, gamma);
                    R.u = jump > 0.0 ? jump * 2.0 / (gamma - 1.0) * a_sum : jump * a_sum;
                    const StarRegion s = starRegion(L, R, gamma);
                    ASSERT_FALSE(s.vacuum);
                    ASSERT_TRUE(s.converged) << gamma << " " << ip << " " << ir << " " << jump;
                    EXPECT_LE(s.iterations, 20);
                    EXPECT_GT(s.p, 0.0);
                    EXPECT_LT(relativeResidual(L, R, gamma, s.p), 1e-10);
                    for (int k = -50; k <= 50; ++k) {
                        const Primitive1d W = sample(L, R, s, gamma, 4.0 * k);
                        ASSERT_TRUE(W.rho >= 0.0 && W.p >= 0.0 && std::isfinite(W.u));
                    }
                    ++cases;
                }
            }
        }
    }
    EXPECT_EQ(cases, 4 * 11 * 9 * 7);
}

TEST(ExactRiemann, ExtremeStates) {
    // Pressure ratio 1e20 both ways and density ratio 1e12 against a strong collision.
    const double gamma = 1.4;
    const Primitive1d states[][2] = {
        {{1.0, 0.0, 1e10}, {1.0, 0.0, 1e-10}},
        {{1.0, 0.0, 1e-10}, {1.0, 0.0, 1e10}},
        {{1e-6, 3.0, 1.0}, {1e6, -3.0, 1.0}},
    };
    for (const auto& lr : states) {
        const StarRegion s = starRegion(lr[0], lr[1], gamma);
        ASSERT_TRUE(s.converged);
        EXPECT_LE(s.iterations, 20);
        EXPECT_LT(relativeResidual(lr[0], lr[1], gamma, s.p), 1e-12);
    }
}

// Conserved density, momentum and energy and their fluxes.
struct Conserved {
    double mass, momentum, energy;
};
Conserved conserved(const Primitive1d& W, double gamma) {
    return {W.rho, W.rho * W.u, W.p / (gamma - 1.0) + 0.5 * W.rho * W.u * W.u};
}
Conserved flux(const Primitive1d& W, double gamma) {
    const Conserved U = conserved(W, gamma);
    return {W.rho * W.u, W.rho * W.u * W.u + W.p, W.u * (U.energy + W.p)};
}

TEST(ExactRiemann, SodShockSatisfiesRankineHugoniot) {
    // Locate the right shock of Sod by scanning the sampled density, take its speed from the
    // mass jump, and check the momentum and energy jumps S [U] = [F(U)] (to 1e-10: the states
    // either side are the solver's, exact to round-off) without the solver's shock formula.
    const double gamma = 1.4;
    const Primitive1d L = {1.0, 0.0, 1.0}, R = {0.125, 0.0, 0.1};
    const StarRegion star = starRegion(L, R, gamma);
    const double ds = 1e-6;
    double s = star.u + ds;
    while (sample(L, R, star, gamma, s).rho != R.rho && s < 10.0)
        s += ds;
    ASSERT_LT(s, 10.0);
    const Primitive1d a = sample(L, R, star, gamma, s - 2.0 * ds);
    const Primitive1d b = sample(L, R, star, gamma, s + ds);
    const Conserved Ua = conserved(a, gamma), Ub = conserved(b, gamma);
    const Conserved Fa = flux(a, gamma), Fb = flux(b, gamma);
    const double S = (Fb.mass - Fa.mass) / (Ub.mass - Ua.mass);
    EXPECT_NEAR(S, s, 2.0 * ds); // the scan found the jump where the mass balance puts it
    EXPECT_NEAR(S * (Ub.momentum - Ua.momentum), Fb.momentum - Fa.momentum,
                1e-10 * std::abs(Fb.momentum - Fa.momentum));
    EXPECT_NEAR(S * (Ub.energy - Ua.energy), Fb.energy - Fa.energy,
                1e-10 * std::abs(Fb.energy - Fa.energy));
    // The known Sod right-shock speed, 1.75215.
    EXPECT_NEAR(S, 1.75215, 1e-5);

    // Contact: pressure and velocity continuous, density jumps from rho*_L to rho*_R.
    const Primitive1d c_l = sample(L, R, star, gamma, star.u - 1e-9);
    const Primitive1d c_r = sample(L, R, star, gamma, star.u + 1e-9);
    EXPECT_DOUBLE_EQ(c_l.p, c_r.p);
    EXPECT_DOUBLE_EQ(c_l.u, c_r.u);
    EXPECT_DOUBLE_EQ(c_l.rho, star.rho_L);
    EXPECT_DOUBLE_EQ(c_r.rho, star.rho_R);
}

TEST(ExactRiemann, SodRarefactionIsIsentropicAndContinuous) {
    // Inside the left fan p / rho^gamma and u + 2 a / (gamma - 1) keep their left values
    // (Toro §4.4.2); the fan joins L at its head and the star state at its tail.
    const double gamma = 1.4;
    const Primitive1d L = {1.0, 0.0, 1.0}, R = {0.125, 0.0, 0.1};
    const StarRegion star = starRegion(L, R, gamma);
    const double a_L = std::sqrt(gamma * L.p / L.rho);
    const double a_star = std::sqrt(gamma * star.p / star.rho_L);
    const double head = L.u - a_L, tail = star.u - a_star;
    const double K = L.p / std::pow(L.rho, gamma);
    const double J = L.u + 2.0 * a_L / (gamma - 1.0);
    for (int k = 0; k <= 100; ++k) {
        const double s = head + (tail - head) * k / 100.0;
        const Primitive1d W = sample(L, R, star, gamma, s);
        EXPECT_NEAR(W.p / std::pow(W.rho, gamma), K, 1e-12 * K);
        EXPECT_NEAR(W.u + 2.0 * std::sqrt(gamma * W.p / W.rho) / (gamma - 1.0), J, 1e-12 * J);
    }
    const Primitive1d h = sample(L, R, star, gamma, head + 1e-12);
    EXPECT_NEAR(h.rho, L.rho, 1e-10);
    const Primitive1d t = sample(L, R, star, gamma, tail - 1e-12);
    EXPECT_NEAR(t.rho, star.rho_L, 1e-10);
    EXPECT_NEAR(t.u, star.u, 1e-10);
    EXPECT_NEAR(t.p, star.p, 1e-10);
}

void expectPhysical(const Primitive1d& W) {
    EXPECT_TRUE(std::isfinite(W.rho) && std::isfinite(W.u) && std::isfinite(W.p));
    EXPECT_GE(W.rho, 0.0);
    EXPECT_GE(W.p, 0.0);
}

TEST(ExactRiemann, GeneratedVacuum) {
    // (1, -5, 0.4) / (1, 5, 0.4), gamma = 1.4: u_R - u_L = 10 exceeds 4 a / (gamma - 1) = 7.48,
    // so vacuum opens between S*_L = u_L + 2 a / (gamma-1) and S*_R = u_R - 2 a / (gamma-1)
    // (Toro §4.6.3).
    const double gamma = 1.4;
    const Primitive1d L = {1.0, -5.0, 0.4}, R = {1.0, 5.0, 0.4};
    const StarRegion star = starRegion(L, R, gamma);
    EXPECT_TRUE(star.vacuum);
    EXPECT_TRUE(star.converged);
    const double a = std::sqrt(gamma * 0.4);
    const double front_L = L.u + 2.0 * a / (gamma - 1.0);
    const double front_R = R.u - 2.0 * a / (gamma - 1.0);
    for (int k = 0; k <= 400; ++k) {
        const double s = -10.0 + 20.0 * k / 400.0;
        const Primitive1d W = sample(L, R, star, gamma, s);
        expectPhysical(W);
        if (s > front_L && s < front_R) {
            EXPECT_EQ(W.rho, 0.0);
            EXPECT_EQ(W.p, 0.0);
        }
    }
    const Primitive1d far_l = sample(L, R, star, gamma, -10.0);
    const Primitive1d far_r = sample(L, R, star, gamma, 10.0);
    EXPECT_EQ(far_l.rho, L.rho);
    EXPECT_EQ(far_r.u, R.u);
    // Density falls continuously to zero at the vacuum fronts.
    EXPECT_LT(sample(L, R, star, gamma, front_L - 1e-6).rho, 1e-10);
    EXPECT_LT(sample(L, R, star, gamma, front_R + 1e-6).rho, 1e-10);
}

TEST(ExactRiemann, VacuumInitialStates) {
    // Right vacuum (Toro §4.6.1): L, then a fan to S*_L = u_L + 2 a_L / (gamma-1), then vacuum;
    // left vacuum (§4.6.2) mirrors it.
    const double gamma = 5.0 / 3.0;
    const Primitive1d gas = {1.0, 0.5, 1.0}, vac = {0.0, 0.0, 0.0};
    const double a = std::sqrt(gamma);
    const StarRegion right = starRegion(gas, vac, gamma);
    EXPECT_TRUE(right.vacuum);
    const double front = gas.u + 2.0 * a / (gamma - 1.0);
    for (int k = 0; k <= 200; ++k) {
        const double s = -5.0 + 12.0 * k / 200.0;
        const Primitive1d W = sample(gas, vac, right, gamma, s);
        expectPhysical(W);
        if (s <= gas.u - a) {
            EXPECT_EQ(W.rho, gas.rho);
        } else if (s >= front) {
            EXPECT_EQ(W.rho, 0.0);
        } else { // fan: Riemann invariant J+ of the left state
            EXPECT_NEAR(W.u + 2.0 * std::sqrt(gamma * W.p / W.rho) / (gamma - 1.0), front,
                        1e-12 * front);
        }
    }
    const Primitive1d mirror = {1.0, -0.5, 1.0};
    const StarRegion left = starRegion(vac, mirror, gamma);
    EXPECT_TRUE(left.vacuum);
    for (int k = 0; k <= 200; ++k) {
        const double s = -5.0 + 12.0 * k / 200.0;
        const Primitive1d W = sample(vac, mirror, left, gamma, -s);
        const Primitive1d V = sample(gas, vac, right, gamma, s);
        EXPECT_DOUBLE_EQ(W.rho, V.rho);
        EXPECT_DOUBLE_EQ(W.u, -V.u);
        EXPECT_DOUBLE_EQ(W.p, V.p);
    }
}

TEST(ShockTube, ProfileMatchesSample) {
    // The host wrapper samples at (x - x0) / t and returns the initial data at t = 0.
    const Primitive1d L = {1.0, 0.0, 1.0}, R = {0.125, 0.0, 0.1};
    const double gamma = 1.4, x0 = 0.5, t = 0.2;
    std::vector<double> x;
    for (int k = 0; k <= 100; ++k)
        x.push_back(0.01 * k);
    const billow::analysis::ShockTubeProfile prof =
        billow::analysis::shockTubeProfile(L, R, gamma, x0, t, x);
    ASSERT_EQ(prof.rho.size(), x.size());
    const StarRegion star = starRegion(L, R, gamma);
    for (std::size_t k = 0; k < x.size(); ++k) {
        const Primitive1d W = sample(L, R, star, gamma, (x[k] - x0) / t);
        EXPECT_EQ(prof.rho[k], W.rho);
        EXPECT_EQ(prof.u[k], W.u);
        EXPECT_EQ(prof.p[k], W.p);
    }
    const billow::analysis::ShockTube tube(L, R, gamma, x0);
    EXPECT_EQ(tube.at(0.4, 0.0).rho, L.rho);
    EXPECT_EQ(tube.at(0.6, 0.0).rho, R.rho);
    EXPECT_EQ(tube.star().p, star.p);
}

} // namespace
