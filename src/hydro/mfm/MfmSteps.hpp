//! \brief The steps of the MFM scheme that do not depend on its kernel or Riemann solver,
//! compiled once per dimension: the conversions between the specific total energy and the
//! primitives, and the reactions' impulses.
#pragma once

#include "hydro/HydroDriver.hpp"
#include "mfm/MfmParams.hpp"

namespace billow {

//! e = u + v^2 / 2 of `rows` from their u.
template <int Dim>
void mfmTotalEnergy(HydroDriver<Dim>& driver, const IndexView<>& rows);
//! u = e - v^2 / 2 (floored at energy_floor e), P and c of `rows`.
template <int Dim>
void mfmThermodynamics(HydroDriver<Dim>& driver, const IndexView<>& rows,
                       const kernels::MfmParams& params);
//! v_kick += dp / m and e_kick += dE / m for every local, for the impulses `momentum` and
//! `energy`; also v and e, except for particles whose step begins at `skip_begin` (-1: none).
template <int Dim>
void addImpulses(HydroDriver<Dim>& driver, Field momentum, Field energy, int skip_begin);

} // namespace billow
