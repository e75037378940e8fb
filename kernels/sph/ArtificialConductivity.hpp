//! \brief Artificial conductivity (Price 2008; Beck et al. 2015; thesis section 2.3.2): the pair
//! term (eq. 2.6) with the pressure-based signal velocity (eq. 2.7) and the time-dependent
//! coefficient (eq. 2.8-2.9).
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! v_sig,c = sqrt(|P_i - P_j| / rho_ij) (eq. 2.7), from 1 / rho_ij (the pair loop's shared
//! reciprocal).
BILLOW_FUNCTION double conductionSignalVelocity(double P_i, double P_j, double inv_rho_ij) {
    return math::sqrt(math::abs(P_i - P_j) * inv_rho_ij);
}

//! Pair contribution to du_i/dt: m_j / rho_ij alpha_c,ij v_sig,c (u_i - u_j) Fbar_ij (eq. 2.6,
//! with Fbar < 0 the radial kernel derivative, so heat flows from the hotter particle).
//! Takes 1 / rho_ij, like conductionSignalVelocity.
BILLOW_FUNCTION double conductionRate(double m_j, double inv_rho_ij, double alpha_c_ij,
                                      double v_sig_c, double u_i, double u_j, double F_bar) {
    return m_j * inv_rho_ij * alpha_c_ij * v_sig_c * (u_i - u_j) * F_bar;
}

//! alpha_c,i = H_i / 2 |grad u|_i / u_i (H the support radius, Gadget's h) clamped to [alpha_min,
//! alpha_max] (eq. 2.8).
BILLOW_FUNCTION double timeDependentConductivity(double H_i, double grad_u, double u_i,
                                                 double alpha_min, double alpha_max) {
    const double a = u_i > 0.0 ? 0.5 * H_i * grad_u / u_i : alpha_max;
    return a < alpha_min ? alpha_min : (a > alpha_max ? alpha_max : a);
}

} // namespace billow::kernels
