//! \brief The SPH density pass with the smoothing-length iteration: rho_i (thesis eq. 1.41),
//! the grad-h term Omega_i (eq. 1.48), div v and curl v (eq. 1.50), the shock indicator R_i of
//! the Cullen & Dehnen switch (eq. 2.15) and grad u for the time-dependent conductivity
//! (eq. 2.9). Run repeatedly over the particles whose h has not converged.
#pragma once

#include "Pair.hpp"
#include "sph/ArtificialConductivity.hpp"
#include "sph/ArtificialViscosity.hpp"
#include "sph/SmoothingLength.hpp"
#include "sph/SphParams.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Gather pass over j within 2 h_i. Reads only fields it never writes, so the result does not
//! depend on the order in which particles finish.
template <class Kernel, bool Conduction, class Mem>
struct SphDensityPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Ints = Kokkos::View<int*, Mem>;
    using Singles = Kokkos::View<float*, Mem>;

    SphParams params;               //!< options
    double tick;                    //!< seconds per integer time unit (for the switch's dt)
    int ti_now;                     //!< current integer time
    Scalars m;                      //!< masses (locals and ghosts)
    Vectors v;                      //!< velocities (locals and ghosts)
    Scalars u;                      //!< specific energies (locals and ghosts; conduction only)
    Singles div_previous;           //!< div v of the previous evaluation (locals and ghosts)
    Scalars thermal;                //!< A or u of the locals
    Scalars h;                      //!< smoothing lengths (locals; written while iterating)
    HIteration<Dim, Mem> iteration; //!< h iteration state (its h is `h`)
    Ints step_begin;                //!< start of the current step, integer time (locals)
    Singles c;                      //!< sound speeds of the last evaluation (locals and ghosts)
    Singles rho, omega, div, curl, balsara, alpha, alpha_c; //!< outputs (locals)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.neighbours(m, Fields::Mass);
        f.neighbours(v, Fields::Velocity);
        if constexpr (Conduction)
            f.neighbours(u, Fields::InternalEnergy);
        f.neighbours(div_previous, Fields::PreviousDivergence);
        f.neighbours(c, Fields::SoundSpeed);
        f.own(thermal, f.thermal());
        f.own(h, Fields::SmoothingLength);
        f.own(step_begin, Fields::StepBegin);
        f.own(rho, Fields::Density);
        f.own(omega, Fields::Omega);
        f.own(div, Fields::VelocityDivergence);
        f.own(curl, Fields::VelocityCurl);
        f.own(balsara, Fields::BalsaraSwitch);
        f.own(alpha, Fields::ViscosityAlpha);
        if constexpr (Conduction)
            f.own(alpha_c, Fields::ConductivityAlpha);
    }

    //! Per-particle sums, held in registers.
    struct Accumulator {
        double n;           //!< sum W(h_i): number density
        double dn_dh;       //!< sum dW/dh
        double rho;         //!< sum m W
        double drho_dh;     //!< sum m dW/dh
        double R;           //!< sum sign(div v_j) m_j W (eq. 2.15)
        double div;         //!< sum m_j (v_j - v_i) . grad W
        double curl[3];     //!< sum m_j (v_j - v_i) x grad W
        double vi[Dim];     //!< v_i
        double grad_u[Dim]; //!< sum m_j (u_j - u_i) grad W (conduction only)
        double u_i;         //!< u_i (conduction only)
        double c_i;         //!< c_i
        double v_sig;       //!< max_j (c_i + c_j) / 2 - min(0, w_ij): the switch's signal speed
        double inv_H;       //!< 1 / (2 h_i)
    };

    //! Self contribution at r = 0.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        a.inv_H = Kernel::inverseSupport(h(i));
        const auto k = Kernel::valuesAt(0.0, a.inv_H);
        a.n = k.W;
        a.dn_dh = k.dWdh;
        a.rho = m(i) * k.W;
        a.drho_dh = m(i) * k.dWdh;
        a.R = (div_previous(i) < 0.0 ? -1.0 : 1.0) * m(i) * k.W;
        a.div = 0.0;
        for (int axis = 0; axis < 3; ++axis)
            a.curl[axis] = 0.0;
        for (int d = 0; d < Dim; ++d) {
            a.vi[d] = v(i, d);
            a.grad_u[d] = 0.0;
        }
        a.u_i = Conduction ? u(i) : 0.0;
        a.c_i = c(i);
        a.v_sig = a.c_i;
    }

    //! Pair terms of `L` neighbours at a time (the lane form of NeighborLoop.hpp): pairTerms
    //! fills lane l, without a branch so that the lanes vectorise, and addTerms adds lane l to
    //! the sums in list order, so the sums are those of a loop over one pair at a time.
    template <int L>
    struct Lanes {
        double W[L], dWdh[L];   //!< the kernel and its h-derivative (number density)
        double mW[L], mdWdh[L]; //!< the same weighted by m_j (mass density)
        double RW[L];           //!< sign(div v_j) m_j W (eq. 2.15)
        double div[L];          //!< m_j (v_j - v_i) . grad W
        double curl[3][L];      //!< m_j (v_j - v_i) x grad W
        double grad_u[Dim][L];  //!< m_j (u_j - u_i) grad W (conduction only)
        double v_sig[L];        //!< the switch's pair signal speed (0 where it does not count)
    };

    //! Lane l: the terms of j. Beyond i's support (the list's padding) every term is +0: u is
    //! clamped to 1, where the kernel vanishes, and the terms are chosen, so that a non-finite
    //! field of a padding j cannot reach the sums. At r = 0 (a particle on top of i) only the
    //! kernel's own terms count: there is no gradient.
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator& a, const int j,
                                          const PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        const double u_ij = pair.r * a.inv_H;
        const bool inside = u_ij < 1.0;
        const auto k = Kernel::valuesInside(inside ? u_ij : 1.0, a.inv_H);
        const double m_j = m(j);
        t.W[l] = inside ? k.W : 0.0;
        t.dWdh[l] = inside ? k.dWdh : 0.0;
        t.mW[l] = inside ? m_j * k.W : 0.0;
        t.mdWdh[l] = inside ? m_j * k.dWdh : 0.0;
        // Loaded and compared whatever `inside` is: under a condition it would be a branch.
        const double signed_m_j = div_previous(j) < 0.0 ? -m_j : m_j;
        t.RW[l] = inside ? signed_m_j * k.W : 0.0;
        // grad_i W_ij = dW/dr r_ij / r with r_ij = x_i - x_j; one division per pair (the
        // divisor 1 keeps a lane at r = 0 finite). & and ?: : no branch in the lanes.
        const bool gradient = inside & (pair.r > 0.0);
        const double inv_r = 1.0 / (gradient ? pair.r : 1.0);
        const double F = k.dWdr * inv_r;
        double dv[Dim];
        double dv_dot = 0.0;
        for (int d = 0; d < Dim; ++d) {
            dv[d] = v(j, d) - a.vi[d];
            dv_dot += dv[d] * pair.dx[d];
        }
        t.div[l] = gradient ? m_j * F * dv_dot : 0.0;
        // Cullen & Dehnen's signal speed, over j inside i's support (where W > 0: every shape
        // is at least (1 - u)^8 >= 2^-424 there); w_ij = -dv.dx / r.
        const double w = -dv_dot * inv_r;
        const double vs = 0.5 * (a.c_i + c(j)) - (w < 0.0 ? w : 0.0);
        t.v_sig[l] = gradient ? vs : 0.0;
        double curl[3] = {0.0, 0.0, 0.0};
        if constexpr (Dim == 2) {
            curl[2] = m_j * F * (dv[0] * pair.dx[1] - dv[1] * pair.dx[0]);
        } else if constexpr (Dim == 3) {
            curl[0] = m_j * F * (dv[1] * pair.dx[2] - dv[2] * pair.dx[1]);
            curl[1] = m_j * F * (dv[2] * pair.dx[0] - dv[0] * pair.dx[2]);
            curl[2] = m_j * F * (dv[0] * pair.dx[1] - dv[1] * pair.dx[0]);
        }
        for (int axis = 0; axis < 3; ++axis)
            t.curl[axis][l] = gradient ? curl[axis] : 0.0;
        if constexpr (Conduction) {
            const double du = m_j * (u(j) - a.u_i) * F;
            for (int d = 0; d < Dim; ++d)
                t.grad_u[d][l] = gradient ? du * pair.dx[d] : 0.0;
        }
    }

    //! Adds lane l to the sums. A lane that does not count adds +0, which leaves every sum as
    //! it was.
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        a.n += t.W[l];
        a.dn_dh += t.dWdh[l];
        a.rho += t.mW[l];
        a.drho_dh += t.mdWdh[l];
        a.R += t.RW[l];
        a.div += t.div[l];
        for (int axis = 0; axis < 3; ++axis)
            a.curl[axis] += t.curl[axis][l];
        if constexpr (Conduction) {
            for (int d = 0; d < Dim; ++d)
                a.grad_u[d] += t.grad_u[d][l];
        }
        a.v_sig = t.v_sig[l] > a.v_sig ? t.v_sig[l] : a.v_sig;
    }

    //! Accepts h and stores the density quantities, or proposes the next h.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        double h_i;
        if (!iteration.step(i, a.n, a.dn_dh, params.neighbours, params.h_tolerance, h_i))
            return;
        const double rho_i = a.rho;
        // Omega = 1 - dh/drho sum m dW/dh with h proportional to rho^(-1/d) (eq. 1.48).
        const double omega_i = 1.0 + h_i / (Dim * rho_i) * a.drho_dh;
        const double div_i = a.div / (omega_i * rho_i);
        const double curl_i =
            math::sqrt(a.curl[0] * a.curl[0] + a.curl[1] * a.curl[1] + a.curl[2] * a.curl[2]) /
            (omega_i * rho_i);
        rho(i) = rho_i;
        omega(i) = omega_i;
        div(i) = div_i;
        curl(i) = curl_i;

        const double P_i = params.entropy() ? thermal(i) * math::pow(rho_i, params.eos.gamma)
                                            : params.eos.pressureFromEnergy(rho_i, thermal(i));
        const double c_i = params.eos.soundSpeed(rho_i, P_i);
        balsara(i) =
            params.artificial_viscosity.balsara ? balsaraSwitch(div_i, curl_i, c_i, h_i) : 1.0;
        if (params.artificial_viscosity.mode == ViscositySwitch::CullenDehnen) {
            const double dt = (ti_now - step_begin(i)) * tick;
            CullenDehnenState cd;
            cd.alpha = alpha(i);
            cd.div_v = div_i;
            cd.div_dot = dt > 0.0 ? (div_i - div_previous(i)) / dt : 0.0;
            cd.curl_v = curl_i;
            cd.R = a.R / rho_i;
            cd.h = 2.0 * h_i; // Gadget's and Cullen & Dehnen's h is the support radius
            cd.v_sig = a.v_sig > c_i ? a.v_sig : c_i;
            cd.dt = dt;
            alpha(i) = cullenDehnenAlpha(cd, params.artificial_viscosity.alpha_min,
                                         params.artificial_viscosity.alpha_max,
                                         params.artificial_viscosity.decay_length);
        }
        if constexpr (Conduction) {
            if (params.conductivity.mode == ConductivityMode::TimeDependent) {
                double g2 = 0.0;
                for (int d = 0; d < Dim; ++d)
                    g2 += a.grad_u[d] * a.grad_u[d];
                alpha_c(i) = timeDependentConductivity(2.0 * h_i, math::sqrt(g2) / rho_i, a.u_i,
                                                       params.conductivity.alpha_min,
                                                       params.conductivity.alpha_max);
            }
        }
    }
};

} // namespace billow::kernels
