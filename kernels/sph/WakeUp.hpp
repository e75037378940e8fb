//! \brief The time-step limiter of Saitoh & Makino (2009) with OpenGadget3's signal-velocity
//! wake-up (thesis eq. 2.21; Pakmor et al. 2012): an inactive particle is woken when an active
//! neighbour's pair signal velocity exceeds f_w times its own, or when its step is more than
//! neighbour_step_ratio times longer than the neighbour's new step.
#pragma once

#include "Pair.hpp"
#include "sph/ArtificialViscosity.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Gather pass over the inactive particles j (rows) and their neighbours i within either
//! support, r < support max(h_i, h_j), as the force pass' pairs: a listed pair beyond both (in
//! the list's skin) wakes nothing, so the result does not depend on the list's form. An active i is
//! one whose new step began now (step_begin == ti_now). A woken j ends its step at the end of the
//! shortest waking neighbour's step, and its opening half kick is corrected to that length.
template <int Dim, class Mem>
struct WakeUpPass {
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Ints = Kokkos::View<int*, Mem>;
    using Singles = Kokkos::View<float*, Mem>;

    double factor;                       //!< f_w of eq. 2.21
    double step_ratio;                   //!< largest allowed step ratio between neighbours
    double beta;                         //!< signal-velocity factor (eq. 2.13)
    double tick;                         //!< seconds per integer time unit
    double support;                      //!< the kernel's support per unit h
    bool correct_kicks;                  //!< redo the woken particle's opening half kick
    int ti_now;                          //!< current integer time
    Vectors v;                           //!< velocities (locals and ghosts)
    Scalars h;                           //!< smoothing lengths (locals and ghosts)
    Singles c;                           //!< sound speeds (locals and ghosts)
    Singles signal;                      //!< the inactive particle's own signal velocity (locals)
    Ints step_begin;                     //!< locals and ghosts
    Ints step_end;                       //!< locals and ghosts; written for woken rows
    Vectors acceleration, kick_velocity; //!< locals
    Scalars rate, kick_thermal;          //!< locals
    Kokkos::View<int, Mem> woken;        //!< count of woken particles (one atomic per row)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.neighbours(v, Fields::Velocity);
        f.neighbours(h, Fields::SmoothingLength);
        f.neighbours(c, Fields::SoundSpeed);
        f.neighbours(step_begin, Fields::StepBegin);
        f.neighbours(step_end, Fields::StepEnd);
        f.own(signal, Fields::SignalVelocity);
        f.own(acceleration, Fields::Acceleration);
        f.own(kick_velocity, Fields::KickVelocity);
        f.own(rate, Fields::ThermalRate);
        f.own(kick_thermal, Fields::KickThermal);
    }

    //! Shortest waking step found so far (0: none).
    struct Accumulator {
        int wake_step;     //!< new step length of j, or 0
        double vj[Dim];    //!< v_j
        double c_j, sig_j; //!< j's sound and signal speeds
        double h_j;        //!< j's smoothing length
        int own_step;      //!< j's current step length
    };

    //! Loads j's state.
    KOKKOS_INLINE_FUNCTION void begin(int j, Accumulator& a) const {
        a.wake_step = 0;
        for (int d = 0; d < Dim; ++d)
            a.vj[d] = v(j, d);
        a.c_j = c(j);
        a.sig_j = signal(j);
        a.h_j = h(j);
        a.own_step = step_end(j) - step_begin(j);
    }

    //! Checks one neighbour i.
    KOKKOS_INLINE_FUNCTION void interact(int j, int i, const PairGeometry<Dim>& pair,
                                         Accumulator& a) const {
        (void)j;
        // r2, not r: most neighbours are inactive, and a test of r lets GCC take the square
        // root ahead of the step test on every pair (under -fno-trapping-math).
        if (step_begin(i) != ti_now || !(pair.r2 > 0.0))
            return;
        const double H = support * (h(i) > a.h_j ? h(i) : a.h_j);
        if (!(pair.r2 < H * H))
            return;
        const int step_i = step_end(i) - step_begin(i);
        double w = 0.0;
        for (int d = 0; d < Dim; ++d)
            w += (v(i, d) - a.vj[d]) * pair.dx[d];
        w = -w / pair.r; // pair.dx = x_j - x_i here; w = v_ij . r_hat_ij
        const double v_sig = signalVelocity(c(i), a.c_j, w, beta);
        const bool wake = v_sig > factor * a.sig_j || a.own_step > step_ratio * step_i;
        if (wake && (a.wake_step == 0 || step_i < a.wake_step))
            a.wake_step = step_i;
    }

    //! Shortens j's step and corrects its opening kick.
    KOKKOS_INLINE_FUNCTION void finish(int j, const Accumulator& a) const {
        if (a.wake_step == 0)
            return;
        const int old_end = step_end(j);
        const int new_end = ti_now + a.wake_step < old_end ? ti_now + a.wake_step : old_end;
        if (new_end == old_end)
            return;
        // The opening half kick assumed the old step: replace a dt_old / 2 by a dt_new / 2.
        // (Not where that kick's partners already received their reactions for dt_old: MFM.)
        if (correct_kicks) {
            const double correction = 0.5 * (new_end - old_end) * tick;
            for (int d = 0; d < Dim; ++d)
                kick_velocity(j, d) += acceleration(j, d) * correction;
            kick_thermal(j) += rate(j) * correction;
        }
        step_end(j) = new_end;
        Kokkos::atomic_increment(&woken());
    }
};

} // namespace billow::kernels
