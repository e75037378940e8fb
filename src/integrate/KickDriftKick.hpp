//! \brief Kick-drift-kick leapfrog on hierarchical power-of-two (block) time steps, with
//! inactive particles drifted and predicted, the wake-up limiter (thesis section 2.3.5) and a
//! global-step mode. The scheme (SchemeSteps) supplies density, force, prediction and wake-up;
//! this class decides who is active, drifts and kicks. Compiled once per dimension.
#pragma once

#include "core/TimeLine.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/SchemeSteps.hpp"
#include "integrate/TimeOptions.hpp"

namespace billow {

//! Counters of the last step, for the progress line and the closing report.
struct StepReport {
    long long active = 0;        //!< particles updated on this rank
    long long active_global = 0; //!< particles updated on all ranks
    long long woken = 0;         //!< particles woken by the limiter, all ranks
};

//! What a restart file keeps of the time loop (the particles keep their own step bins).
struct TimeLoopState {
    double segment_begin = 0.0;  //!< simulated time at tick 0 of the current segment
    double segment_length = 0.0; //!< simulated time of the segment's 2^30 ticks
    int ti_now = 0;              //!< current tick
    int max_ticks = 0;           //!< longest step in ticks
    long steps = 0;              //!< steps taken
};

//! The time loop's state and step for a scheme on `driver`'s particles.
template <int Dim>
class KickDriftKick {
public:
    //! Binds the scheme and the particles; `time` holds the step options.
    KickDriftKick(SchemeSteps<Dim>& scheme, HydroDriver<Dim>& driver, const TimeOptions& time)
        : _scheme(scheme), _driver(driver), _time(time), _reactions(scheme.exchangesReactions()) {}

    //! Starts a segment [t, t_next]: computes forces for everyone if this is the first one.
    void beginSegment(double t, double t_next);
    //! Advances to the next time at which some particle's step ends; returns whether the
    //! segment's end was reached (all particles synchronised there).
    bool step();

    //! Current simulated time.
    double time() const { return _line.time(_ti_now); }
    //! Steps taken so far.
    long steps() const { return _steps; }
    //! Counters of the last step.
    const StepReport& report() const { return _report; }
    //! The state a restart file keeps.
    TimeLoopState state() const { return {_line.begin, _line.length, _ti_now, _max_ticks, _steps}; }
    //! Continues from a restart file's state: the particles' fields (forces, step bins) come
    //! with them, so the first segment's set-up is not repeated.
    void restore(const TimeLoopState& s);

    // The phases below are public only because CUDA's extended lambdas may not live in
    // private member functions.

    //! Indices of all locals.
    IndexView<> everyone() const;
    //! The longest step: max_dt (else the whole segment), rounded down to a power of two.
    int maxTicks() const;
    //! x += v_kick dt for everyone; v and the thermal variable are predicted with the last
    //! derivatives, then the scheme predicts its own fields (rho, h, P ...).
    void drift(double dt);
    //! End of step for `rows`: v = v_kick + a dt / 2 with the new derivatives.
    void closeKicks(const IndexView<>& rows);
    //! New power-of-two steps for `rows` from their step limits (all the shortest one with
    //! global steps): step_end = ti_now + L; the kicks follow in openKicks.
    void chooseSteps(const IndexView<>& rows);
    //! Start of step for `rows` (steps chosen by chooseSteps): v_kick = v + a dt / 2.
    void openKicks(const IndexView<>& rows);
    //! Throws BadStateError naming the first bad particle of `rows`, on every rank if any
    //! rank has one (so that all go on to write the failure snapshot together).
    void check(const IndexView<>& rows) const;
    //! Throws BadStateError for a step shorter than one tick.
    // Not [[noreturn]]: nvcc cannot name extended lambdas inside noreturn member functions.
    void collapse(const IndexView<>& rows) const;

private:
    SchemeSteps<Dim>& _scheme;
    HydroDriver<Dim>& _driver;
    TimeOptions _time;
    bool _reactions; // the scheme answers each flux evaluation with reactions (MFM)
    TimeLine _line;
    int _ti_now = 0;
    int _max_ticks = TimeLine::kTicks;
    long _steps = 0;
    bool _started = false;
    StepReport _report;
};

} // namespace billow
