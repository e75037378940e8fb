//! \brief The integer time line of hierarchical power-of-two time steps (as Gadget's): a
//! segment of simulated time between synchronisation points (outputs) is split into 2^30 ticks,
//! and every particle's step is a power-of-two number of ticks starting at a multiple of itself.
#pragma once

#include <Kokkos_Core.hpp>

namespace billow {

//! One synchronised segment [begin, begin + length] of the time line.
struct TimeLine {
    //! Ticks per segment: 2^30 leaves 30 levels of step halving below the longest step.
    static constexpr int kTicks = 1 << 30;

    double begin = 0.0;  //!< simulated time at tick 0
    double length = 0.0; //!< simulated time of kTicks ticks

    //! Seconds per tick.
    double tick() const { return length / kTicks; }
    //! Simulated time at tick `ti`.
    double time(int ti) const { return begin + ti * tick(); }
};

//! The longest power-of-two step (in ticks) not longer than `dt` seconds nor `max_ticks`, that
//! starts at `ti_now` on its own grid (ti_now a multiple of it) and ends inside the segment.
//! Returns 0 when even one tick is longer than `dt`.
KOKKOS_INLINE_FUNCTION int stepTicks(double dt, double tick, int ti_now, int max_ticks) {
    const double wanted = dt / tick;
    int L = max_ticks;
    while (L > 0 && (L > wanted || ti_now % L != 0 || ti_now + L > TimeLine::kTicks))
        L >>= 1;
    return L;
}

} // namespace billow
