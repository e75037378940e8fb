//! \brief Errors of a 1D or 3D shock-tube run against the exact Riemann solution (Toro 2009,
//! ch. 4): volume-weighted L1 errors over |x - x0| < 0.5 and the means of P and v over the middle
//! half of the star region right of the contact. Shared by the SPH and MFM tube tests.
#pragma once

#include "riemann/Exact.hpp"
#include "support/SceneRun.hpp"

namespace billow::test {

//! L1 errors and star-region means of one snapshot.
struct TubeErrors {
    double rho = 0.0, v = 0.0, P = 0.0;        //!< volume-weighted L1 over |x - x0| < 0.5
    double plateau_P = 0.0, plateau_v = 0.0;   //!< means between the contact and the right wave
    double plateau_lo = 0.0, plateau_hi = 0.0; //!< the averaging interval
    double min_P = 0.0;                        //!< smallest particle pressure
};

//! Sod's (1978) left and right states (rho, v, P), shared by every Sod tube deck.
inline const kernels::riemann::Primitive1d kSodLeft{1.0, 0.0, 1.0}, kSodRight{0.125, 0.0, 0.1};

//! Errors of `s` against the Riemann problem (L, R) started at x0 (discontinuity along x).
TubeErrors tubeErrors(const SnapshotData& s, const kernels::riemann::Primitive1d& L,
                      const kernels::riemann::Primitive1d& R, double gamma, double x0);

} // namespace billow::test
