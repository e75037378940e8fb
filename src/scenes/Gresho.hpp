//! \brief The Gresho-Chan vortex profiles (Gresho & Chan 1990, as set up in SWIFT's
//! examples/HydroTests/GreshoVortex_2D): a steady rotating flow whose pressure gradient balances
//! the centripetal acceleration, dP/dr = rho v_phi^2 / r.
#pragma once

namespace billow::scenes {

//! Azimuthal velocity at distance r from the centre: 5 r (r < 0.2), 2 - 5 r (0.2 <= r < 0.4),
//! 0 beyond.
double greshoVelocity(double r);

//! Pressure at distance r: P0 + rho p(r) with p = 12.5 r^2 (r < 0.2),
//! 12.5 r^2 + 4 - 20 r + 4 ln(5 r) (0.2 <= r < 0.4), -2 + 4 ln 2 beyond (SWIFT's for rho = 1).
double greshoPressure(double r, double density = 1.0, double background_pressure = 5.0);

} // namespace billow::scenes
