//! \brief Linear-theory references of the KHI tests: Rayleigh's growth rate of the piecewise-
//! linear shear layer (the SWIFT ramp set-up), the viscous growth rate of thesis eq. 2.1, the
//! KH time of eq. 2.5 and the viscosity thresholds of eq. 4.36, 4.39 and 4.42.
#pragma once

#include <cmath>

namespace billow::analysis {

//! Growth rate of a mode of wavenumber k on the profile U = U_0 y / d for |y| < d, +-U_0
//! beyond (Rayleigh 1880; Drazin & Reid 1981 section 23): sigma = (U_0 / 2d) sqrt(e^(-4kd) -
//! (2kd - 1)^2), zero where the root is imaginary (the layer is stable for 2kd > 1.28).
inline double rayleighRampGrowthRate(double U_0, double d, double k) {
    const double a = 2.0 * k * d;
    const double s = std::exp(-2.0 * a) - (a - 1.0) * (a - 1.0);
    return s > 0.0 ? U_0 / (2.0 * d) * std::sqrt(s) : 0.0;
}

//! Growth rate of the sharp interface with kinematic viscosity nu (thesis eq. 2.1-2.2, the
//! growing root): sqrt(nu^2 k^4 / 4 + 4 k^2 dv^2 alpha_1 alpha_2) - nu k^2 / 2.
inline double viscousInterfaceGrowthRate(double k, double dv, double rho_1, double rho_2,
                                         double nu) {
    const double a1 = rho_1 / (rho_1 + rho_2), a2 = rho_2 / (rho_1 + rho_2);
    const double nk2 = nu * k * k;
    return std::sqrt(0.25 * nk2 * nk2 + 4.0 * k * k * dv * dv * a1 * a2) - 0.5 * nk2;
}

//! tau_KH = lambda / dv (rho_1 + rho_2) / sqrt(rho_1 rho_2) (thesis eq. 2.5).
inline double khTime(double lambda, double dv, double rho_1, double rho_2) {
    return lambda / dv * (rho_1 + rho_2) / std::sqrt(rho_1 * rho_2);
}

//! The viscosity thresholds of thesis section 4.4: lambda dv sqrt(rho_1 rho_2) /
//! (divisor (rho_1 + rho_2)), divisor 400 (eq. 4.36), 100 (eq. 4.39) or 16 (eq. 4.42).
inline double viscosityThreshold(double lambda, double dv, double rho_1, double rho_2,
                                 double divisor) {
    return lambda * dv * std::sqrt(rho_1 * rho_2) / (divisor * (rho_1 + rho_2));
}

} // namespace billow::analysis
