//! \brief The steps of the SPH scheme that do not depend on its kernel, compiled once per
//! dimension: the thermodynamics of the evolved variable and the switches' start.
#pragma once

#include "hydro/HydroDriver.hpp"
#include "sph/SphParams.hpp"

namespace billow {

//! u, P and c of `rows` from rho and the thermal variable (A or u, as `params` evolves).
template <int Dim>
void sphThermodynamics(HydroDriver<Dim>& driver, const IndexView<>& rows,
                       const kernels::SphParams& params);
//! A of `rows` from their u and rho (the deck and the ICs give energies).
template <int Dim>
void sphEntropyFromEnergy(HydroDriver<Dim>& driver, const IndexView<>& rows,
                          const kernels::SphParams& params);
//! The switches' initial alphas: viscosity.alpha, and conductivity.alpha where `conduction`.
template <int Dim>
void sphInitialSwitches(HydroDriver<Dim>& driver, const kernels::SphParams& params,
                        bool conduction);

} // namespace billow
