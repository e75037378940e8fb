//! \brief Shock-tube errors against the exact Riemann solution (see ShockTubeErrors.hpp).
#include "support/ShockTubeErrors.hpp"

#include "analysis/ShockTube.hpp"

#include <algorithm>
#include <cmath>

namespace billow::test {

TubeErrors tubeErrors(const SnapshotData& s, const kernels::riemann::Primitive1d& L,
                      const kernels::riemann::Primitive1d& R, double gamma, double x0) {
    const analysis::ShockTube exact(L, R, gamma, x0);
    const double t = s.time;
    const auto& star = exact.star();
    // The right wave: a shock at S = u_R + a_R sqrt((g+1)/(2g) p*/p_R + (g-1)/(2g)) (Toro 4.59),
    // or a rarefaction whose tail moves at u* + a*_R, a*_R = a_R (p*/p_R)^((g-1)/(2g)) (4.63).
    const double a_R = std::sqrt(gamma * R.p / R.rho);
    const double S = star.p > R.p
                         ? R.u + a_R * std::sqrt((gamma + 1) / (2 * gamma) * star.p / R.p +
                                                 (gamma - 1) / (2 * gamma))
                         : star.u + a_R * std::pow(star.p / R.p, (gamma - 1) / (2 * gamma));
    const double x_contact = x0 + star.u * t, x_right = x0 + S * t;
    // The middle half: the contact and the right wave are each smeared over a few h.
    TubeErrors e;
    e.plateau_lo = x_contact + 0.25 * (x_right - x_contact);
    e.plateau_hi = x_right - 0.25 * (x_right - x_contact);
    const auto& m = s["Masses"];
    const auto& rho = s["Density"];
    const auto& P = s["Pressure"];
    double volume = 0.0, plateau_volume = 0.0;
    e.min_P = P.empty() ? 0.0 : P[0];
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double x = s.x[3 * i];
        const double V = m[i] / rho[i];
        e.min_P = std::min(e.min_P, P[i]);
        if (std::abs(x - x0) < 0.5) {
            const auto w = exact.at(x, t);
            e.rho += V * std::abs(rho[i] - w.rho);
            e.v += V * std::abs(s.v[3 * i] - w.u);
            e.P += V * std::abs(P[i] - w.p);
            volume += V;
        }
        if (x > e.plateau_lo && x < e.plateau_hi) {
            e.plateau_P += V * P[i];
            e.plateau_v += V * s.v[3 * i];
            plateau_volume += V;
        }
    }
    e.rho /= volume;
    e.v /= volume;
    e.P /= volume;
    e.plateau_P /= plateau_volume;
    e.plateau_v /= plateau_volume;
    return e;
}

} // namespace billow::test
