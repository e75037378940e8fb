//! \brief The deck's physical_viscosity options in the run's units as the device-side
//! coefficients kernels::PhysicalViscosity (Braginskii eta per T^(5/2) in internal units, T per u).
#pragma once

#include "core/Units.hpp"
#include "viscosity/Braginskii.hpp"

namespace billow {

//! The coefficients of `options` in the internal units `units`, for gas of adiabatic index
//! `gamma`.
inline kernels::PhysicalViscosity
physicalViscosityOf(const kernels::PhysicalViscosityOptions& options, const Units& units,
                    double gamma) {
    using Mode = kernels::PhysicalViscosityMode;
    kernels::PhysicalViscosity v;
    v.braginskii = options.mode == Mode::Braginskii;
    if (v.braginskii) {
        // eta(T) = eta(1 K) T^(5/2), converted once from cgs.
        v.eta_per_T52 = options.shear_fraction * braginskiiEtaCgs(1.0, options.coulomb_logarithm) /
                        units.viscosityInCgs();
        v.temperature = options.temperature;
        v.T_per_u = units.temperaturePerEnergy(gamma);
    }
    v.eta_constant = options.mode == Mode::Constant ? options.shear_viscosity : 0.0;
    v.bulk_ratio = options.bulk_ratio;
    v.diffusion_courant = options.diffusion_courant;
    return v;
}

} // namespace billow
