//! \brief Slope limiters of the MFM gradients (thesis section 2.4.3): the Springel (2010)
//! cell-wise limiter (eq. 2.22-2.24) and the GIZMO limiter of Hopkins (2015) (eq. 2.25) with
//! beta from the condition number (eq. 2.26). Both limit the gradient of each primitive so
//! that its linear extrapolation to every face of i stays within the neighbours' range (GIZMO:
//! within beta times it). The limiter pass applies them in place.
#pragma once

#include "Pair.hpp"
#include "mfm/EffectiveFace.hpp"
#include "mfm/MfmParams.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! alpha_i of eq. 2.23-2.25 for one quantity: phi_i, the neighbour extremes phi_min <= phi_i
//! <= phi_max, and the extremes d_min <= 0 <= d_max of the unlimited extrapolations
//! Delta phi_ij = grad phi_i . (x_ij - x_i) to i's faces. beta = 1 is Springel's limiter
//! (min over j of psi_ij, eq. 2.24, is this expression with beta = 1).
BILLOW_FUNCTION double cellLimiter(double phi_i, double phi_min, double phi_max, double d_min,
                                   double d_max, double beta) {
    double alpha = 1.0;
    if (d_max > 0.0) {
        const double a = beta * (phi_max - phi_i) / d_max;
        alpha = a < alpha ? a : alpha;
    }
    if (d_min < 0.0) {
        const double a = beta * (phi_min - phi_i) / d_min;
        alpha = a < alpha ? a : alpha;
    }
    return alpha > 0.0 ? alpha : 0.0;
}

//! beta_i = max(beta_min, beta_max min(1, N_crit / N_cond)) (eq. 2.26): aggressive where the
//! particle order makes the gradients trustworthy, more diffusive where it does not.
BILLOW_FUNCTION double gizmoBeta(double condition, double beta_min, double beta_max,
                                 double condition_critical) {
    const double ratio = condition > condition_critical ? condition_critical / condition : 1.0;
    const double b = beta_max * ratio;
    return b > beta_min ? b : beta_min;
}

//! Number of limited primitives: rho, P and each velocity component.
template <int Dim>
constexpr int kLimitedQuantities = 2 + Dim;

//! Limiter pass over j within 2 h_i: the neighbour extremes of rho, P and v (i included) and
//! of the extrapolations to i's faces, then each gradient scaled by its alpha_i (eq. 2.22).
//! Reads the gradients of i only, so limiting in place keeps the pass order-independent.
template <class Kernel, class Mem>
struct MfmLimiterPass {
    static constexpr int Dim = Kernel::dim;           //!< dimension
    static constexpr int Q = kLimitedQuantities<Dim>; //!< limited primitives
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Singles = Kokkos::View<float*, Mem>;
    using SingleVectors = Kokkos::View<float* [Dim], Mem>;
    using SingleTensors = Kokkos::View<float* [Dim][Dim], Mem>;

    MfmParams params;               //!< options
    Scalars h;                      //!< locals and ghosts
    Singles rho, P;                 //!< locals and ghosts
    Vectors v;                      //!< locals and ghosts
    Singles condition;              //!< locals
    SingleVectors grad_rho, grad_P; //!< locals, limited in place
    SingleTensors grad_v;           //!< locals, limited in place

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.neighbours(h, Fields::SmoothingLength);
        f.neighbours(rho, Fields::Density);
        f.neighbours(P, Fields::Pressure);
        f.neighbours(v, Fields::Velocity);
        f.own(condition, Fields::ConditionNumber);
        f.own(grad_rho, Fields::DensityGradient);
        f.own(grad_P, Fields::PressureGradient);
        f.own(grad_v, Fields::VelocityGradient);
    }

    //! Extremes per quantity, held in registers.
    struct Accumulator {
        double phi[Q];                 //!< phi_i
        double grad[Q][Dim];           //!< unlimited gradients of i
        double phi_min[Q], phi_max[Q]; //!< neighbour extremes, i included
        double d_min[Q], d_max[Q];     //!< extremes of Delta phi_ij
        double h_i;                    //!< h_i
    };

    //! Loads i's values and gradients.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        a.h_i = h(i);
        a.phi[0] = rho(i);
        a.phi[1] = P(i);
        for (int d = 0; d < Dim; ++d) {
            a.phi[2 + d] = v(i, d);
            a.grad[0][d] = grad_rho(i, d);
            a.grad[1][d] = grad_P(i, d);
            for (int e = 0; e < Dim; ++e)
                a.grad[2 + d][e] = grad_v(i, d, e);
        }
        for (int q = 0; q < Q; ++q) {
            a.phi_min[q] = a.phi[q];
            a.phi_max[q] = a.phi[q];
            a.d_min[q] = 0.0;
            a.d_max[q] = 0.0;
        }
    }

    //! Pair terms of `L` neighbours at a time (the lane form of NeighborLoop.hpp).
    template <int L>
    struct Lanes {
        double phi[Q][L];   //!< phi_j (phi_i where j does not count)
        double delta[Q][L]; //!< Delta phi_ij = grad phi_i . (x_face - x_i) (0 where j does not)
    };

    //! Lane l: neighbour j, counted only inside i's support. A lane that does not count gets
    //! phi_i and 0, which no extreme passes (phi_min <= phi_i <= phi_max and d_min <= 0 <=
    //! d_max from the start), so that adding it needs no branch.
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator& a, const int j,
                                          const PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        const bool counts = (pair.r < 2.0 * a.h_i) & (pair.r > 0.0); // & : no branch
        double phi_j[Q];
        phi_j[0] = rho(j);
        phi_j[1] = P(j);
        for (int d = 0; d < Dim; ++d)
            phi_j[2 + d] = v(j, d);
        // Offset of the face from x_i: f (x_j - x_i), with pair.dx = x_i - x_j.
        const double f = faceFraction(a.h_i, h(j));
        for (int q = 0; q < Q; ++q) {
            double delta = 0.0;
            for (int d = 0; d < Dim; ++d)
                delta -= a.grad[q][d] * f * pair.dx[d];
            t.phi[q][l] = counts ? phi_j[q] : a.phi[q];
            t.delta[q][l] = counts ? delta : 0.0;
        }
    }

    //! Adds lane l to the extremes.
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        for (int q = 0; q < Q; ++q) {
            const double phi_j = t.phi[q][l], delta = t.delta[q][l];
            a.phi_min[q] = phi_j < a.phi_min[q] ? phi_j : a.phi_min[q];
            a.phi_max[q] = phi_j > a.phi_max[q] ? phi_j : a.phi_max[q];
            a.d_min[q] = delta < a.d_min[q] ? delta : a.d_min[q];
            a.d_max[q] = delta > a.d_max[q] ? delta : a.d_max[q];
        }
    }

    //! Scales each gradient by its alpha_i.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        const double beta = params.gizmoLimiter()
                                ? gizmoBeta(condition(i), params.mfm.beta_min, params.mfm.beta_max,
                                            params.mfm.condition_critical)
                                : 1.0;
        double alpha[Q];
        for (int q = 0; q < Q; ++q)
            alpha[q] =
                cellLimiter(a.phi[q], a.phi_min[q], a.phi_max[q], a.d_min[q], a.d_max[q], beta);
        for (int d = 0; d < Dim; ++d) {
            grad_rho(i, d) = alpha[0] * a.grad[0][d];
            grad_P(i, d) = alpha[1] * a.grad[1][d];
            for (int e = 0; e < Dim; ++e)
                grad_v(i, d, e) = alpha[2 + d] * a.grad[2 + d][e];
        }
    }
};

} // namespace billow::kernels
