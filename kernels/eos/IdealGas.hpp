//! \brief Ideal-gas equation of state in the two thermal variables SPH evolves: the specific
//! internal energy u and the entropic function A, with P = (gamma - 1) rho u = A rho^gamma
//! (thesis eq. 1.61).
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! Ideal gas of adiabatic index gamma.
struct IdealGas {
    double gamma; //!< adiabatic index

    //! P from rho and u.
    BILLOW_FUNCTION double pressureFromEnergy(double rho, double u) const {
        return (gamma - 1.0) * rho * u;
    }
    //! u from rho and A (thesis eq. 1.61): u = A rho^(gamma - 1) / (gamma - 1).
    BILLOW_FUNCTION double energyFromEntropy(double rho, double A) const {
        return A * math::pow(rho, gamma - 1.0) / (gamma - 1.0);
    }
    //! A from rho and u (inverse of eq. 1.61).
    BILLOW_FUNCTION double entropyFromEnergy(double rho, double u) const {
        return (gamma - 1.0) * u / math::pow(rho, gamma - 1.0);
    }
    //! u from rho and P.
    BILLOW_FUNCTION double energyFromPressure(double rho, double P) const {
        return P / ((gamma - 1.0) * rho);
    }
    //! Adiabatic sound speed c = sqrt(gamma P / rho).
    BILLOW_FUNCTION double soundSpeed(double rho, double P) const {
        return math::sqrt(gamma * P / rho);
    }
    //! dA/dt from the dissipative du/dt (thesis eq. 1.60).
    BILLOW_FUNCTION double entropyRate(double rho, double du_diss) const {
        return (gamma - 1.0) / math::pow(rho, gamma - 1.0) * du_diss;
    }
};

} // namespace billow::kernels
