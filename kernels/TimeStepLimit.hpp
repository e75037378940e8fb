//! \brief A particle's time-step limit, shared by the schemes: its Courant limit, the
//! acceleration criterion dt = sqrt(2 eta H / |a|) (Gadget's, with H = 2h the support radius),
//! and at most `neighbour_step_ratio` times the shortest current step among its neighbours
//! (Saitoh & Makino 2009), so that no neighbour steps much more often than it.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! The step criteria of the deck's `time` section that the schemes' passes apply per particle.
struct StepCriteria {
    double courant = 0.15;             //!< C of the Courant limit (thesis eq. 2.20)
    double acceleration_eta = 0.025;   //!< eta of dt = sqrt(2 eta H / |a|)
    double neighbour_step_ratio = 4.0; //!< largest allowed dt_j / dt_i between neighbours
};

//! The smallest of the three limits; a2 = |a|^2, min_step the shortest neighbour step in ticks
//! (0: none known), tick the seconds per tick.
BILLOW_FUNCTION double stepLimit(double dt_courant, double a2, double eta, double H, int min_step,
                                 double neighbour_step_ratio, double tick) {
    double dt = dt_courant;
    if (a2 > 0.0) {
        const double dt_a = math::sqrt(2.0 * eta * H / math::sqrt(a2));
        dt = dt_a < dt ? dt_a : dt;
    }
    if (min_step > 0) {
        const double dt_n = neighbour_step_ratio * min_step * tick;
        dt = dt_n < dt ? dt_n : dt;
    }
    return dt;
}

} // namespace billow::kernels
