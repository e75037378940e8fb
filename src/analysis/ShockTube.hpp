//! \brief Exact shock-tube (Riemann problem) profiles on the host, for validation tests.
//!
//! Wraps kernels/riemann/Exact.hpp (Toro 2009, ch. 4): the solution at (x, t) of the Riemann
//! problem with state L for x < x0 and R for x > x0 at t = 0 is W((x - x0)/t).
#pragma once

#include "riemann/Exact.hpp"

#include <vector>

namespace billow::analysis {

//! Density, velocity and pressure of the exact solution at a list of positions.
struct ShockTubeProfile {
    std::vector<double> x;   //!< positions
    std::vector<double> rho; //!< density at x
    std::vector<double> u;   //!< velocity at x
    std::vector<double> p;   //!< pressure at x
};

//! Exact solution of one Riemann problem of an ideal gas, sampled at any (x, t).
class ShockTube {
public:
    //! Solves for the star region; throws std::runtime_error if the iteration fails.
    ShockTube(const kernels::riemann::Primitive1d& L, const kernels::riemann::Primitive1d& R,
              double gamma, double x0);

    //! State at position x and time t; for t <= 0 the initial discontinuity (L at x = x0).
    kernels::riemann::Primitive1d at(double x, double t) const;
    //! States at every position in x at time t.
    ShockTubeProfile profile(const std::vector<double>& x, double t) const;
    //! The star region (p*, u*, densities either side of the contact, vacuum flag).
    const kernels::riemann::StarRegion& star() const { return _star; }

private:
    kernels::riemann::Primitive1d _L;
    kernels::riemann::Primitive1d _R;
    double _gamma;
    double _x0;
    kernels::riemann::StarRegion _star;
};

//! Exact profile at positions x and time t for a discontinuity at x0 (see ShockTube).
ShockTubeProfile shockTubeProfile(const kernels::riemann::Primitive1d& L,
                                  const kernels::riemann::Primitive1d& R, double gamma, double x0,
                                  double t, const std::vector<double>& x);

} // namespace billow::analysis
