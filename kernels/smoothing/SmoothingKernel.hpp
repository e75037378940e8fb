//! \brief Generic smoothing kernel W(r, h) in Dim dimensions built from a kernel definition.
//!
//! Convention (thesis eq. 1.45, support radius R = 2h): every kernel is written as
//!     W(r, h) = C_d / H^d * w(u),   H = 2h,   u = r / H in [0, 1],
//! so that the shape w(u) and the normalisation C_d come straight from Dehnen & Aly (2012),
//! table 1. A definition supplies `name`, `norm(Dim)`, `w(u)` and `dw(u)` (dw/du); this class
//! adds W, dW/dr and dW/dh. The smoothing length h is half the support radius for every kernel.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! Volume of the unit ball in Dim dimensions (1: 2, 2: pi, 3: 4 pi / 3).
template <int Dim>
BILLOW_FUNCTION constexpr double unitBallVolume() {
    constexpr double pi = 3.14159265358979323846;
    return Dim == 1 ? 2.0 : (Dim == 2 ? pi : 4.0 * pi / 3.0);
}

//! A kernel's value and derivatives at one (r, h).
struct KernelValues {
    double W;    //!< W(r, h)
    double dWdr; //!< dW/dr
    double dWdh; //!< dW/dh
};

//! Smoothing kernel of definition `Def` in `Dim` dimensions; all members are static.
template <class Def, int Dim>
struct SmoothingKernel {
    static_assert(Dim >= 1 && Dim <= 3, "billow supports 1, 2 and 3 dimensions");

    //! The kernel definition this kernel is built from.
    using Definition = Def;
    //! Spatial dimension.
    static constexpr int dim = Dim;
    //! Support radius in units of h (R = 2h, thesis eq. 1.45-1.46).
    static constexpr double support = 2.0;
    //! Normalisation C_d for W = C_d / H^d w(r/H).
    static constexpr double norm = Def::norm(Dim);

    //! H^-d for support radius H.
    BILLOW_FUNCTION static double inversePower(double inv_H) {
        double p = inv_H;
        for (int d = 1; d < Dim; ++d)
            p *= inv_H;
        return p;
    }

    //! Kernel value W(r, h); zero for r >= 2h.
    BILLOW_FUNCTION static double W(double r, double h) { return WAt(r, inverseSupport(h)); }

    //! W at r for inv_H = 1 / (2h) (inverseSupport), without a division.
    BILLOW_FUNCTION static double WAt(double r, double inv_H) {
        const double u = r * inv_H;
        return u < 1.0 ? WInside(u, inv_H) : 0.0;
    }

    //! WAt for u = r / H in [0, 1] without the branch (see valuesInside).
    BILLOW_FUNCTION static double WInside(double u, double inv_H) {
        return norm * inversePower(inv_H) * Def::template w<Dim>(u);
    }

    //! Radial derivative dW/dr at (r, h).
    BILLOW_FUNCTION static double dWdr(double r, double h) { return dWdrAt(r, inverseSupport(h)); }

    //! dW/dr at r for inv_H = 1 / (2h) (inverseSupport): the pair loops' form, which takes the
    //! division out of the loop over neighbours (divisions dominate a pair's cost).
    BILLOW_FUNCTION static double dWdrAt(double r, double inv_H) {
        const double u = r * inv_H;
        return u < 1.0 ? dWdrInside(u, inv_H) : 0.0;
    }

    //! dWdrAt for u = r / H in [0, 1] without the branch (see valuesInside).
    BILLOW_FUNCTION static double dWdrInside(double u, double inv_H) {
        return norm * inversePower(inv_H) * inv_H * Def::template dw<Dim>(u);
    }

    //! Derivative with respect to the smoothing length, dW/dh = -(d W + r dW/dr) / h.
    BILLOW_FUNCTION static double dWdh(double r, double h) {
        return valuesAt(r, inverseSupport(h)).dWdh;
    }

    //! 1 / H = 1 / (2h), the per-particle factor of valuesAt and dWdrAt.
    BILLOW_FUNCTION static double inverseSupport(double h) { return 1.0 / (support * h); }

    //! W, dW/dr and dW/dh at (r, h) from one evaluation of the shape.
    BILLOW_FUNCTION static KernelValues values(double r, double h) {
        return valuesAt(r, inverseSupport(h));
    }

    //! W, dW/dr and dW/dh at r for inv_H = 1 / (2h): the pair loops' form (no division;
    //! dW/dh = -(d W + u dw/du C_d / H^d) / h with 1 / h = support / H).
    BILLOW_FUNCTION static KernelValues valuesAt(double r, double inv_H) {
        const double u = r * inv_H;
        if (u >= 1.0)
            return {0.0, 0.0, 0.0};
        return valuesInside(u, inv_H);
    }

    //! valuesAt for u = r / H in [0, 1] without the branch: every shape vanishes at u = 1
    //! with its derivative, so a caller that clamps u to 1 gets zeros beyond the support. The
    //! form the lane loops vectorise (NeighborLoop.hpp), equal to valuesAt bit for bit inside.
    BILLOW_FUNCTION static KernelValues valuesInside(double u, double inv_H) {
        const double c = norm * inversePower(inv_H);
        const double w = Def::template w<Dim>(u);
        const double dw = Def::template dw<Dim>(u);
        return {c * w, c * inv_H * dw, -c * (Dim * w + u * dw) * (support * inv_H)};
    }

    //! Smoothing length whose support sphere holds `n_ngb` particles at number density `n`:
    //! N_ngb = V_d (2h)^d n (the neighbour-number convention, see docs/kernels.md).
    BILLOW_FUNCTION static double hForNeighbours(double n_ngb, double n) {
        const double Hd = n_ngb / (unitBallVolume<Dim>() * n);
        return 0.5 * root(Hd);
    }

private:
    BILLOW_FUNCTION static double root(double x) {
        if (Dim == 1)
            return x;
        if (Dim == 2)
            return math::sqrt(x);
        return math::cbrt(x);
    }
};

} // namespace billow::kernels
