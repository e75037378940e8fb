//! \brief Internal units and the physical constants that convert temperatures and the
//! Braginskii viscosity into them (thesis table 2.1 and section 4.1).
#pragma once

#include <cmath>

namespace billow {

//! CGS physical constants (CODATA 2018; e in esu).
namespace cgs {
constexpr double proton_mass = 1.67262192e-24;       //!< g
constexpr double boltzmann = 1.380649e-16;           //!< erg / K
constexpr double elementary_charge = 4.80320471e-10; //!< esu
} // namespace cgs

//! The internal unit system: one unit of mass, length and velocity in cgs.
struct Units {
    double mass_in_g = 1.989e43;                             //!< thesis table 2.1: 1e10 Msun
    double length_in_cm = 3.086e21;                          //!< 1 kpc
    double velocity_in_cm_per_s = 1e5;                       //!< 1 km/s
    double mean_molecular_weight = 4.0 / (1.0 + 3.0 * 0.76); //!< neutral primordial gas, X = 0.76

    //! One internal time unit in s (kpc / (km/s) = 3.086e16 s).
    double timeInS() const { return length_in_cm / velocity_in_cm_per_s; }
    //! One internal unit of dynamic viscosity in g cm^-1 s^-1.
    double viscosityInCgs() const { return mass_in_g / (length_in_cm * timeInS()); }
    //! T / u for an ideal gas of adiabatic index gamma: (gamma - 1) mu m_p [v]^2 / k_B.
    double temperaturePerEnergy(double gamma) const {
        return (gamma - 1.0) * mean_molecular_weight * cgs::proton_mass * velocity_in_cm_per_s *
               velocity_in_cm_per_s / cgs::boltzmann;
    }
};

//! Braginskii's shear viscosity of a fully ionised hydrogen plasma in g cm^-1 s^-1 (thesis
//! eq. 4.3 with Z = 1): 0.406 m_p^(1/2) (k_B T)^(5/2) / (e^4 ln Lambda).
inline double braginskiiEtaCgs(double T, double coulomb_logarithm) {
    const double e2 = cgs::elementary_charge * cgs::elementary_charge;
    return 0.406 * std::sqrt(cgs::proton_mass) * std::pow(cgs::boltzmann * T, 2.5) /
           (e2 * e2 * coulomb_logarithm);
}

} // namespace billow
