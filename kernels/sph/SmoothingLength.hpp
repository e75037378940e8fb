//! \brief One safeguarded Newton step of the smoothing-length equation
//! N(h) = V_d (2h)^d sum_j W(r_ij, h) = N_ngb (the kernel-weighted neighbour number that
//! Gadget and the thesis fix, eq. 1.42-1.43), with a bisection fallback.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"
#include "smoothing/SmoothingKernel.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Where a particle's h iteration stands.
enum class HStatus : int {
    Converged = 0,       //!< |N(h) - N_ngb| within tolerance: the stored sums belong to this h
    Iterating = 1,       //!< h was updated; the density pass must run again
    NeedsWiderSearch = 2 //!< the root lies beyond the neighbour list's search radius
};

//! Bracket and iterate of one particle's h equation.
struct HBracket {
    double lo;    //!< largest h known to give N < N_ngb (0 if none)
    double hi;    //!< smallest h known to give N > N_ngb (< 0 if none)
    double limit; //!< largest h the current neighbour list can evaluate
};

//! Neighbour number N(h) = V_d (2h)^d n from the number-density sum n = sum_j W(r_ij, h).
template <int Dim>
BILLOW_FUNCTION double neighbourNumber(double h, double n) {
    double Hd = 1.0;
    for (int d = 0; d < Dim; ++d)
        Hd *= 2.0 * h;
    return unitBallVolume<Dim>() * Hd * n;
}

//! dN/dh from n and dn/dh = sum_j dW/dh.
template <int Dim>
BILLOW_FUNCTION double neighbourNumberSlope(double h, double n, double dn_dh) {
    double Hd = 1.0;
    for (int d = 0; d < Dim; ++d)
        Hd *= 2.0 * h;
    return unitBallVolume<Dim>() * Hd * (Dim * n / h + dn_dh);
}

//! Given N(h) and dN/dh at the current h, either accepts h or proposes the next one (Newton
//! inside the bracket, bisection when Newton leaves it), updating the bracket. Returns the
//! status; `h` is overwritten with the next iterate unless converged.
template <int Dim>
BILLOW_FUNCTION HStatus smoothingLengthStep(double& h, double N, double dN_dh, double N_ngb,
                                            double tolerance, HBracket& b) {
    const double f = N - N_ngb;
    if (math::abs(f) <= tolerance * N_ngb)
        return HStatus::Converged;
    if (f < 0.0)
        b.lo = h > b.lo ? h : b.lo;
    else
        b.hi = (b.hi < 0.0 || h < b.hi) ? h : b.hi;
    if (f < 0.0 && h >= b.limit)
        return HStatus::NeedsWiderSearch;
    double next = dN_dh > 0.0 ? h - f / dN_dh : -1.0;
    const double upper = b.hi > 0.0 ? b.hi : b.limit;
    if (!(next > b.lo && next < upper)) // Newton left the bracket (or N is flat): bisect
        next = b.hi > 0.0 ? 0.5 * (b.lo + b.hi) : (2.0 * h < b.limit ? 2.0 * h : b.limit);
    h = next;
    return HStatus::Iterating;
}

//! The per-particle state of the h iteration that a density-like pass reads and writes: h, the
//! bracket, the search limit and the status (the scratch comes from the driver's solver).
template <int Dim, class Mem>
struct HIteration {
    Kokkos::View<double*, Mem> h;          //!< smoothing lengths (locals)
    Kokkos::View<double*, Mem> h_lo, h_hi; //!< bracket (h_hi < 0: no upper bound yet)
    Kokkos::View<double*, Mem> h_limit;    //!< largest h the list can evaluate
    Kokkos::View<int*, Mem> status;        //!< HStatus per local

    //! One step for particle i from n = sum_j W(r_ij, h_i) (self included) and sum dW/dh:
    //! stores the status and the next h and bracket; returns true, with h_i the accepted h,
    //! once the neighbour number is met.
    KOKKOS_INLINE_FUNCTION bool step(int i, double n, double dn_dh, double N_ngb, double tolerance,
                                     double& h_i) const {
        h_i = h(i);
        HBracket b{h_lo(i), h_hi(i), h_limit(i)};
        const HStatus s =
            smoothingLengthStep<Dim>(h_i, neighbourNumber<Dim>(h_i, n),
                                     neighbourNumberSlope<Dim>(h_i, n, dn_dh), N_ngb, tolerance, b);
        status(i) = static_cast<int>(s);
        if (s == HStatus::Converged)
            return true;
        h(i) = h_i;
        h_lo(i) = b.lo;
        h_hi(i) = b.hi;
        return false;
    }
};

} // namespace billow::kernels
