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

//! What a face needs of one particle. Loaded once per row for i (the flux pass keeps it in
//! its accumulator), so that a pair gathers j's fields only.
template <int Dim>
struct FaceParticle {
    double m, h, rho, P;     //!< mass, smoothing length, density, pressure
    double v[Dim];           //!< velocity
    double grad_rho[Dim];    //!< limited density gradient
    double grad_P[Dim];      //!< limited pressure gradient
    double grad_v[Dim][Dim]; //!< limited velocity gradient dv_d / dx_e
    double B[Dim][Dim];      //!< the gradient matrix of eq. 1.79
    std::int64_t id;         //!< particle ID (sets the pair's order)
};

//! first ? x : y for every field, one select each: a loop over pairs stays without branches.
template <int Dim>
BILLOW_FUNCTION void chooseParticle(const bool first, const FaceParticle<Dim>& x,
                                    const FaceParticle<Dim>& y, FaceParticle<Dim>& out) {
    out.m = first ? x.m : y.m;
    out.h = first ? x.h : y.h;
    out.rho = first ? x.rho : y.rho;
    out.P = first ? x.P : y.P;
    for (int d = 0; d < Dim; ++d) {
        out.v[d] = first ? x.v[d] : y.v[d];
        out.grad_rho[d] = first ? x.grad_rho[d] : y.grad_rho[d];
        out.grad_P[d] = first ? x.grad_P[d] : y.grad_P[d];
        for (int e = 0; e < Dim; ++e) {
            out.grad_v[d][e] = first ? x.grad_v[d][e] : y.grad_v[d][e];
            out.B[d][e] = first ? x.B[d][e] : y.B[d][e];
        }
    }
    out.id = first ? x.id : y.id;
}

//! The face between two particles and its fluxes (the arithmetic both the flux pass and the
//! reaction pass do, bit for bit). Each pair is computed in the order of the particles' IDs
//! (the lower ID is the left state), so i's and j's evaluations of the pair agree exactly.
//! `Pairwise`: GIZMO's pairwise limiter of the face values (the GIZMO slope limiter's, on when
//! params.gizmoLimiter()), a template parameter since it changes the pair loop.
//!
//! With HLLC the pair arithmetic has no branch (the lane form of src/neighbors/NeighborLoop.hpp;
//! the exact solver iterates): the pair's sides are selected, every value is computed, and the
//! results of a pair without a face are not selected.
template <class Kernel, class Riemann, class Mem, bool Viscosity = false, bool Pairwise = false>
struct MfmFace {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Singles = Kokkos::View<float*, Mem>;
    using SingleVectors = Kokkos::View<float* [Dim], Mem>;
    using SingleTensors = Kokkos::View<float* [Dim][Dim], Mem>;
    using Ids = Kokkos::View<std::int64_t*, Mem>;
    using Particle = FaceParticle<Dim>; //!< one side's fields

    MfmParams params;               //!< options
    Scalars m, h;                   //!< locals and ghosts
    Singles rho, P;                 //!< locals and ghosts
    Vectors v;                      //!< locals and ghosts
    SingleVectors grad_rho, grad_P; //!< locals and ghosts
    SingleTensors B, grad_v;        //!< locals and ghosts
    Ids id;                         //!< particle IDs, locals and ghosts

    //! Names each View's particle field (src/hydro/PassFields.hpp): every field of a face is
    //! read at both of its particles.
    template <class Fields>
    void bind(Fields& f) {
        f.neighbours(m, Fields::Mass);
        f.neighbours(h, Fields::SmoothingLength);
        f.neighbours(rho, Fields::Density);
        f.neighbours(P, Fields::Pressure);
        f.neighbours(v, Fields::Velocity);
        f.neighbours(grad_rho, Fields::DensityGradient);
        f.neighbours(grad_P, Fields::PressureGradient);
        f.neighbours(B, Fields::GradientMatrix);
        f.neighbours(grad_v, Fields::VelocityGradient);
        f.neighbours(id, Fields::Id);
    }

    //! The fields of particle k.
    KOKKOS_FORCEINLINE_FUNCTION Particle particle(int k) const {
        Particle q;
        q.m = m(k);
        q.h = h(k);
        q.rho = rho(k);
        q.P = P(k);
        for (int d = 0; d < Dim; ++d) {
            q.v[d] = v(k, d);
            q.grad_rho[d] = grad_rho(k, d);
            q.grad_P[d] = grad_P(k, d);
            for (int e = 0; e < Dim; ++e) {
                q.grad_v[d][e] = grad_v(k, d, e);
                q.B[d][e] = B(k, d, e);
            }
        }
        q.id = id(k);
        return q;
    }

    //! The primitives of k extrapolated by s (limited gradients).
    KOKKOS_FORCEINLINE_FUNCTION static FaceSide<Dim> sideOf(const Particle& k,
                                                            const double (&s)[Dim]) {
        FaceSide<Dim> w;
        w.rho = reconstruct(k.rho, k.grad_rho, s);
        w.P = reconstruct(k.P, k.grad_P, s);
        for (int d = 0; d < Dim; ++d)
            w.v[d] = reconstruct(k.v[d], k.grad_v[d], s);
        return w;
    }

    //! First-order rho and P of k on a side where the reconstruction left either <= 0.
    KOKKOS_FORCEINLINE_FUNCTION static void keepPositive(FaceSide<Dim>& w, const Particle& k) {
        // x >= the smallest positive double is x > 0, NaN included. Written so, GCC 12's
        // partial-redundancy elimination does not merge this test with the Riemann solver's
        // vacuum test into a select of masks, which it cannot vectorise.
        constexpr double tiny = 0x1p-1074;
        const bool fallback = !(w.rho >= tiny) | !(w.P >= tiny);
        w.rho = fallback ? k.rho : w.rho;
        w.P = fallback ? k.P : w.P;
    }

    //! GIZMO's pairwise limiter on one side: k's face values against the pair (k, l).
    KOKKOS_FORCEINLINE_FUNCTION void limitPairwise(FaceSide<Dim>& w, const Particle& k,
                                                   const Particle& l, double f) const {
        const double p1 = params.pairwise_psi1, p2 = params.pairwise_psi2;
        w.rho = pairwiseLimit(w.rho, k.rho, l.rho, f, p1, p2);
        w.P = pairwiseLimit(w.P, k.P, l.P, f, p1, p2);
        for (int d = 0; d < Dim; ++d)
            w.v[d] = pairwiseLimit(w.v[d], k.v[d], l.v[d], f, p1, p2);
    }

    //! The stress of particle k (eq. 4.21) from its limited velocity gradient, with the shear
    //! viscosity of its P / rho.
    KOKKOS_FORCEINLINE_FUNCTION void stressOf(const Particle& k, double (&S)[Dim][Dim]) const {
        const double eta =
            params.physical_viscosity.shear(params.eos.energyFromPressure(k.rho, k.P));
        viscousStress<Dim>(k.grad_v, eta, params.physical_viscosity.bulk_ratio * eta, S);
    }

    //! Momentum and energy fluxes from a to b through their face of area A (|A| = A_norm,
    //! inv_A = 1 / |A|); dx_ab = x_b - x_a. A face without area gives non-finite or zero
    //! fluxes here, which onFirst does not select.
    KOKKOS_FORCEINLINE_FUNCTION void faceFlux(const Particle& a, const Particle& b,
                                              const double (&dx_ab)[Dim], const double (&A)[Dim],
                                              const double A_norm, const double inv_A,
                                              double (&F_p)[Dim], double& F_E) const {
        const double f = faceFraction(a.h, b.h);
        double s_a[Dim], s_b[Dim];
        for (int d = 0; d < Dim; ++d) {
            s_a[d] = f * dx_ab[d];
            s_b[d] = s_a[d] - dx_ab[d];
        }
        FaceSide<Dim> L = sideOf(a, s_a), R = sideOf(b, s_b);
        if constexpr (Pairwise) {
            limitPairwise(L, a, b, f);
            limitPairwise(R, b, a, 1.0 - f);
        }
        // Positivity: a side whose rho or P would not be positive falls back to first order.
        keepPositive(L, a);
        keepPositive(R, b);
        // The face frame moves with the interpolated particle velocity.
        double u_L = 0.0, u_R = 0.0, v_face_A = 0.0;
        double v_face[Dim];
        for (int d = 0; d < Dim; ++d) {
            v_face[d] = a.v[d] + f * (b.v[d] - a.v[d]);
            const double n_d = A[d] * inv_A;
            u_L += (L.v[d] - v_face[d]) * n_d;
            u_R += (R.v[d] - v_face[d]) * n_d;
            v_face_A += v_face[d] * A[d];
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
                F_E -= SA * v_face[d];
            }
        }
    }

    //! The momentum and energy rates of pair (i, j) on i (eq. 1.86: -F_ij . A_ij), with i's
    //! 1 / H_i = inv_H_i. Returns whether the pair has a face: r > 0, within a support and
    //! with area; where it has none, dp and dE are +0.
    KOKKOS_FORCEINLINE_FUNCTION bool onFirst(const Particle& p_i, const Particle& p_j,
                                             const PairGeometry<Dim>& pair, const double inv_H_i,
                                             double (&dp)[Dim], double& dE) const {
        // u clamped to 1, where every kernel vanishes: W = 0 beyond a support.
        const double inv_H_j = Kernel::inverseSupport(p_j.h);
        const double u_i = pair.r * inv_H_i, u_j = pair.r * inv_H_j;
        const double W_i = Kernel::WInside(u_i < 1.0 ? u_i : 1.0, inv_H_i);
        const double W_j = Kernel::WInside(u_j < 1.0 ? u_j : 1.0, inv_H_j);
        // Canonical order: the lower ID is a (outflow), the other b (inflow); pair.dx = x_i -
        // x_j, so dx_ab = sign dx_ij with sign = -1 where i is a.
        const bool i_is_a = p_i.id < p_j.id;
        Particle a, b;
        chooseParticle(i_is_a, p_i, p_j, a);
        chooseParticle(i_is_a, p_j, p_i, b);
        const double W_a = i_is_a ? W_i : W_j, W_b = i_is_a ? W_j : W_i;
        const double sign = i_is_a ? -1.0 : 1.0;
        double dx_ab[Dim];
        for (int d = 0; d < Dim; ++d)
            dx_ab[d] = sign * pair.dx[d];
        double A[Dim];
        faceArea(a.B, W_a, a.m / a.rho, b.B, W_b, b.m / b.rho, dx_ab, A);
        double A2 = 0.0;
        for (int d = 0; d < Dim; ++d)
            A2 += A[d] * A[d];
        // Outside both supports (the list's padding) A is zero or, with a non-finite field,
        // not a number: neither passes A2 > 0.
        const bool has_face = (pair.r > 0.0) & ((W_i != 0.0) | (W_j != 0.0)) & (A2 > 0.0);
        const double A_norm = math::sqrt(A2);
        const double inv_A = 1.0 / (has_face ? A_norm : 1.0); // one division for n
        double F_p[Dim], F_E;
        faceFlux(a, b, dx_ab, A, A_norm, inv_A, F_p, F_E);
        for (int d = 0; d < Dim; ++d)
            dp[d] = has_face ? sign * F_p[d] : 0.0;
        dE = has_face ? sign * F_E : 0.0;
        return has_face;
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
template <class Kernel, class Riemann, class Mem, bool Viscosity = false, bool Pairwise = false>
struct MfmFluxPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Ints = Kokkos::View<int*, Mem>;
    using Singles = Kokkos::View<float*, Mem>;

    MfmFace<Kernel, Riemann, Mem, Viscosity, Pairwise> face; //!< the pair arithmetic
    double tick;                                             //!< seconds per integer time unit
    int evaluation;                                          //!< index of this evaluation
    Singles c;                                               //!< sound speeds, locals and ghosts
    Ints step_begin, step_end;                               //!< current steps, locals and ghosts
    Vectors acceleration;                                    //!< output dv/dt (locals)
    Scalars rate;                      //!< output de/dt of the specific total energy (locals)
    Singles signal;                    //!< output max_j v_sig,ij (locals)
    Scalars dt_limit;                  //!< output time-step limit (locals)
    Ints evaluated_at, evaluated_step; //!< output: `evaluation` and the step, for the reactions
    Scalars dt_diffusion;              //!< viscosity only: output C h^2 / nu (locals)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        face.bind(f);
        f.neighbours(c, Fields::SoundSpeed);
        f.neighbours(step_begin, Fields::StepBegin);
        f.neighbours(step_end, Fields::StepEnd);
        f.own(acceleration, Fields::Acceleration);
        f.own(rate, Fields::ThermalRate);
        f.own(signal, Fields::SignalVelocity);
        f.own(dt_limit, Fields::TimeStepLimit);
        f.own(evaluated_at, Fields::EvaluatedAt);
        f.own(evaluated_step, Fields::EvaluatedStep);
        if constexpr (Viscosity)
            f.own(dt_diffusion, Fields::DiffusionTimeStep);
    }

    //! Per-particle sums, held in registers, and i's fields.
    struct Accumulator {
        double dp[Dim];        //!< d(m v)/dt
        double dE;             //!< d(m e)/dt
        double v_sig;          //!< largest pair signal velocity
        int step;              //!< i's current step
        int min_step;          //!< shortest current step among the neighbours
        FaceParticle<Dim> p_i; //!< i's fields, for every face
        double inv_H_i, c_i;   //!< 1 / (2 h_i), sound speed
    };

    //! Loads i's state.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        for (int d = 0; d < Dim; ++d)
            a.dp[d] = 0.0;
        a.dE = 0.0;
        a.p_i = face.particle(i);
        a.inv_H_i = Kernel::inverseSupport(a.p_i.h);
        a.c_i = c(i);
        a.v_sig = 2.0 * a.c_i;
        a.step = step_end(i) - step_begin(i);
        a.min_step = a.step;
    }

    //! The terms of `L` pairs at a time (the lane form of NeighborLoop.hpp): pairTerms fills
    //! lane l without a branch, addTerms adds lane l to the sums in list order.
    template <int L>
    struct Lanes {
        double dp[Dim][L]; //!< the face's momentum rate on i (+0 without a face)
        double dE[L];      //!< its energy rate on i (+0 without a face)
        double v_sig[L];   //!< pair signal velocity (0 at r = 0)
        int step[L];       //!< j's current step (0 at r = 0)
    };

    //! The traversal takes lanes where the Riemann solver's face vectorises. The exact solver
    //! iterates: its faces go one pair at a time (interact), skipping the list's padding, as
    //! do HLLC's with one lane (NeighborLoop.hpp).
    static constexpr bool use_lanes = Riemann::vectorises;

    //! Lane l: the face of the pair (i, j), its signal velocity and j's step.
    template <int L>
    KOKKOS_FORCEINLINE_FUNCTION void pairTerms(const Accumulator& a, const int j,
                                               const PairGeometry<Dim>& pair, Lanes<L>& t,
                                               const int l) const {
        double dp[Dim], dE;
        face.onFirst(a.p_i, face.particle(j), pair, a.inv_H_i, dp, dE);
        for (int d = 0; d < Dim; ++d)
            t.dp[d][l] = dp[d];
        t.dE[l] = dE;
        signalTerms(a, j, pair, t, l);
    }

    //! Lane l's signal velocity and j's step. As one pair at a time did before the lane form,
    //! they count for every pair at r > 0, the list's padding included.
    template <int L>
    KOKKOS_FORCEINLINE_FUNCTION void signalTerms(const Accumulator& a, const int j,
                                                 const PairGeometry<Dim>& pair, Lanes<L>& t,
                                                 const int l) const {
        // Signal velocity c_i + c_j - min(0, v_ij . r_hat) (GIZMO's, beta = 1 of eq. 2.13).
        const bool listed = pair.r > 0.0;
        double w = 0.0;
        for (int d = 0; d < Dim; ++d)
            w += (a.p_i.v[d] - face.v(j, d)) * pair.dx[d];
        w /= listed ? pair.r : 1.0;
        const double v_sig = a.c_i + c(j) - (w < 0.0 ? w : 0.0);
        t.v_sig[l] = listed ? v_sig : 0.0;
        // A product, not a select: the compiler would sink the loads of a select's one side
        // into a branch, and masked integer gathers do not vectorise.
        t.step[l] = (step_end(j) - step_begin(j)) * static_cast<int>(listed);
    }

    //! The pair (i, j) alone (use_lanes false, or one lane): a lane's terms, with no face
    //! computed outside both supports, where a lane's face would add +0 (the same sums).
    KOKKOS_INLINE_FUNCTION void interact(int, const int j, const PairGeometry<Dim>& pair,
                                         Accumulator& a) const {
        Lanes<1> t;
        const double u_j = pair.r * Kernel::inverseSupport(face.h(j));
        if (pair.r * a.inv_H_i >= 1.0 && u_j >= 1.0) {
            for (int d = 0; d < Dim; ++d)
                t.dp[d][0] = 0.0;
            t.dE[0] = 0.0;
            signalTerms(a, j, pair, t, 0);
        } else {
            pairTerms(a, j, pair, t, 0);
        }
        addTerms(t, 0, a);
    }

    //! Adds lane l to the sums, in the order of a pair at a time (+0 leaves a sum unchanged).
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        for (int d = 0; d < Dim; ++d)
            a.dp[d] += t.dp[d][l];
        a.dE += t.dE[l];
        a.v_sig = t.v_sig[l] > a.v_sig ? t.v_sig[l] : a.v_sig;
        const int step_j = t.step[l];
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
        double dt_courant = a.v_sig > 0.0 ? 2.0 * face.params.steps.courant * L_i / a.v_sig : 1e300;
        if constexpr (Viscosity) {
            const auto& params = face.params;
            const double eta = params.physical_viscosity.shear(
                params.eos.energyFromPressure(face.rho(i), face.P(i)));
            const double dt_nu = params.physical_viscosity.diffusionStep(eta, face.rho(i), a.p_i.h);
            dt_diffusion(i) = dt_nu;
            dt_courant = dt_nu < dt_courant ? dt_nu : dt_courant;
        }
        const double dt =
            stepLimit(dt_courant, a2, face.params.steps.acceleration_eta, 2.0 * a.p_i.h, a.min_step,
                      face.params.steps.neighbour_step_ratio, tick);
        dt_limit(i) = dt;
        evaluated_at(i) = evaluation;
        evaluated_step(i) = a.step;
    }
};

} // namespace billow::kernels
