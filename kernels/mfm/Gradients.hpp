//! \brief Meshless finite mass: the kernel-weighted volume partition psi_j(x_i) = W(x_i - x_j,
//! h_i) / omega_i (thesis eq. 1.75) with the effective volume V_i = 1 / omega_i (eq. 1.76),
//! the least-squares matrices E_i and B_i = E_i^-1 (eq. 1.80-1.81) and the second-order gradient
//! estimator (eq. 1.78-1.79), as two gather passes: the volume pass runs inside the h iteration,
//! the gradient pass once the densities of all neighbours are known.
#pragma once

#include "Pair.hpp"
#include "linalg/SmallMatrix.hpp"
#include "mfm/MfmParams.hpp"
#include "sph/SmoothingLength.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! B_i, its condition number, and whether E_i was ill-conditioned.
template <int Dim>
struct GradientMatrix {
    SmallMatrix<Dim> B; //!< B_i (eq. 1.80), or the isotropic fallback
    double condition;   //!< N_cond = |E|_F |E^-1|_F / Dim (Hopkins 2015; 1 for isotropic E)
    bool fallback;      //!< E_i was singular or N_cond > condition_danger
};

//! B_i = E_i^-1 with its condition number. An ill-conditioned E_i (all neighbours nearly on a
//! plane or a line, as at a free surface or in a collapsing sheet) would turn noise into huge
//! gradients and face areas. GIZMO then switches to SPH-like gradients; billow replaces E_i by
//! its isotropic part (tr E_i / Dim) I, which is exact for isotropic neighbourhoods, finite
//! whenever i has one neighbour, and keeps the face areas antisymmetric.
template <int Dim>
BILLOW_FUNCTION GradientMatrix<Dim> gradientMatrix(const SmallMatrix<Dim>& E, double danger) {
    GradientMatrix<Dim> g;
    const auto inv = invert(E);
    const double norm_E = frobeniusNorm(E);
    const double norm_B = frobeniusNorm(inv.inverse);
    g.condition = norm_E * norm_B / Dim;
    g.fallback = !(inv.determinant > 0.0) || !(g.condition <= danger);
    if (!g.fallback) {
        g.B = inv.inverse;
        return g;
    }
    if (!(g.condition <= 1e300))
        g.condition = 1e300;
    double trace = 0.0;
    for (int d = 0; d < Dim; ++d)
        trace += E.a[d][d];
    g.B = SmallMatrix<Dim>::zero();
    const double b = trace > 0.0 ? Dim / trace : 0.0;
    for (int d = 0; d < Dim; ++d)
        g.B.a[d][d] = b;
    return g;
}

//! Volume pass over j within 2 h_i, repeated by the h iteration until N_ngb is met:
//! omega_i = sum_j W(r_ij, h_i) (self included), rho_i = m_i omega_i, E_i (eq. 1.81) and B_i.
template <class Kernel, class Mem>
struct MfmVolumePass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Singles = Kokkos::View<float*, Mem>;
    using SingleTensors = Kokkos::View<float* [Dim][Dim], Mem>;

    MfmParams params;               //!< options
    Scalars m;                      //!< masses (locals)
    Scalars h;                      //!< smoothing lengths (locals; written while iterating)
    HIteration<Dim, Mem> iteration; //!< h iteration state (its h is `h`)
    Singles rho, condition;         //!< outputs (locals)
    SingleTensors B;                //!< output B_i (locals)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.own(m, Fields::Mass);
        f.own(h, Fields::SmoothingLength);
        f.own(rho, Fields::Density);
        f.own(condition, Fields::ConditionNumber);
        f.own(B, Fields::GradientMatrix);
    }

    //! Per-particle sums, held in registers.
    struct Accumulator {
        double n;           //!< omega_i = sum W(h_i)
        double dn_dh;       //!< sum dW/dh
        double E[Dim][Dim]; //!< sum (x_j - x_i)(x_j - x_i)^T W(h_i)
        double inv_H;       //!< 1 / (2 h_i)
    };

    //! Self contribution at r = 0.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        a.inv_H = Kernel::inverseSupport(h(i));
        const auto k = Kernel::valuesAt(0.0, a.inv_H);
        a.n = k.W;
        a.dn_dh = k.dWdh;
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                a.E[r][c] = 0.0;
    }

    //! Pair terms of `L` neighbours at a time (the lane form of NeighborLoop.hpp).
    template <int L>
    struct Lanes {
        double W[L], dWdh[L];  //!< the kernel and its h-derivative
        double E[Dim][Dim][L]; //!< (x_j - x_i)(x_j - x_i)^T W
    };

    //! Lane l: particle j; +0 beyond the support (u clamped to 1, the terms chosen).
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator& a, const int,
                                          const PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        const double u = pair.r * a.inv_H;
        const bool inside = u < 1.0;
        const auto k = Kernel::valuesInside(inside ? u : 1.0, a.inv_H);
        t.W[l] = inside ? k.W : 0.0;
        t.dWdh[l] = inside ? k.dWdh : 0.0;
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                t.E[r][c][l] = inside ? pair.dx[r] * pair.dx[c] * k.W : 0.0;
    }

    //! Adds lane l to the sums, in list order (+0 leaves them unchanged).
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        a.n += t.W[l];
        a.dn_dh += t.dWdh[l];
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                a.E[r][c] += t.E[r][c][l];
    }

    //! Accepts h and stores rho_i and B_i, or proposes the next h.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        double h_i;
        if (!iteration.step(i, a.n, a.dn_dh, params.neighbours, params.h_tolerance, h_i))
            return;
        rho(i) = m(i) * a.n;
        // psi_j(x_i) = W_ij / omega_i in eq. 1.81.
        SmallMatrix<Dim> E;
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                E.a[r][c] = a.E[r][c] / a.n;
        const auto g = gradientMatrix(E, params.mfm.condition_danger);
        condition(i) = g.condition;
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                B(i, r, c) = g.B.a[r][c];
    }
};

//! Gradient pass over j within 2 h_i: (grad f)_i = sum_j (f_j - f_i) B_i (x_j - x_i) psi_j(x_i)
//! (eq. 1.78-1.79) for f = rho, P and each velocity component; exact for linear fields.
template <class Kernel, class Mem>
struct MfmGradientPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Singles = Kokkos::View<float*, Mem>;
    using SingleVectors = Kokkos::View<float* [Dim], Mem>;
    using SingleTensors = Kokkos::View<float* [Dim][Dim], Mem>;

    Scalars m, h;                   //!< locals
    Singles rho, P;                 //!< locals and ghosts
    Vectors v;                      //!< locals and ghosts
    SingleTensors B;                //!< locals
    SingleVectors grad_rho, grad_P; //!< outputs (locals)
    SingleTensors grad_v;           //!< output grad_v(i, a, b) = d v_a / d x_b (locals)
    Singles div;                    //!< output div v = trace grad_v (locals)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.own(m, Fields::Mass);
        f.own(h, Fields::SmoothingLength);
        f.neighbours(rho, Fields::Density);
        f.neighbours(P, Fields::Pressure);
        f.neighbours(v, Fields::Velocity);
        f.own(B, Fields::GradientMatrix);
        f.own(grad_rho, Fields::DensityGradient);
        f.own(grad_P, Fields::PressureGradient);
        f.own(grad_v, Fields::VelocityGradient);
        f.own(div, Fields::VelocityDivergence);
    }

    //! Per-particle sums of (f_j - f_i)(x_j - x_i) W(h_i), held in registers.
    struct Accumulator {
        double s_rho[Dim], s_P[Dim], s_v[Dim][Dim]; //!< sums
        double rho_i, P_i, v_i[Dim], inv_H_i;       //!< i's state (inv_H_i = 1 / (2 h_i))
    };

    //! Loads i's state.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        a.rho_i = rho(i);
        a.P_i = P(i);
        a.inv_H_i = Kernel::inverseSupport(h(i));
        for (int d = 0; d < Dim; ++d) {
            a.v_i[d] = v(i, d);
            a.s_rho[d] = 0.0;
            a.s_P[d] = 0.0;
            for (int e = 0; e < Dim; ++e)
                a.s_v[d][e] = 0.0;
        }
    }

    //! Pair terms of `L` neighbours at a time (the lane form of NeighborLoop.hpp).
    template <int L>
    struct Lanes {
        double s_rho[Dim][L], s_P[Dim][L], s_v[Dim][Dim][L]; //!< (f_j - f_i)(x_j - x_i) W
    };

    //! Lane l: particle j; +0 where W is zero (beyond the support: u clamped to 1, the terms
    //! chosen, so that a non-finite field of a padding j cannot reach the sums).
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator& a, const int j,
                                          const PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        const double u = pair.r * a.inv_H_i;
        const double W = Kernel::valuesInside(u < 1.0 ? u : 1.0, a.inv_H_i).W;
        const bool counts = W != 0.0;
        const double d_rho = (rho(j) - a.rho_i) * W, d_P = (P(j) - a.P_i) * W;
        double d_v[Dim];
        for (int d = 0; d < Dim; ++d)
            d_v[d] = (v(j, d) - a.v_i[d]) * W;
        for (int e = 0; e < Dim; ++e) {
            const double x_ji = -pair.dx[e]; // x_j - x_i
            t.s_rho[e][l] = counts ? d_rho * x_ji : 0.0;
            t.s_P[e][l] = counts ? d_P * x_ji : 0.0;
            for (int d = 0; d < Dim; ++d)
                t.s_v[d][e][l] = counts ? d_v[d] * x_ji : 0.0;
        }
    }

    //! Adds lane l to the sums, in list order (+0 leaves them unchanged).
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        for (int e = 0; e < Dim; ++e) {
            a.s_rho[e] += t.s_rho[e][l];
            a.s_P[e] += t.s_P[e][l];
            for (int d = 0; d < Dim; ++d)
                a.s_v[d][e] += t.s_v[d][e][l];
        }
    }

    //! grad f = B_i s / omega_i, with omega_i = rho_i / m_i.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        const double inv_omega = m(i) / a.rho_i;
        SmallMatrix<Dim> B_i;
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                B_i.a[r][c] = B(i, r, c);
        double g[Dim];
        multiply(B_i, a.s_rho, g);
        for (int d = 0; d < Dim; ++d)
            grad_rho(i, d) = g[d] * inv_omega;
        multiply(B_i, a.s_P, g);
        for (int d = 0; d < Dim; ++d)
            grad_P(i, d) = g[d] * inv_omega;
        double trace = 0.0;
        for (int c = 0; c < Dim; ++c) {
            multiply(B_i, a.s_v[c], g);
            for (int d = 0; d < Dim; ++d)
                grad_v(i, c, d) = g[d] * inv_omega;
            trace += g[c] * inv_omega;
        }
        div(i) = trace;
    }
};

} // namespace billow::kernels
