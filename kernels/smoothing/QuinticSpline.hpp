//! \brief Quintic B-spline (M6) kernel (Schoenberg 1946; Price 2012 eq. 9 with q = 3u).
//!
//! In u = r/H: w(u) = (1-u)^5 - 6(2/3-u)^5 + 15(1/3-u)^5, each term present while its bracket
//! is positive. C_d follows from Price's 1/120, 7/(478 pi), 1/(120 pi) for support 3h_P:
//! C_d = 3^5 * 3^d * C_P.
#pragma once

#include "Macros.hpp"

namespace billow::kernels {

//! Definition of the quintic spline for SmoothingKernel.
struct QuinticSplineDef {
    //! Name used in decks.
    static constexpr const char* name = "quintic_spline";
    //! Normalisation per dimension.
    BILLOW_FUNCTION static constexpr double norm(int dim) {
        constexpr double pi = 3.14159265358979323846;
        return dim == 1
                   ? 243.0 * 3.0 / 120.0
                   : (dim == 2 ? 243.0 * 9.0 * 7.0 / (478.0 * pi) : 243.0 * 27.0 / (120.0 * pi));
    }
    //! Shape w(u), u in [0, 1); the same in every dimension.
    template <int Dim>
    BILLOW_FUNCTION static double w(double u) {
        const double a = 1.0 - u;
        const double b = 2.0 / 3.0 - u;
        const double c = 1.0 / 3.0 - u;
        double s = a * a * a * a * a;
        if (b > 0.0)
            s -= 6.0 * b * b * b * b * b;
        if (c > 0.0)
            s += 15.0 * c * c * c * c * c;
        return s;
    }
    //! Shape derivative dw/du.
    template <int Dim>
    BILLOW_FUNCTION static double dw(double u) {
        const double a = 1.0 - u;
        const double b = 2.0 / 3.0 - u;
        const double c = 1.0 / 3.0 - u;
        double s = -5.0 * a * a * a * a;
        if (b > 0.0)
            s += 30.0 * b * b * b * b;
        if (c > 0.0)
            s -= 75.0 * c * c * c * c;
        return s;
    }
};

} // namespace billow::kernels
