//! \brief Artificial viscosity of OpenGadget3 (Beck et al. 2015; thesis section 2.3.4): the
//! signal-velocity pair term (eq. 2.11-2.13, Monaghan 1997), the Balsara shear limiter
//! (eq. 2.14) and the Cullen & Dehnen (2010) switch (eq. 2.15-2.19).
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! Pairwise signal velocity v_sig,ij = c_i + c_j - beta min(0, w_ij), w_ij = v_ij . r_ij / r
//! (eq. 2.13). It is also the signal velocity of the time-step criterion (eq. 2.20), so it is
//! kept for receding pairs, where the viscous term itself is zero.
BILLOW_FUNCTION double signalVelocity(double c_i, double c_j, double w_ij, double beta) {
    return c_i + c_j - beta * (w_ij < 0.0 ? w_ij : 0.0);
}

//! Pi_ij >= 0 of the viscous acceleration a_i = -sum_j m_j Pi_ij Fbar_ij r_hat and heating
//! du_i/dt = 1/2 sum_j m_j Pi_ij Fbar_ij w_ij (eq. 2.11-2.12 written in Monaghan's projected form,
//! so that the pair's work is returned to the gas exactly): Pi_ij = -alpha_ij f_ij v_sig w_ij /
//! (2 rho_ij) for approaching pairs (w_ij < 0), else 0. alpha_ij, f_ij, rho_ij are pair means;
//! the pair loop passes 1 / rho_ij, which it shares with the conduction term.
BILLOW_FUNCTION double viscousPi(double alpha_ij, double f_ij, double v_sig, double w_ij,
                                 double inv_rho_ij) {
    return w_ij < 0.0 ? -0.5 * alpha_ij * f_ij * v_sig * w_ij * inv_rho_ij : 0.0;
}

//! Balsara (1995) limiter f_i = |div v| / (|div v| + |curl v| + 1e-4 c_i / h_i) (eq. 2.14).
BILLOW_FUNCTION double balsaraSwitch(double div_v, double curl_v, double c_i, double h_i) {
    const double d = math::abs(div_v);
    return d / (d + curl_v + 1e-4 * c_i / h_i);
}

//! Inputs of the Cullen & Dehnen (2010) update of one particle.
struct CullenDehnenState {
    double alpha;   //!< alpha_i before the update
    double div_v;   //!< current (div v)_i
    double div_dot; //!< d(div v)_i / dt
    double curl_v;  //!< |curl v|_i
    double R;       //!< shock indicator R_i (eq. 2.15)
    double h;       //!< support radius of i (Gadget's and Cullen & Dehnen's h)
    double v_sig;   //!< max_j (c_i + c_j) / 2 - min(0, w_ij) (Cullen & Dehnen's signal speed)
    double dt;      //!< time since the last update
};

//! New alpha_i: the target alpha_loc (eq. 2.16-2.18) is taken at once when it exceeds alpha_i,
//! otherwise alpha_i decays towards it on the time scale l h / v_sig (eq. 2.19, integrated
//! exactly over dt); the result never falls below alpha_min.
BILLOW_FUNCTION double cullenDehnenAlpha(const CullenDehnenState& s, double alpha_min,
                                         double alpha_max, double decay_length) {
    const double one_minus_R = 1.0 - s.R;
    const double limiter = 2.0 * one_minus_R * one_minus_R * one_minus_R * one_minus_R * s.div_v;
    const double l2 = limiter * limiter;
    const double denom = l2 + s.curl_v * s.curl_v;
    const double xi = denom > 0.0 ? l2 / denom : 0.0;           // eq. 2.17
    const double A = xi * (s.div_dot < 0.0 ? -s.div_dot : 0.0); // eq. 2.16
    const double h2A = s.h * s.h * A;
    const double vs2 = s.v_sig * s.v_sig;
    const double alpha_loc = h2A > 0.0 ? alpha_max * h2A / (h2A + vs2) : 0.0; // eq. 2.18
    double alpha = s.alpha;
    if (alpha_loc > alpha) {
        alpha = alpha_loc;
    } else if (s.v_sig > 0.0 && s.dt > 0.0) {
        alpha = alpha_loc +
                (alpha - alpha_loc) * math::exp(-s.v_sig * s.dt / (decay_length * s.h)); // eq. 2.19
    }
    return alpha > alpha_min ? alpha : alpha_min;
}

} // namespace billow::kernels
