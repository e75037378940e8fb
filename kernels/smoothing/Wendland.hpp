//! \brief Wendland C2, C4 and C6 kernels (Wendland 1995; Dehnen & Aly 2012, table 1).
//!
//! In 2D and 3D the shapes are (1-u)^4 (1+4u), (1-u)^6 (1+6u+35u^2/3) and
//! (1-u)^8 (1+8u+25u^2+32u^3); the last is thesis eq. 2.10 with q = 2u and C_3 = 1365/(64 pi)
//! (the thesis' 1365/(512 pi) per h^3). In 1D Wendland's functions of lower smoothness order are
//! used: (1-u)^3 (1+3u), (1-u)^5 (1+5u+8u^2), (1-u)^7 (1+7u+19u^2+21u^3).
#pragma once

#include "Macros.hpp"

namespace billow::kernels {

namespace Impl {
//! Integer power for small exponents, so the shapes stay cheap on every device.
template <int N>
BILLOW_FUNCTION double ipow(double x) {
    double p = 1.0;
    for (int k = 0; k < N; ++k)
        p *= x;
    return p;
}

//! Gives a Wendland definition the w<Dim>/dw<Dim> interface of SmoothingKernel from its 1D
//! shape (w1, dw1) and its 2D/3D shape (w3, dw3).
template <class Def>
struct WendlandShape {
    //! Shape w(u) in Dim dimensions.
    template <int Dim>
    BILLOW_FUNCTION static double w(double u) {
        return Dim == 1 ? Def::w1(u) : Def::w3(u);
    }
    //! Shape derivative dw/du in Dim dimensions.
    template <int Dim>
    BILLOW_FUNCTION static double dw(double u) {
        return Dim == 1 ? Def::dw1(u) : Def::dw3(u);
    }
};

} // namespace Impl

//! Wendland C2.
struct WendlandC2Def : Impl::WendlandShape<WendlandC2Def> {
    //! Name used in decks.
    static constexpr const char* name = "wendland_c2";
    //! Normalisation per dimension.
    BILLOW_FUNCTION static constexpr double norm(int dim) {
        constexpr double pi = 3.14159265358979323846;
        return dim == 1 ? 5.0 / 4.0 : (dim == 2 ? 7.0 / pi : 21.0 / (2.0 * pi));
    }
    //! Shape w(u) in 1D.
    BILLOW_FUNCTION static double w1(double u) { return Impl::ipow<3>(1.0 - u) * (1.0 + 3.0 * u); }
    //! dw/du in 1D.
    BILLOW_FUNCTION static double dw1(double u) { return -12.0 * u * Impl::ipow<2>(1.0 - u); }
    //! Shape w(u) in 2D and 3D.
    BILLOW_FUNCTION static double w3(double u) { return Impl::ipow<4>(1.0 - u) * (1.0 + 4.0 * u); }
    //! dw/du in 2D and 3D.
    BILLOW_FUNCTION static double dw3(double u) { return -20.0 * u * Impl::ipow<3>(1.0 - u); }
};

//! Wendland C4.
struct WendlandC4Def : Impl::WendlandShape<WendlandC4Def> {
    //! Name used in decks.
    static constexpr const char* name = "wendland_c4";
    //! Normalisation per dimension.
    BILLOW_FUNCTION static constexpr double norm(int dim) {
        constexpr double pi = 3.14159265358979323846;
        return dim == 1 ? 3.0 / 2.0 : (dim == 2 ? 9.0 / pi : 495.0 / (32.0 * pi));
    }
    //! Shape w(u) in 1D.
    BILLOW_FUNCTION static double w1(double u) {
        return Impl::ipow<5>(1.0 - u) * (1.0 + 5.0 * u + 8.0 * u * u);
    }
    //! dw/du in 1D.
    BILLOW_FUNCTION static double dw1(double u) {
        return -14.0 * u * (1.0 + 4.0 * u) * Impl::ipow<4>(1.0 - u);
    }
    //! Shape w(u) in 2D and 3D.
    BILLOW_FUNCTION static double w3(double u) {
        return Impl::ipow<6>(1.0 - u) * (1.0 + 6.0 * u + 35.0 / 3.0 * u * u);
    }
    //! dw/du in 2D and 3D.
    BILLOW_FUNCTION static double dw3(double u) {
        return -56.0 / 3.0 * u * (1.0 + 5.0 * u) * Impl::ipow<5>(1.0 - u);
    }
};

//! Wendland C6 (thesis eq. 2.10).
struct WendlandC6Def : Impl::WendlandShape<WendlandC6Def> {
    //! Name used in decks.
    static constexpr const char* name = "wendland_c6";
    //! Normalisation per dimension.
    BILLOW_FUNCTION static constexpr double norm(int dim) {
        constexpr double pi = 3.14159265358979323846;
        return dim == 1 ? 55.0 / 32.0 : (dim == 2 ? 78.0 / (7.0 * pi) : 1365.0 / (64.0 * pi));
    }
    //! Shape w(u) in 1D.
    BILLOW_FUNCTION static double w1(double u) {
        return Impl::ipow<7>(1.0 - u) * (1.0 + 7.0 * u + 19.0 * u * u + 21.0 * u * u * u);
    }
    //! dw/du in 1D.
    BILLOW_FUNCTION static double dw1(double u) {
        return -6.0 * u * (3.0 + 18.0 * u + 35.0 * u * u) * Impl::ipow<6>(1.0 - u);
    }
    //! Shape w(u) in 2D and 3D.
    BILLOW_FUNCTION static double w3(double u) {
        return Impl::ipow<8>(1.0 - u) * (1.0 + 8.0 * u + 25.0 * u * u + 32.0 * u * u * u);
    }
    //! dw/du in 2D and 3D.
    BILLOW_FUNCTION static double dw3(double u) {
        return -22.0 * u * (1.0 + 7.0 * u + 16.0 * u * u) * Impl::ipow<7>(1.0 - u);
    }
};

} // namespace billow::kernels
