//! \brief The HLLC approximate Riemann solver's contact (star) state (Toro 2009, ch. 10): the
//! contact speed S* (eq. 10.70) and star pressure p* = p_L + rho_L (S_L - u_L)(S* - u_L)
//! (eq. 10.75 with 10.70), with the pressure-based wave-speed estimates of Toro §10.5.2
//! (eq. 10.59-10.62). Meshless finite mass needs only these two numbers: its faces move with
//! the contact, so the mass flux vanishes and the fluxes are p* n and p* S*.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"
#include "riemann/Exact.hpp"

namespace billow::kernels::riemann {

//! The state at the contact of a face's Riemann problem.
struct ContactState {
    double p;    //!< star pressure (>= 0; 0 with vacuum)
    double u;    //!< contact speed in the face frame (0 with vacuum)
    bool vacuum; //!< the states generate (or contain) vacuum: no flux
};

namespace Impl {

//! q_K of Toro eq. 10.61: 1 for a rarefaction, the shock's Mach-number factor otherwise.
BILLOW_FUNCTION double waveFactor(double p_star, double p_K, double gamma) {
    // Both branches computed, one selected: a loop over faces vectorises (the root's argument
    // stays positive for p_star >= 0, p_K > 0 and gamma >= 1).
    const double shock = math::sqrt(1.0 + (gamma + 1.0) / (2.0 * gamma) * (p_star / p_K - 1.0));
    return p_star <= p_K ? 1.0 : shock;
}

} // namespace Impl

//! HLLC contact state of (L, R). Vacuum-generating states (Toro eq. 4.40) give no flux;
//! a negative HLLC pressure (strong rarefactions, where the two-wave model undershoots) is
//! clipped to zero so that no face ever pulls on the gas.
BILLOW_FUNCTION ContactState hllcContact(const Primitive1d& L, const Primitive1d& R, double gamma) {
    // The vacuum case is selected at the end instead of returned early: without a branch, a
    // loop over faces vectorises (kernels/mfm/Flux.hpp).
    const bool vacuum = hasVacuum(L, R, gamma);
    const double a_L = math::sqrt(gamma * L.p / L.rho);
    const double a_R = math::sqrt(gamma * R.p / R.rho);
    // Primitive-variable pressure estimate (eq. 10.67), only to pick the wave speeds.
    const double p_pvrs = 0.5 * (L.p + R.p) - 0.125 * (R.u - L.u) * (L.rho + R.rho) * (a_L + a_R);
    const double p_est = p_pvrs > 0.0 ? p_pvrs : 0.0;
    const double S_L = L.u - a_L * Impl::waveFactor(p_est, L.p, gamma);
    const double S_R = R.u + a_R * Impl::waveFactor(p_est, R.p, gamma);
    const double m_L = L.rho * (S_L - L.u); // < 0
    const double m_R = R.rho * (S_R - R.u); // > 0
    const double S_star = (R.p - L.p + m_L * L.u - m_R * R.u) / (m_L - m_R);
    const double p_star = L.p + m_L * (S_star - L.u);
    const double p_clipped = p_star > 0.0 ? p_star : 0.0;
    return {vacuum ? 0.0 : p_clipped, vacuum ? 0.0 : S_star, vacuum};
}

} // namespace billow::kernels::riemann
