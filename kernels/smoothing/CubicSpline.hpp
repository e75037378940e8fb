//! \brief Cubic B-spline (M4) kernel, thesis eq. 1.46 (Monaghan & Lattanzio 1985).
//!
//! In u = r/H (H = 2h): w(u) = 2(1-u)^3 - (1-2u)^3 for u < 1/2, 2(1-u)^3 for u < 1, which is
//! eq. 1.46's f(q) with q = 2u; C_d = 4/3, 40/(7 pi), 8/pi (eq. 1.45's 1/pi times 2^3 in 3D).
#pragma once

#include "Macros.hpp"

namespace billow::kernels {

//! Definition of the cubic spline for SmoothingKernel.
struct CubicSplineDef {
    //! Name used in decks.
    static constexpr const char* name = "cubic_spline";
    //! Normalisation per dimension.
    BILLOW_FUNCTION static constexpr double norm(int dim) {
        constexpr double pi = 3.14159265358979323846;
        return dim == 1 ? 4.0 / 3.0 : (dim == 2 ? 40.0 / (7.0 * pi) : 8.0 / pi);
    }
    //! Shape w(u), u in [0, 1); the same in every dimension.
    template <int Dim>
    BILLOW_FUNCTION static double w(double u) {
        const double a = 1.0 - u;
        const double b = 1.0 - 2.0 * u;
        return u < 0.5 ? 2.0 * a * a * a - b * b * b : 2.0 * a * a * a;
    }
    //! Shape derivative dw/du.
    template <int Dim>
    BILLOW_FUNCTION static double dw(double u) {
        const double a = 1.0 - u;
        const double b = 1.0 - 2.0 * u;
        return u < 0.5 ? -6.0 * a * a + 6.0 * b * b : -6.0 * a * a;
    }
};

} // namespace billow::kernels
