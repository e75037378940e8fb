//! \brief The reaction pass of MFM's conservative block steps: each pair's flux acts over the
//! half steps of the particle that owns it (the one evaluated now with the shorter step,
//! kernels/mfm/Flux.hpp ownsPair); its partner receives exactly the opposite impulse, here
//! where its own kicks do not already give it, whether or not it is active. This is GIZMO's rule
//! (fluxes between particles on different steps are exchanged over the shorter step) in gather
//! form: no scatter, no atomics, and with global steps the same arithmetic as a symmetric pass.
#pragma once

#include "mfm/Flux.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Gather pass over every local q and the neighbours p evaluated now that own the pair (p, q):
//! the impulses -F_pq w for the owner's closing half step (if `closing`) and for its new
//! opening half step (if `opening`), kept apart because they land at different kicks. If q
//! was evaluated too, its own kicks carry the pair over its own half steps, and w is the
//! difference (zero with global steps). Must run on the state the flux pass saw.
template <class Kernel, class Riemann, class Mem, bool Viscosity = false, bool Pairwise = false>
struct MfmReactionPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Ints = Kokkos::View<int*, Mem>;

    MfmFace<Kernel, Riemann, Mem, Viscosity, Pairwise> face; //!< the flux pass' pair arithmetic
    double tick;                                             //!< seconds per integer time unit
    int ti_now;                                              //!< current integer time
    int evaluation;                    //!< index of the flux evaluation being answered
    bool closing, opening;             //!< which of the owner's half steps to answer
    Ints evaluated_at, evaluated_step; //!< from the flux pass, locals and ghosts
    Ints step_end;                     //!< owners' new step ends (opening), locals and ghosts
    Vectors closing_p, opening_p;      //!< output: momentum impulses on q (locals)
    Scalars closing_E, opening_E;      //!< output: energy impulses on q (locals)

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        face.bind(f);
        f.neighbours(evaluated_at, Fields::EvaluatedAt);
        f.neighbours(evaluated_step, Fields::EvaluatedStep);
        f.neighbours(step_end, Fields::StepEnd);
        f.own(closing_p, Fields::ClosingImpulse);
        f.own(opening_p, Fields::OpeningImpulse);
        f.own(closing_E, Fields::ClosingEnergy);
        f.own(opening_E, Fields::OpeningEnergy);
    }

    //! Impulse sums, held in registers.
    struct Accumulator {
        double dp_close[Dim], dp_open[Dim]; //!< momentum
        double dE_close, dE_open;           //!< energy
        bool q_evaluated;                   //!< q was evaluated now
        int q_step;                         //!< q's step at the evaluation
        int q_new_step;                     //!< q's new step (if evaluated and opening)
    };

    //! Loads q's evaluation state.
    KOKKOS_INLINE_FUNCTION void begin(int q, Accumulator& a) const {
        for (int d = 0; d < Dim; ++d) {
            a.dp_close[d] = 0.0;
            a.dp_open[d] = 0.0;
        }
        a.dE_close = 0.0;
        a.dE_open = 0.0;
        a.q_evaluated = evaluated_at(q) == evaluation;
        a.q_step = evaluated_step(q);
        a.q_new_step = step_end(q) - ti_now;
    }

    //! The owner's arithmetic: its rate on p for the geometry p sees (dx_p = -dx_q). A function
    //! of its own, which GCC 12 keeps out of line (its heuristic; nothing forces it): inlined,
    //! the face made the loop over the pairs whose early return is taken (all of them with
    //! equal steps) twice as slow.
    KOKKOS_INLINE_FUNCTION bool ownerRate(int p, int q, const PairGeometry<Dim>& pair,
                                          double (&dp)[Dim], double& dE) const {
        PairGeometry<Dim> from_p = pair;
        for (int d = 0; d < Dim; ++d)
            from_p.dx[d] = -pair.dx[d];
        return face.onFirst(face.particle(p), face.particle(q), from_p,
                            Kernel::inverseSupport(face.h(p)), dp, dE);
    }

    //! Adds the reaction of owner p.
    KOKKOS_INLINE_FUNCTION void interact(int q, int p, const PairGeometry<Dim>& pair,
                                         Accumulator& a) const {
        if (!(pair.r > 0.0) || evaluated_at(p) != evaluation)
            return;
        if (!ownsPair(evaluated_step(p), a.q_evaluated, a.q_step, face.id(p), face.id(q)))
            return;
        // The owner's half steps, less q's own where q's kicks already carry the pair.
        const double w_close =
            closing ? 0.5 * (evaluated_step(p) - (a.q_evaluated ? a.q_step : 0)) * tick : 0.0;
        const double w_open =
            opening ? 0.5 * ((step_end(p) - ti_now) - (a.q_evaluated ? a.q_new_step : 0)) * tick
                    : 0.0;
        if (w_close == 0.0 && w_open == 0.0) // equal steps (always with global steps)
            return;
        double dp[Dim], dE = 0.0;
        if (!ownerRate(p, q, pair, dp, dE))
            return;
        for (int d = 0; d < Dim; ++d) {
            a.dp_close[d] -= dp[d] * w_close;
            a.dp_open[d] -= dp[d] * w_open;
        }
        a.dE_close -= dE * w_close;
        a.dE_open -= dE * w_open;
    }

    //! Stores q's impulses.
    KOKKOS_INLINE_FUNCTION void finish(int q, const Accumulator& a) const {
        for (int d = 0; d < Dim; ++d) {
            closing_p(q, d) = a.dp_close[d];
            opening_p(q, d) = a.dp_open[d];
        }
        closing_E(q) = a.dE_close;
        opening_E(q) = a.dE_open;
    }
};

} // namespace billow::kernels
