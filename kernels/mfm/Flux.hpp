//! \brief The MFM flux pass (thesis eq. 1.86; Hopkins 2015 section 2.3): for each pair, the
//! face area A_ij, the primitives reconstructed to the face in the face's frame, a Riemann
//! problem along A_ij, and the fluxes of a face that moves with the contact (meshless finite
//! mass: no mass flux, momentum flux p* A_ij, energy flux p* (S* |A_ij| + v_face . A_ij)),
//! plus, when `Viscosity`, the Navier-Stokes fluxes -S A_ij and -(S v_face) . A_ij of the face
//! stress (thesis eq. 4.1, 4.9, as GIZMO adds them). Also the signal-velocity Courant limit of
//! the time step, and with viscosity the diffusion limit.
#pragma once

#include "Pair.hpp"
#include "TimeStepLimit.hpp"
#include "linalg/SmallMatrix.hpp"
#include "mfm/EffectiveFace.hpp"
#include "mfm/MfmParams.hpp"
#include "mfm/Reconstruct.hpp"
#include "riemann/Solvers.hpp"
#include "viscosity/Braginskii.hpp"

#include <Kokkos_Core.hpp>

#include <cstdint>

namespace billow::kernels {

//! x^(1/Dim).
template <int Dim>
BILLOW_FUNCTION double dimensionRoot(double x) {
    if (Dim == 1)
        return x;
    if (Dim == 2)
        return math::sqrt(x);
    return math::cbrt(x);
}

//! Primitives on one side of a face, in the lab frame.
template <int Dim>
struct FaceSide {
    double rho;    //!< density
    double P;      //!< pressure
    double v[Dim]; //!< velocity
};

//! The face between two particles and its fluxes (the arithmetic both the flux pass and the
//! reaction pass do, bit for bit). Each pair is computed in the order of the particles' IDs
//! (the lower ID is the left state), so i's and j's evaluations of the pair agree exactly.
template <class Kernel, class Riemann, class Mem, bool Viscosity = false>
struct MfmFace {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Tensors = Kokkos::View<double* [Dim][Dim], Mem>;
    using Ids = Kokkos::View<std::int64_t*, Mem>;

    MfmParams params;            //!< options
    Scalars m, h, rho, P;        //!< locals and ghosts
    Vectors v, grad_rho, grad_P; //!< locals and ghosts
    Tensors B, grad_v;           //!< locals and ghosts
    Ids id;                      //!< particle IDs, locals and ghosts

    //! B of particle k.
    KOKKOS_INLINE_FUNCTION SmallMatrix<Dim> matrixOf(int k) const {
        SmallMatrix<Dim> M;
        for (int r = 0; r < Dim; ++r)
            for (int col = 0; col < Dim; ++col)
                M.a[r][col] = B(k, r, col);
        return M;
    }

    //! The primitives of k extrapolated by s (limited gradients).
    KOKKOS_INLINE_FUNCTION FaceSide<Dim> sideOf(int k, const double (&s)[Dim]) const {
        FaceSide<Dim> w;
        double g_rho[Dim], g_P[Dim];
        for (int d = 0; d < Dim; ++d) {
            g_rho[d] = grad_rho(k, d);
            g_P[d] = grad_P(k, d);
        }
        w.rho = reconstruct(rho(k), g_rho, s);
        w.P = reconstruct(P(k), g_P, s);
        for (int d = 0; d < Dim; ++d) {
            double g_v[Dim];
            for (int e = 0; e < Dim; ++e)
                g_v[e] = grad_v(k, d, e);
            w.v[d] = reconstruct(v(k, d), g_v, s);
        }
        return w;
    }

    //! First-order rho and P of k on a side where the reconstruction left either <= 0.
    KOKKOS_INLINE_FUNCTION void keepPositive(FaceSide<Dim>& w, int k) const {
        if (!(w.rho > 0.0) || !(w.P > 0.0)) {
            w.rho = rho(k);
            w.P = P(k);
        }
    }

    //! GIZMO's pairwise limiter on one side: k's face values against the pair (k, l).
    KOKKOS_INLINE_FUNCTION void limitPairwise(FaceSide<Dim>& w, int k, int l, double f) const {
        const double p1 = params.pairwise_psi1, p2 = params.pairwise_psi2;
        w.rho = pairwiseLimit(w.rho, rho(k), rho(l), f, p1, p2);
        w.P = pairwiseLimit(w.P, P(k), P(l), f, p1, p2);
        for (int d = 0; d < Dim; ++d)
            w.v[d] = pairwiseLimit(w.v[d], v(k, d), v(l, d), f, p1, p2);
    }

    //! The shear viscosity of particle k (from its P / rho) and its stress (eq. 4.21) from the
    //! limited velocity gradient.
    KOKKOS_INLINE_FUNCTION double stressOf(int k, double (&S)[Dim][Dim]) const {
        double G[Dim][Dim];
        return particleStress<Dim>(params.viscosity, grad_v, k,
                                   params.eos.energyFromPressure(rho(k), P(k)), G, S);
    }

    //! Momentum and energy fluxes from a to b through their face; dx_ab = x_b - x_a, and W_a,
    //! W_b the kernel at r with h_a, h_b. Returns false when the face has no area.
    KOKKOS_INLINE_FUNCTION bool faceFlux(int a, int b, const double (&dx_ab)[Dim], double W_a,
                                         double W_b, double (&F_p)[Dim], double& F_E) const {
        double A[Dim];
        faceArea(matrixOf(a), W_a, m(a) / rho(a), matrixOf(b), W_b, m(b) / rho(b), dx_ab, A);
        double A2 = 0.0;
        for (int d = 0; d < Dim; ++d)
            A2 += A[d] * A[d];
        if (!(A2 > 0.0))
            return false;
        const double A_norm = math::sqrt(A2);
        const double inv_A = 1.0 / A_norm; // one division for the three components of n
        const double f = faceFraction(h(a), h(b));
        double s_a[Dim], s_b[Dim];
        for (int d = 0; d < Dim; ++d) {
            s_a[d] = f * dx_ab[d];
            s_b[d] = s_a[d] - dx_ab[d];
        }
        FaceSide<Dim> L = sideOf(a, s_a), R = sideOf(b, s_b);
        if (params.gizmo_limiter) {
            limitPairwise(L, a, b, f);
            limitPairwise(R, b, a, 1.0 - f);
        }
        // Positivity: a side whose rho or P would not be positive falls back to first order.
        keepPositive(L, a);
        keepPositive(R, b);
        // The face frame moves with the interpolated particle velocity.
        double u_L = 0.0, u_R = 0.0, v_face_A = 0.0;
        for (int d = 0; d < Dim; ++d) {
            const double v_face = v(a, d) + f * (v(b, d) - v(a, d));
            const double n_d = A[d] * inv_A;
            u_L += (L.v[d] - v_face) * n_d;
            u_R += (R.v[d] - v_face) * n_d;
            v_face_A += v_face * A[d];
        }
        const auto star = Riemann::contact({L.rho, u_L, L.P}, {R.rho, u_R, R.P}, params.eos.gamma);
        for (int d = 0; d < Dim; ++d)
            F_p[d] = star.p * A[d];
        F_E = star.p * (star.u * A_norm + v_face_A);
        if constexpr (Viscosity) {
            // The face stress is the mean of both sides' (Pi = P I - S, eq. 4.1); its work
            // moves with the face velocity (eq. 4.9).
            double S_a[Dim][Dim], S_b[Dim][Dim];
            stressOf(a, S_a);
            stressOf(b, S_b);
            for (int d = 0; d < Dim; ++d) {
                double SA = 0.0;
                for (int e = 0; e < Dim; ++e)
                    SA += 0.5 * (S_a[d][e] + S_b[d][e]) * A[e];
                F_p[d] -= SA;
                F_E -= SA * (v(a, d) + f * (v(b, d) - v(a, d)));
            }
        }
        return true;
    }

    //! The momentum and energy rates of pair (i, j) on i (eq. 1.86: -F_ij . A_ij); false when
    //! neither kernel reaches the other or the face has no area.
    KOKKOS_INLINE_FUNCTION bool onFirst(int i, int j, const PairGeometry<Dim>& pair,
                                        double (&dp)[Dim], double& dE) const {
        const double W_i = Kernel::W(pair.r, h(i));
        const double W_j = Kernel::W(pair.r, h(j));
        if (W_i == 0.0 && W_j == 0.0) // outside both supports: list padding
            return false;
        // Canonical order: the lower ID is a; pair.dx = x_i - x_j.
        const bool i_is_a = id(i) < id(j);
        double dx_ab[Dim];
        for (int d = 0; d < Dim; ++d)
            dx_ab[d] = i_is_a ? -pair.dx[d] : pair.dx[d];
        double F_p[Dim], F_E = 0.0;
        const bool has_face = i_is_a ? faceFlux(i, j, dx_ab, W_i, W_j, F_p, F_E)
                                     : faceFlux(j, i, dx_ab, W_j, W_i, F_p, F_E);
        if (!has_face)
            return false;
        // Outflow for a, inflow for b.
        const double sign = i_is_a ? -1.0 : 1.0;
        for (int d = 0; d < Dim; ++d)
            dp[d] = sign * F_p[d];
        dE = sign * F_E;
        return true;
    }
};

//! Whether particle i, evaluated now with a step of `step_i` ticks, owns the pair (i, j): its
//! half steps set how long the pair's flux acts on both (j was not evaluated now, or had a
//! longer step, or the same step and a higher ID). Exactly one of the two owns each pair at
//! each evaluation, so block steps conserve momentum and energy (the shorter step integrates
//! the pair, as in GIZMO).
BILLOW_FUNCTION bool ownsPair(int step_i, bool j_evaluated, int step_j, std::int64_t id_i,
                              std::int64_t id_j) {
    return !j_evaluated || step_i < step_j || (step_i == step_j && id_i < id_j);
}

//! Gather pass over j with r < max(2 h_i, 2 h_j) (a symmetric list) for the particles
//! evaluated now (`rows`, whose steps end at ti_now): the rates of all of i's faces, the
//! signal velocity and the step limit. Where i's kicks integrate a pair over other half steps
//! than the pair's owner's (ownsPair), MfmReactionPass gives i the difference.
template <class Kernel, class Riemann, class Mem, bool Viscosity = false>
struct MfmFluxPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Ints = Kokkos::View<int*, Mem>;

    MfmFace<Kernel, Riemann, Mem, Viscosity> face; //!< the pair arithmetic
    double tick;                                   //!< seconds per integer time unit
    int evaluation;                                //!< index of this evaluation
    Scalars c;                                     //!< sound speeds, locals and ghosts
    Ints step_begin, step_end;                     //!< current steps, locals and ghosts
    Vectors acceleration;                          //!< output dv/dt (locals)
    Scalars rate;                      //!< output de/dt of the specific total energy (locals)
    Scalars signal;                    //!< output max_j v_sig,ij (locals)
    Scalars dt_limit;                  //!< output time-step limit (locals)
    Ints evaluated_at, evaluated_step; //!< output: `evaluation` and the step, for the reactions
    Scalars dt_diffusion;              //!< viscosity only: output C h^2 / nu (locals)

    //! Per-particle sums, held in registers.
    struct Accumulator {
        double dp[Dim]; //!< d(m v)/dt
        double dE;      //!< d(m e)/dt
        double v_sig;   //!< largest pair signal velocity
        int step;       //!< i's current step
        int min_step;   //!< shortest current step among the neighbours
        double vi[Dim]; //!< v_i
        double h_i, c_i;
    };

    //! Loads i's state.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        for (int d = 0; d < Dim; ++d) {
            a.dp[d] = 0.0;
            a.vi[d] = face.v(i, d);
        }
        a.dE = 0.0;
        a.h_i = face.h(i);
        a.c_i = c(i);
        a.v_sig = 2.0 * a.c_i;
        a.step = step_end(i) - step_begin(i);
        a.min_step = a.step;
    }

    //! Adds the pair (i, j).
    KOKKOS_INLINE_FUNCTION void interact(int i, int j, const PairGeometry<Dim>& pair,
                                         Accumulator& a) const {
        if (!(pair.r > 0.0))
            return;
        double dp[Dim], dE = 0.0;
        if (face.onFirst(i, j, pair, dp, dE)) {
            for (int d = 0; d < Dim; ++d)
                a.dp[d] += dp[d];
            a.dE += dE;
        }
        // Signal velocity c_i + c_j - min(0, v_ij . r_hat) (GIZMO's, beta = 1 of eq. 2.13).
        double w = 0.0;
        for (int d = 0; d < Dim; ++d)
            w += (a.vi[d] - face.v(j, d)) * pair.dx[d];
        w /= pair.r;
        const double v_sig = a.c_i + c(j) - (w < 0.0 ? w : 0.0);
        a.v_sig = v_sig > a.v_sig ? v_sig : a.v_sig;
        const int step_j = step_end(j) - step_begin(j);
        a.min_step = (step_j > 0 && (a.min_step <= 0 || step_j < a.min_step)) ? step_j : a.min_step;
    }

    //! Stores the derivatives and the time-step limit.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        const double m_i = face.m(i);
        double a2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
            const double acc = a.dp[d] / m_i;
            acceleration(i, d) = acc;
            a2 += acc * acc;
        }
        rate(i) = a.dE / m_i;
        signal(i) = a.v_sig;
        // Courant condition on the particle's own size L_i = V_i^(1/d) (GIZMO's dt = 2 C L /
        // v_sig).
        const double L_i = dimensionRoot<Dim>(m_i / face.rho(i));
        double dt_courant = a.v_sig > 0.0 ? 2.0 * face.params.courant * L_i / a.v_sig : 1e300;
        if constexpr (Viscosity) {
            const auto& params = face.params;
            const double eta =
                params.viscosity.shear(params.eos.energyFromPressure(face.rho(i), face.P(i)));
            const double dt_nu = params.viscosity.diffusionStep(eta, face.rho(i), a.h_i);
            dt_diffusion(i) = dt_nu;
            dt_courant = dt_nu < dt_courant ? dt_nu : dt_courant;
        }
        const double dt = stepLimit(dt_courant, a2, face.params.acceleration_eta, 2.0 * a.h_i,
                                    a.min_step, face.params.neighbour_step_ratio, tick);
        dt_limit(i) = dt;
        evaluated_at(i) = evaluation;
        evaluated_step(i) = a.step;
    }
};

} // namespace billow::kernels
