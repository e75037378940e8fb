//! \brief Sedov-Taylor blast: Kamm & Timmes 2007 parametric solution and its energy integral.
//!
//! J. R. Kamm and F. X. Timmes, LA-UR-07-2849 (2007), with omega = 0 and j = d. In the
//! similarity variable V (u = V r / t, Sedov's V), with x1 = a V, x2 = b (c V - 1),
//! x3 = d (1 - e V), x4 = b (1 - (j+2) V / 2) (their eqs. 29-37):
//!   lambda = r / R_s = x1^-a0 x2^-a2 x3^-a1                           (eq. 38)
//!   g = rho / rho_2  = x2^a3 x3^a4 x4^a5                              (eq. 40, omega = 0)
//!   h = p / p_2      = x1^(a0 j) x3^(a4 - 2 a1) x4^(1 + a5)           (eq. 41, omega = 0)
//! between V0 = 2 / ((j+2) gamma) (centre, x2 = 0) and V2 = 4 / ((j+2)(gamma+1)) (shock, all
//! x = 1). For gamma = 2 (a4, a5 ~ 1/(2 - gamma) diverge) the special forms of Kamm & Timmes
//! §2 / Sedov's book eqs. 23-25 replace x3 by x4 in lambda and g, h pick up exp(pp3).
//! The post-shock state is the strong-shock Rankine-Hugoniot one: rho_2 = rho0 (g+1)/(g-1),
//! u_2 = 2 U_s / (g+1), p_2 = 2 rho0 U_s^2 / (g+1) (Kamm & Timmes eqs. 13-18).
//! Energy (Kamm & Timmes §2 energy integrals, written in lambda):
//!   E = sigma_d rho0 R_s^(d+2) / t^2 * Int_0^1 [b g V^2 lambda^(d+1) / 2
//!                                                + z h lambda^(d-1) / (gamma-1)] dlambda,
//! z = 8 / ((d+2)^2 (gamma+1)), sigma_d = 2, 2 pi, 4 pi; so alpha is sigma_d times the
//! integral, taken in V from V0 to V2 where the integrand has an integrable power-law
//! singularity at V0 that tanh-sinh quadrature handles without special treatment.
#include "analysis/SedovSolution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace billow::analysis {

namespace {

constexpr double pi = 3.14159265358979323846;

// Double-exponential (tanh-sinh) quadrature of F over an interval of length len, F taking the
// distances (d_a, d_b) of the node from both ends so that endpoint singularities are evaluated
// without cancellation (Takahasi & Mori 1974). Halves the step until two levels agree to 1e-14.
template <class F>
double tanhSinh(double len, const F& f) {
    constexpr double tau_max = 6.0;
    double previous = 0.0;
    for (int level = 2; level <= 10; ++level) {
        const double step = std::ldexp(1.0, -level);
        const int n = static_cast<int>(tau_max / step);
        double sum = 0.0;
        for (int k = -n; k <= n; ++k) {
            const double tau = k * step;
            const double y = 0.5 * pi * std::sinh(tau);
            const double d_a = len / (1.0 + std::exp(-2.0 * y));
            const double d_b = len / (1.0 + std::exp(2.0 * y));
            const double e2 = std::exp(-2.0 * std::abs(y));
            const double w =
                step * 0.5 * len * 0.5 * pi * std::cosh(tau) * 4.0 * e2 / ((1.0 + e2) * (1.0 + e2));
            if (d_a > 0.0 && d_b > 0.0 && w > 0.0)
                sum += w * f(d_a, d_b);
        }
        if (level > 2 && std::abs(sum - previous) <= 1e-14 * std::abs(sum))
            return sum;
        previous = sum;
    }
    return previous;
}

} // namespace

SedovSolution::SedovSolution(int dim, double gamma, double E, double rho0)
    : _dim(dim), _gamma(gamma), _E(E), _rho0(rho0) {
    if (dim < 1 || dim > 3)
        throw std::invalid_argument("SedovSolution: dimension must be 1, 2 or 3, got " +
                                    std::to_string(dim));
    if (!(gamma > 1.0))
        throw std::invalid_argument("SedovSolution: gamma must exceed 1, got " +
                                    std::to_string(gamma));
    if (!(E > 0.0) || !(rho0 > 0.0))
        throw std::invalid_argument("SedovSolution: E and rho0 must be positive");
    const double j = dim;
    const double xg2 = j + 2.0;
    _v0 = 2.0 / (xg2 * gamma);
    _v2 = 4.0 / (xg2 * (gamma + 1.0));
    // Kamm & Timmes: V2 < V* = 2 / ((gamma-1) j + 2) is the standard case; only d = 3
    // can leave it (gamma >= 7: singular at 7, vacuum core above).
    const double v_star = 2.0 / ((gamma - 1.0) * j + 2.0);
    if (!(_v2 < v_star - 1e-4 * v_star))
        throw std::invalid_argument("SedovSolution: gamma = " + std::to_string(gamma) +
                                    " in 3D has a singular or vacuum core (gamma >= 7); "
                                    "not implemented");
    // gamma within 1e-7 of 2 uses the special forms: the general ones lose ~ eps/|2 - gamma|
    // through exponents ~ 1/(2 - gamma), the special ones are off by O(2 - gamma).
    _gamma_two = std::abs(2.0 - gamma) < 1e-7;

    // Exponents (Kamm & Timmes eqs. 42-47 with omega = 0).
    const double denom2 = 2.0 * (gamma - 1.0) + j;
    const double denom3 = j * (2.0 - gamma);
    _a0 = 2.0 / xg2;
    _a2 = -(gamma - 1.0) / denom2;
    _a1 = xg2 * gamma / (2.0 + j * (gamma - 1.0)) *
          (2.0 * j * (2.0 - gamma) / (gamma * xg2 * xg2) - _a2);
    _a3 = j / denom2;
    _a4 = _gamma_two ? 0.0 : xg2 * j * _a1 / denom3;
    _a5 = _gamma_two ? 0.0 : -2.0 * j / denom3;
    // Coefficients (Kamm & Timmes eqs. 33-37 with omega = 0).
    _a = 0.25 * xg2 * (gamma + 1.0);
    _b = (gamma + 1.0) / (gamma - 1.0);
    _c = 0.5 * xg2 * gamma;
    _d = xg2 * (gamma + 1.0) / (xg2 * (gamma + 1.0) - 2.0 * (2.0 + j * (gamma - 1.0)));
    _e = 0.5 * (2.0 + j * (gamma - 1.0));

    const double sigma = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * pi : 4.0 * pi);
    _alpha = sigma * energyIntegral();
    _xi0 = std::pow(_alpha, -1.0 / xg2);
}

SedovSolution::Similarity SedovSolution::similarity(double dv0) const {
    const double j = _dim;
    const double v = _v0 + dv0;
    const double x1 = _a * v;
    const double x2 = _b * _c * dv0; // c V0 = 1 exactly, so x2 is formed without cancellation
    const double x3 = _d * (1.0 - _e * v);
    const double x4 = _b * (1.0 - 0.5 * (j + 2.0) * v);
    const double ln_x1 = std::log(x1), ln_x2 = std::log(x2);
    const double ln_x3 = std::log(x3), ln_x4 = std::log(x4);
    Similarity s;
    if (!_gamma_two) {
        s.ln_lambda = -_a0 * ln_x1 - _a2 * ln_x2 - _a1 * ln_x3;
        // dv0 * d/dV of ln_lambda; the x2 term is exactly -a2 since d x2/dV = b c.
        s.dlnl_dlndv = -_a0 * _a * dv0 / x1 - _a2 + _a1 * _d * _e * dv0 / x3;
        s.g = std::exp(_a3 * ln_x2 + _a4 * ln_x3 + _a5 * ln_x4);
        s.h = std::exp(_a0 * j * ln_x1 + (_a4 - 2.0 * _a1) * ln_x3 + (1.0 + _a5) * ln_x4);
    } else {
        // Kamm & Timmes omega_3 case (Sedov's book eqs. 23-25) with omega = 0.
        const double beta0 = 1.0 / (2.0 * _e);
        const double pp2 = 1.0 - 4.0 * beta0;
        const double c6 = 0.5 * (_gamma + 1.0);
        const double pp3 = -j * _gamma * (_gamma + 1.0) * beta0 * (1.0 - x1) / (c6 - x1);
        const double pp4 = 2.0 * (j * (_gamma - 1.0) - _gamma) * beta0;
        s.ln_lambda = -_a0 * ln_x1 - _a2 * ln_x2 - _a1 * ln_x4;
        s.dlnl_dlndv = -_a0 * _a * dv0 / x1 - _a2 + _a1 * _b * 0.5 * (j + 2.0) * dv0 / x4;
        s.g = std::exp(_a3 * ln_x2 + pp2 * ln_x4 + pp3);
        s.h = std::exp(_a0 * j * ln_x1 + pp4 * ln_x4 + pp3);
    }
    s.dlnl_dv = s.dlnl_dlndv / dv0;
    return s;
}

double SedovSolution::energyIntegral() const {
    const double j = _dim;
    const double z = 8.0 / ((j + 2.0) * (j + 2.0) * (_gamma + 1.0));
    return tanhSinh(_v2 - _v0, [&](double dv0, double) {
        const Similarity s = similarity(dv0);
        const double v = _v0 + dv0;
        // lambda^k dlambda/dV = exp((k + 1) ln lambda) dln(lambda)/dV
        const double kinetic = 0.5 * _b * s.g * v * v * std::exp((j + 2.0) * s.ln_lambda);
        const double thermal = z * s.h / (_gamma - 1.0) * std::exp(j * s.ln_lambda);
        return (kinetic + thermal) * s.dlnl_dv;
    });
}

double SedovSolution::shockRadius(double t) const {
    return _xi0 * std::pow(_E * t * t / _rho0, 1.0 / (_dim + 2.0));
}

double SedovSolution::shockSpeed(double t) const {
    return 2.0 / (_dim + 2.0) * shockRadius(t) / t;
}

SedovSolution::Profile SedovSolution::at(double r, double t) const {
    if (!(t > 0.0) || !(r >= 0.0))
        throw std::invalid_argument("SedovSolution::at: needs t > 0 and r >= 0");
    const double R_s = shockRadius(t);
    const double U_s = shockSpeed(t);
    const double rho_2 = _rho0 * _b;
    const double p_2 = 2.0 * _rho0 * U_s * U_s / (_gamma + 1.0);
    if (r > R_s)
        return {_rho0, 0.0, 0.0};
    if (r == R_s)
        return {rho_2, 2.0 * U_s / (_gamma + 1.0), p_2};
    if (r == 0.0)
        return {0.0, 0.0, p_2 * similarity(0.0).h};
    // Solve ln lambda(V0 + e^y) = ln(r / R_s) for y = ln(V - V0). ln lambda rises
    // monotonically in y, like -a2 y as y -> -inf: expand a bracket downwards, then Newton
    // safeguarded by bisection.
    const double target = std::log(r / R_s);
    double y_hi = std::log(_v2 - _v0);
    double y_lo = y_hi - 1.0;
    while (similarity(std::exp(y_lo)).ln_lambda > target)
        y_lo = y_hi - 2.0 * (y_hi - y_lo);
    double y = 0.5 * (y_lo + y_hi);
    for (int it = 0; it < 200; ++it) {
        const Similarity s = similarity(std::exp(y));
        const double F = s.ln_lambda - target;
        if (F == 0.0)
            break;
        if (F > 0.0)
            y_hi = y;
        else
            y_lo = y;
        double y_new = y - F / s.dlnl_dlndv;
        if (!(y_new > y_lo && y_new < y_hi))
            y_new = 0.5 * (y_lo + y_hi);
        const bool done = std::abs(y_new - y) <=
                          4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(y));
        y = y_new;
        if (done)
            break;
    }
    const double dv0 = std::exp(y);
    const Similarity s = similarity(dv0);
    return {rho_2 * s.g, (_v0 + dv0) * r / t, p_2 * s.h};
}

} // namespace billow::analysis
