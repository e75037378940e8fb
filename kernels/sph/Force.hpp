//! \brief The SPH force pass: the grad-h pressure force (thesis eq. 1.58/1.63), the adiabatic
//! energy equation (eq. 1.64) or the entropy equation (eq. 1.60), artificial viscosity
//! (eq. 2.11-2.13), artificial conductivity (eq. 2.6-2.7, compiled in only when `Conduction`),
//! physical viscosity (eq. 4.21-4.25 with the heating of eq. 4.32, compiled in only when
//! `Viscosity`), and the particle's time-step limit (eq. 2.20, the acceleration criterion and,
//! with viscosity, the diffusion limit).
#pragma once

#include "Pair.hpp"
#include "TimeStepLimit.hpp"
#include "sph/ArtificialConductivity.hpp"
#include "sph/ArtificialViscosity.hpp"
#include "sph/SphParams.hpp"
#include "viscosity/Braginskii.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Gather pass over j with r < max(2 h_i, 2 h_j) (a symmetric list): each pair term is the
//! exact negative of its partner's, so momentum and energy are conserved pairwise.
template <class Kernel, bool Conduction, class Mem, bool Viscosity = false>
struct SphForcePass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Ints = Kokkos::View<int*, Mem>;
    using Tensors = Kokkos::View<double* [Dim][Dim], Mem>;
    using Singles = Kokkos::View<float*, Mem>;

    SphParams params;                         //!< options
    double tick;                              //!< seconds per integer time unit
    Scalars m, h;                             //!< locals and ghosts
    Singles rho, P, omega, c, alpha, balsara; //!< locals and ghosts
    Vectors v;                                //!< velocities, locals and ghosts
    Scalars u;                                //!< conduction only, locals and ghosts
    Singles alpha_c;                          //!< conduction only, locals and ghosts
    Tensors grad_v;                           //!< viscosity only: eq. 4.22, locals and ghosts
    Ints step_begin, step_end;                //!< current steps, locals and ghosts
    Vectors acceleration;                     //!< output dv/dt (locals)
    Scalars rate;                             //!< output dA/dt or du/dt (locals)
    Singles signal;                           //!< output max_j v_sig,ij (locals)
    Scalars dt_limit;                         //!< output time-step limit (locals)
    Scalars dt_diffusion;                     //!< viscosity only: output C h^2 / nu (locals)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.neighbours(m, Fields::Mass);
        f.neighbours(h, Fields::SmoothingLength);
        f.neighbours(rho, Fields::Density);
        f.neighbours(P, Fields::Pressure);
        f.neighbours(omega, Fields::Omega);
        f.neighbours(c, Fields::SoundSpeed);
        f.neighbours(alpha, Fields::ViscosityAlpha);
        f.neighbours(balsara, Fields::BalsaraSwitch);
        f.neighbours(v, Fields::Velocity);
        if constexpr (Conduction) {
            f.neighbours(u, Fields::InternalEnergy);
            f.neighbours(alpha_c, Fields::ConductivityAlpha);
        }
        if constexpr (Viscosity) {
            f.neighbours(grad_v, Fields::ViscousVelocityGradient);
            f.own(dt_diffusion, Fields::DiffusionTimeStep);
        }
        f.neighbours(step_begin, Fields::StepBegin);
        f.neighbours(step_end, Fields::StepEnd);
        f.own(acceleration, Fields::Acceleration);
        f.own(rate, Fields::ThermalRate);
        f.own(signal, Fields::SignalVelocity);
        f.own(dt_limit, Fields::TimeStepLimit);
    }

    //! Per-particle sums, held in registers.
    struct Accumulator {
        double a[Dim];  //!< acceleration
        double du_pdv;  //!< sum m_j v_ij . grad W(h_i) (adiabatic term of eq. 1.64)
        double du_diss; //!< dissipative du/dt: viscous heating and conduction
        double v_sig;   //!< largest pair signal velocity
        int min_step;   //!< shortest current step among the neighbours
        double vi[Dim]; //!< v_i
        double h_i, rho_i, c_i, alpha_i, f_i, P_term_i, P_i, u_i, alpha_c_i; //!< i's state
        double inv_H_i;                                                      //!< 1 / (2 h_i)
        double S_term_i[Dim][Dim]; //!< viscosity only: S_i / rho_i^2 (eq. 4.24-4.25)
        double heating;            //!< viscosity only: S_i : G_i / rho_i (eq. 4.32)
        double eta_i;              //!< viscosity only: eta_i
    };

    //! The viscous stress of particle k (eq. 4.21) and its shear viscosity.
    KOKKOS_INLINE_FUNCTION double stressOf(int k, double (&G)[Dim][Dim],
                                           double (&S)[Dim][Dim]) const {
        return particleStress<Dim>(params.physical_viscosity, grad_v, k,
                                   params.eos.energyFromPressure(rho(k), P(k)), G, S);
    }

    //! 1 / H_k = 1 / (2 h_k) and the pressure term P_k / (Omega_k rho_k^2) of eq. 1.63 from one
    //! division: divisions dominate a pair's cost. i and j get theirs from this one function,
    //! so the two evaluations of a pair use the same bits and its forces stay exact negatives.
    KOKKOS_INLINE_FUNCTION void pairFactors(int k, double& inv_H, double& P_term) const {
        const double H = Kernel::support * h(k);
        const double rho_k = rho(k); // in double before the products: rho is stored in float
        const double q = omega(k) * rho_k * rho_k;
        const double inv = 1.0 / (H * q);
        inv_H = q * inv;
        P_term = P(k) * H * inv;
    }

    //! Loads i's state into registers.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        for (int d = 0; d < Dim; ++d) {
            a.a[d] = 0.0;
            a.vi[d] = v(i, d);
        }
        a.du_pdv = 0.0;
        a.du_diss = 0.0;
        a.h_i = h(i);
        a.rho_i = rho(i);
        a.c_i = c(i);
        a.v_sig = 2.0 * a.c_i;
        a.min_step = step_end(i) - step_begin(i);
        a.alpha_i = alpha(i);
        a.f_i = balsara(i);
        a.P_i = P(i);
        pairFactors(i, a.inv_H_i, a.P_term_i);
        a.u_i = Conduction ? u(i) : 0.0;
        a.alpha_c_i = Conduction ? alpha_c(i) : 0.0;
        if constexpr (Viscosity) {
            double G[Dim][Dim], S[Dim][Dim];
            a.eta_i = stressOf(i, G, S);
            a.heating = contract<Dim>(S, G) / a.rho_i;
            const double inv_rho2 = 1.0 / (a.rho_i * a.rho_i);
            for (int d = 0; d < Dim; ++d)
                for (int e = 0; e < Dim; ++e)
                    a.S_term_i[d][e] = S[d][e] * inv_rho2;
        }
    }

    //! Pair terms of `L` neighbours at a time (the lane form of NeighborLoop.hpp): pairTerms
    //! fills lane l without a branch, so that the lanes vectorise, and addTerms adds lane l to
    //! the sums in list order, so the sums are those of a loop over one pair at a time.
    template <int L>
    struct Lanes {
        double accel[Dim][L];          //!< pressure and artificial viscosity along r_hat
        double du_pdv[L];              //!< m_j v_ij . grad W(h_i)
        double du_viscous[L];          //!< artificial viscosity's heating
        double du_conduction[L];       //!< conduction only
        double accel_physical[Dim][L]; //!< physical viscosity only
        double v_sig[L];               //!< pair signal velocity (0 where the pair does not count)
        int step[L];                   //!< j's current step (0 where the pair does not count)
    };

    //! Lane l: the terms of the pair (i, j). A pair at r = 0 or outside both supports (the
    //! list's padding) counts for nothing: every term is chosen to be +0, so that neither a
    //! rounding at a support's edge nor a non-finite field of a padding j reaches the sums.
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator& a, const int j,
                                          const PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        const double u_i = pair.r * a.inv_H_i;
        // Bitwise operators: short-circuit ones would put branches in the lane loop.
        const bool counts = (pair.r > 0.0) & ((u_i < 1.0) | (pair.r < Kernel::support * h(j)));
        double inv_H_j, P_term_j;
        pairFactors(j, inv_H_j, P_term_j);
        const double u_j = pair.r * inv_H_j;
        const double F_i = Kernel::dWdrInside(u_i < 1.0 ? u_i : 1.0, a.inv_H_i);
        const double F_j = Kernel::dWdrInside(u_j < 1.0 ? u_j : 1.0, inv_H_j);
        const double m_j = m(j);
        const double rho_j = rho(j);
        const double inv_r = 1.0 / (counts ? pair.r : 1.0);
        double w = 0.0; // v_ij . r_hat
        for (int d = 0; d < Dim; ++d)
            w += (a.vi[d] - v(j, d)) * pair.dx[d];
        w *= inv_r;

        // Pressure force with grad-h terms (eq. 1.63), written as a scalar along r_hat.
        double radial = -m_j * (a.P_term_i * F_i + P_term_j * F_j);
        t.du_pdv[l] = counts ? m_j * w * F_i : 0.0;

        // Artificial viscosity (eq. 2.11-2.13).
        const double c_j = c(j);
        const double v_sig = signalVelocity(a.c_i, c_j, w, params.artificial_viscosity.beta);
        t.v_sig[l] = counts ? v_sig : 0.0;
        const double inv_rho_ij = 2.0 / (a.rho_i + rho_j);
        const double F_bar = 0.5 * (F_i + F_j);
        const double Pi = viscousPi(0.5 * (a.alpha_i + alpha(j)), 0.5 * (a.f_i + balsara(j)), v_sig,
                                    w, inv_rho_ij);
        radial -= m_j * Pi * F_bar;
        t.du_viscous[l] = counts ? 0.5 * m_j * Pi * F_bar * w : 0.0;

        // Artificial conductivity (eq. 2.6-2.7).
        if constexpr (Conduction) {
            const double v_c = conductionSignalVelocity(a.P_i, P(j), inv_rho_ij);
            const double rate = conductionRate(m_j, inv_rho_ij, 0.5 * (a.alpha_c_i + alpha_c(j)),
                                               v_c, a.u_i, u(j), F_bar);
            t.du_conduction[l] = counts ? rate : 0.0;
        }

        for (int d = 0; d < Dim; ++d)
            t.accel[d][l] = counts ? radial * pair.dx[d] * inv_r : 0.0;

        // Physical viscosity (eq. 4.24-4.25), with grad W(h_j) in j's term (the grad-h form's
        // symmetrisation), so the pair terms are exact negatives and momentum is conserved.
        if constexpr (Viscosity) {
            double G_j[Dim][Dim], S_j[Dim][Dim];
            stressOf(j, G_j, S_j);
            const double w_i = m_j * F_i * inv_r;
            const double w_j = m_j * F_j * inv_r / (rho_j * rho_j);
            for (int d = 0; d < Dim; ++d) {
                double sum = 0.0;
                for (int e = 0; e < Dim; ++e)
                    sum += (w_i * a.S_term_i[d][e] + w_j * S_j[d][e]) * pair.dx[e];
                t.accel_physical[d][l] = counts ? sum : 0.0;
            }
        }
        t.step[l] = counts ? step_end(j) - step_begin(j) : 0;
    }

    //! Adds lane l to the sums, in the order of a pair at a time. A lane that does not count
    //! adds +0, which leaves every sum as it was.
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        a.du_pdv += t.du_pdv[l];
        a.v_sig = t.v_sig[l] > a.v_sig ? t.v_sig[l] : a.v_sig;
        a.du_diss += t.du_viscous[l];
        if constexpr (Conduction)
            a.du_diss += t.du_conduction[l];
        for (int d = 0; d < Dim; ++d)
            a.a[d] += t.accel[d][l];
        if constexpr (Viscosity) {
            for (int d = 0; d < Dim; ++d)
                a.a[d] += t.accel_physical[d][l];
        }
        const int step_j = t.step[l];
        a.min_step = (step_j > 0 && (a.min_step <= 0 || step_j < a.min_step)) ? step_j : a.min_step;
    }

    //! Stores the derivatives and the time-step limit.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        double a2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
            acceleration(i, d) = a.a[d];
            a2 += a.a[d] * a.a[d];
        }
        // Viscous heating S_i : G_i / rho_i (eq. 4.32; eq. 4.31 for the entropy) is exactly the
        // work of the pair forces above with the gradient of eq. 4.22, so energy is conserved.
        const double du_diss = Viscosity ? a.du_diss + a.heating : a.du_diss;
        rate(i) = params.entropy() ? params.eos.entropyRate(a.rho_i, du_diss)
                                   : a.P_term_i * a.du_pdv + du_diss;
        signal(i) = a.v_sig;
        // Courant condition dt = C H / v_sig (eq. 2.20) and dt = sqrt(2 eta H / |a|), with H = 2h
        // the support radius (Gadget's h, for which the thesis' C = 0.15 was chosen).
        const double H_i = 2.0 * a.h_i;
        double dt_courant = a.v_sig > 0.0 ? params.steps.courant * H_i / a.v_sig : 1e300;
        if constexpr (Viscosity) {
            const double dt_nu = params.physical_viscosity.diffusionStep(a.eta_i, a.rho_i, a.h_i);
            dt_diffusion(i) = dt_nu;
            dt_courant = dt_nu < dt_courant ? dt_nu : dt_courant;
        }
        const double dt = stepLimit(dt_courant, a2, params.steps.acceleration_eta, H_i, a.min_step,
                                    params.steps.neighbour_step_ratio, tick);
        dt_limit(i) = dt;
    }
};

} // namespace billow::kernels
