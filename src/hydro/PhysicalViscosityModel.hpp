//! \brief The deck's physical_viscosity and units sections as the device-side coefficients
//! kernels::PhysicalViscosity (Braginskii eta per T^(5/2) in internal units, T per u).
#pragma once

#include "core/Units.hpp"
#include "io/Params.hpp"
#include "viscosity/Braginskii.hpp"

namespace billow {

//! The internal unit system of the deck.
inline Units unitsOf(const io::UnitsParams& u) {
    return {u.mass_in_g, u.length_in_cm, u.velocity_in_cm_per_s, u.mean_molecular_weight};
}

//! The coefficients of `c.physical_viscosity` in the internal units of `c.units`.
inline kernels::PhysicalViscosity physicalViscosityOf(const io::RunConfig& c) {
    const auto& pv = c.physical_viscosity;
    const Units units = unitsOf(c.units);
    kernels::PhysicalViscosity v;
    v.braginskii = pv.mode == "braginskii";
    if (v.braginskii) {
        // eta(T) = eta(1 K) T^(5/2), converted once from cgs.
        v.eta_per_T52 = pv.shear_fraction * braginskiiEtaCgs(1.0, pv.coulomb_logarithm) /
                        units.viscosityInCgs();
        v.temperature = pv.temperature;
        v.T_per_u = units.temperaturePerEnergy(c.scene.gamma);
    }
    v.eta_constant = pv.mode == "constant" ? pv.shear_viscosity : 0.0;
    v.bulk_ratio = pv.bulk_ratio;
    v.diffusion_courant = pv.diffusion_courant;
    return v;
}

} // namespace billow
