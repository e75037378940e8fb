//! \brief Exact Riemann solver for the 1D Euler equations of an ideal gas (Toro 2009, ch. 4).
//!
//! E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed. (2009)
//! (equation numbers of that edition):
//! the pressure function f(p) = f_L(p) + f_R(p) + du (eqs. 4.5-4.8) and its derivative (4.37)
//! are solved for p* by Newton-Raphson (4.44), started from the adaptive PVRS / two-rarefaction
//! / two-shock guess (4.46-4.48, §9.5.1) and stopped on the relative change (4.45); u* from
//! (4.9); star densities from the shock (4.50, 4.57) and isentropic (4.53, 4.60) relations;
//! the self-similar solution W(x/t) is sampled as in §4.5 (shock speeds 4.52/4.59, fan head and
//! tail speeds 4.55/4.62, fan states 4.56/4.63). Vacuum (§4.6): a vacuum initial state on
//! either side, and vacuum generated when the pressure positivity condition (4.40),
//! 2 a_L/(gamma-1) + 2 a_R/(gamma-1) > u_R - u_L, fails.
//!
//! f is monotone increasing and concave in p (Toro §4.3.1). If f(min(p_L, p_R)) >= 0 both
//! waves are rarefactions and the two-rarefaction formula (4.46) is exact, so no iteration is
//! needed (this is also where near-vacuum states with p* ~ 1e-40 p_L live). Otherwise
//! p* > min(p_L, p_R) = lo, Newton iterates left of p* rise monotonically to it, and one from
//! the right lands left of it; the iteration keeps the bracket [lo, hi] and bisects (in log p
//! while it is wide) when a step leaves it, so every iterate stays positive.
//!
//! Preconditions: gamma > 1; rho >= 0; p > 0 wherever rho > 0. A state with rho <= 0 is vacuum.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels::riemann {

//! Primitive state of the 1D Euler equations.
struct Primitive1d {
    double rho; //!< mass density
    double u;   //!< velocity
    double p;   //!< pressure
};

//! The star region between the two non-linear waves, and how it was found.
struct StarRegion {
    double p;       //!< star pressure p* (0 with vacuum)
    double u;       //!< contact velocity u* (0, meaningless, with vacuum)
    double rho_L;   //!< density left of the contact (0 with vacuum)
    double rho_R;   //!< density right of the contact (0 with vacuum)
    bool vacuum;    //!< a vacuum state was given or is generated; p, u, rho_L, rho_R unused
    bool converged; //!< the Newton iteration met its tolerance (true with vacuum)
    int iterations; //!< Newton iterations (0 with vacuum or two rarefactions: exact formula)
};

//! Most Newton iterations before starRegion() gives up (converged = false).
constexpr int max_iterations = 100;
//! Relative change of p* below which the iteration stops (Toro's CHA, eq. 4.45).
constexpr double tolerance = 1e-12;

namespace Impl {

//! Ideal-gas sound speed a = sqrt(gamma p / rho).
BILLOW_FUNCTION double soundSpeed(const Primitive1d& W, double gamma) {
    return math::sqrt(gamma * W.p / W.rho);
}

//! f_K(p) and its derivative for one side (Toro eqs. 4.6-4.8 and 4.37).
struct PressureFunction {
    double f;  //!< f_K(p)
    double df; //!< f_K'(p)
};

//! f_K and f_K' for state W_K with sound speed a_K: shock branch for p > p_K, else rarefaction.
BILLOW_FUNCTION PressureFunction pressureFunction(double p, const Primitive1d& W_K, double a_K,
                                                  double gamma) {
    if (p > W_K.p) {
        const double A_K = 2.0 / ((gamma + 1.0) * W_K.rho);
        const double B_K = (gamma - 1.0) / (gamma + 1.0) * W_K.p;
        const double q = math::sqrt(A_K / (p + B_K));
        return {(p - W_K.p) * q, q * (1.0 - 0.5 * (p - W_K.p) / (B_K + p))};
    }
    const double ratio = p / W_K.p;
    const double z = (gamma - 1.0) / (2.0 * gamma);
    return {2.0 * a_K / (gamma - 1.0) * (math::pow(ratio, z) - 1.0),
            math::pow(ratio, -(gamma + 1.0) / (2.0 * gamma)) / (W_K.rho * a_K)};
}

//! Two-rarefaction pressure (Toro 4.46): the exact p* when both waves are rarefactions.
BILLOW_FUNCTION double twoRarefactionPressure(const Primitive1d& L, const Primitive1d& R,
                                              double a_L, double a_R, double gamma) {
    const double z = (gamma - 1.0) / (2.0 * gamma);
    const double num = a_L + a_R - 0.5 * (gamma - 1.0) * (R.u - L.u);
    const double den = a_L / math::pow(L.p, z) + a_R / math::pow(R.p, z);
    return math::pow(num / den, 1.0 / z);
}

//! Starting p for Newton when at least one wave is a shock: Toro's adaptive choice (§9.5.1)
//! of PVRS (4.47) when the pressure ratio is under 2 and p_PV lies between p_L and p_R, else
//! two-rarefaction (4.46) if p_PV < min(p_L, p_R), else two-shock (4.48) evaluated at p_PV.
BILLOW_FUNCTION double initialGuess(const Primitive1d& L, const Primitive1d& R, double a_L,
                                    double a_R, double gamma) {
    const double du = R.u - L.u;
    const double p_min = L.p < R.p ? L.p : R.p;
    const double p_max = L.p < R.p ? R.p : L.p;
    double p_pv = 0.5 * (L.p + R.p) - 0.125 * du * (L.rho + R.rho) * (a_L + a_R);
    p_pv = p_pv > 0.0 ? p_pv : 0.0;
    if (p_max / p_min < 2.0 && p_pv >= p_min && p_pv <= p_max)
        return p_pv;
    if (p_pv < p_min)
        return twoRarefactionPressure(L, R, a_L, a_R, gamma);
    const double g_L =
        math::sqrt(2.0 / ((gamma + 1.0) * L.rho) / (p_pv + (gamma - 1.0) / (gamma + 1.0) * L.p));
    const double g_R =
        math::sqrt(2.0 / ((gamma + 1.0) * R.rho) / (p_pv + (gamma - 1.0) / (gamma + 1.0) * R.p));
    return (g_L * L.p + g_R * R.p - du) / (g_L + g_R);
}

//! Density behind the wave facing state W_K at star pressure p_star: shock (4.50, 4.57) or
//! isentropic rarefaction (4.53, 4.60).
BILLOW_FUNCTION double starDensity(double p_star, const Primitive1d& W_K, double gamma) {
    const double ratio = p_star / W_K.p;
    if (p_star > W_K.p) {
        const double g = (gamma - 1.0) / (gamma + 1.0);
        return W_K.rho * (ratio + g) / (g * ratio + 1.0);
    }
    return W_K.rho * math::pow(ratio, 1.0 / gamma);
}

//! State inside the left rarefaction fan at s = x/t (Toro 4.56), clipped at the vacuum front.
BILLOW_FUNCTION Primitive1d leftFan(const Primitive1d& L, double a_L, double gamma, double s) {
    double c = 2.0 / (gamma + 1.0) + (gamma - 1.0) / ((gamma + 1.0) * a_L) * (L.u - s);
    c = c > 0.0 ? c : 0.0;
    return {L.rho * math::pow(c, 2.0 / (gamma - 1.0)),
            2.0 / (gamma + 1.0) * (a_L + 0.5 * (gamma - 1.0) * L.u + s),
            L.p * math::pow(c, 2.0 * gamma / (gamma - 1.0))};
}

//! State inside the right rarefaction fan at s = x/t (Toro 4.63), clipped at the vacuum front.
BILLOW_FUNCTION Primitive1d rightFan(const Primitive1d& R, double a_R, double gamma, double s) {
    double c = 2.0 / (gamma + 1.0) - (gamma - 1.0) / ((gamma + 1.0) * a_R) * (R.u - s);
    c = c > 0.0 ? c : 0.0;
    return {R.rho * math::pow(c, 2.0 / (gamma - 1.0)),
            2.0 / (gamma + 1.0) * (-a_R + 0.5 * (gamma - 1.0) * R.u + s),
            R.p * math::pow(c, 2.0 * gamma / (gamma - 1.0))};
}

//! Vacuum: zero density and pressure; the velocity is undefined and reported as 0.
BILLOW_FUNCTION Primitive1d vacuumState() {
    return {0.0, 0.0, 0.0};
}

//! Sampling with vacuum (Toro §4.6): a left fan ending at S*_L = u_L + 2 a_L/(gamma-1) when
//! the left state is not vacuum, a right fan from S*_R = u_R - 2 a_R/(gamma-1) when the right
//! state is not vacuum, and vacuum between them.
BILLOW_FUNCTION Primitive1d sampleVacuum(const Primitive1d& L, const Primitive1d& R, double gamma,
                                         double s) {
    if (L.rho > 0.0) {
        const double a_L = soundSpeed(L, gamma);
        if (s <= L.u - a_L)
            return L;
        if (s < L.u + 2.0 * a_L / (gamma - 1.0))
            return leftFan(L, a_L, gamma, s);
    }
    if (R.rho > 0.0) {
        const double a_R = soundSpeed(R, gamma);
        if (s >= R.u + a_R)
            return R;
        if (s > R.u - 2.0 * a_R / (gamma - 1.0))
            return rightFan(R, a_R, gamma, s);
    }
    return vacuumState();
}

} // namespace Impl

//! True when the Riemann problem has vacuum: a vacuum initial state (rho <= 0), or vacuum
//! generated because the pressure positivity condition (Toro 4.40) fails.
BILLOW_FUNCTION bool hasVacuum(const Primitive1d& L, const Primitive1d& R, double gamma) {
    // Without a branch (bitwise operators, the sound speeds computed even for an empty side),
    // so that a loop over MFM faces vectorises (kernels/mfm/Flux.hpp).
    const bool empty = !(L.rho > 0.0) | !(R.rho > 0.0);
    const double du_crit =
        2.0 / (gamma - 1.0) * (Impl::soundSpeed(L, gamma) + Impl::soundSpeed(R, gamma));
    return empty | (du_crit <= R.u - L.u);
}

//! Star-region pressure, velocity and densities of the Riemann problem (L, R) (Toro §4.3).
BILLOW_FUNCTION StarRegion starRegion(const Primitive1d& L, const Primitive1d& R, double gamma) {
    if (hasVacuum(L, R, gamma))
        return {0.0, 0.0, 0.0, 0.0, true, true, 0};
    const double a_L = Impl::soundSpeed(L, gamma);
    const double a_R = Impl::soundSpeed(R, gamma);
    const double du = R.u - L.u;
    const double p_min = L.p < R.p ? L.p : R.p;
    const double f_min = Impl::pressureFunction(p_min, L, a_L, gamma).f +
                         Impl::pressureFunction(p_min, R, a_R, gamma).f + du;
    double p;
    bool converged = false;
    int it = 0;
    if (f_min >= 0.0) {
        // p* <= min(p_L, p_R): two rarefactions, where Toro's 4.46 is exact. This also covers
        // the near-vacuum states whose p* is far below both pressures.
        p = Impl::twoRarefactionPressure(L, R, a_L, a_R, gamma);
        converged = true;
    } else {
        // p* lies above lo = p_min, where f < 0; hi < 0 marks "no upper bracket yet".
        double lo = p_min, hi = -1.0;
        p = Impl::initialGuess(L, R, a_L, a_R, gamma);
        p = p > lo ? p : lo;
        while (it < max_iterations && !converged) {
            ++it;
            const Impl::PressureFunction f_L = Impl::pressureFunction(p, L, a_L, gamma);
            const Impl::PressureFunction f_R = Impl::pressureFunction(p, R, a_R, gamma);
            const double f = f_L.f + f_R.f + du;
            const double df = f_L.df + f_R.df;
            if (f == 0.0) {
                converged = true;
                break;
            }
            if (f < 0.0)
                lo = p;
            else
                hi = p;
            double p_new = p - f / df;
            // A Newton step this small ends the iteration even if round-off put it on the
            // wrong side of the bracket (p_new == lo): bisecting there would lose the root.
            converged = math::abs(p_new - p) <= tolerance * 0.5 * (p_new + p);
            const bool inside = p_new > lo && (hi < 0.0 || p_new < hi);
            if (!converged && (!inside || !(df > 0.0))) {
                // Bisect, geometrically while the bracket spans more than a factor 4.
                if (hi < 0.0)
                    p_new = 2.0 * p;
                else
                    p_new = hi > 4.0 * lo ? math::sqrt(lo * hi) : 0.5 * (lo + hi);
                converged = hi >= 0.0 && hi - lo <= tolerance * p_new;
            }
            p = p_new;
        }
    }
    StarRegion star;
    star.p = p;
    star.u = 0.5 * (L.u + R.u) + 0.5 * (Impl::pressureFunction(p, R, a_R, gamma).f -
                                        Impl::pressureFunction(p, L, a_L, gamma).f);
    star.rho_L = Impl::starDensity(p, L, gamma);
    star.rho_R = Impl::starDensity(p, R, gamma);
    star.vacuum = false;
    star.converged = converged;
    star.iterations = it;
    return star;
}

//! State of the self-similar solution at s = (x - x0)/t (Toro §4.5 and §4.6).
BILLOW_FUNCTION Primitive1d sample(const Primitive1d& L, const Primitive1d& R,
                                   const StarRegion& star, double gamma, double s) {
    if (star.vacuum)
        return Impl::sampleVacuum(L, R, gamma, s);
    if (s <= star.u) {
        const double a_L = Impl::soundSpeed(L, gamma);
        const Primitive1d W_star = {star.rho_L, star.u, star.p};
        if (star.p > L.p) {
            const double S_L = L.u - a_L * math::sqrt((gamma + 1.0) / (2.0 * gamma) * star.p / L.p +
                                                      (gamma - 1.0) / (2.0 * gamma));
            return s <= S_L ? L : W_star;
        }
        if (s <= L.u - a_L)
            return L;
        const double a_star = a_L * math::pow(star.p / L.p, (gamma - 1.0) / (2.0 * gamma));
        return s >= star.u - a_star ? W_star : Impl::leftFan(L, a_L, gamma, s);
    }
    const double a_R = Impl::soundSpeed(R, gamma);
    const Primitive1d W_star = {star.rho_R, star.u, star.p};
    if (star.p > R.p) {
        const double S_R = R.u + a_R * math::sqrt((gamma + 1.0) / (2.0 * gamma) * star.p / R.p +
                                                  (gamma - 1.0) / (2.0 * gamma));
        return s >= S_R ? R : W_star;
    }
    if (s >= R.u + a_R)
        return R;
    const double a_star = a_R * math::pow(star.p / R.p, (gamma - 1.0) / (2.0 * gamma));
    return s <= star.u + a_star ? W_star : Impl::rightFan(R, a_R, gamma, s);
}

} // namespace billow::kernels::riemann
