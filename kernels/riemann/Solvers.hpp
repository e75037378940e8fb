//! \brief The Riemann solvers a meshless finite-mass face can use, as tag types: the choice
//! changes the flux pass' pair body, so it is a template parameter of the scheme.
#pragma once

#include "riemann/Exact.hpp"
#include "riemann/Hllc.hpp"

namespace billow::kernels::riemann {

//! HLLC (Toro 2009, ch. 10): the default.
struct HllcSolver {
    static constexpr const char* name = "hllc"; //!< deck name (mfm.riemann)
    static constexpr bool vectorises = true;    //!< no branch: a loop over faces vectorises
    //! Contact state of (L, R).
    BILLOW_FUNCTION static ContactState contact(const Primitive1d& L, const Primitive1d& R,
                                                double gamma) {
        return hllcContact(L, R, gamma);
    }
};

//! The exact iterative solver (Toro 2009, ch. 4): the reference, at several times the cost.
struct ExactSolver {
    static constexpr const char* name = "exact"; //!< deck name (mfm.riemann)
    static constexpr bool vectorises = false;    //!< iterates until converged
    //! Contact state of (L, R).
    BILLOW_FUNCTION static ContactState contact(const Primitive1d& L, const Primitive1d& R,
                                                double gamma) {
        const StarRegion star = starRegion(L, R, gamma);
        if (star.vacuum)
            return {0.0, 0.0, true};
        return {star.p, star.u, false};
    }
};

} // namespace billow::kernels::riemann
