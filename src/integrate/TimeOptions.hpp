//! \brief The deck's `time` section: the span of a run and how its steps are chosen.
#pragma once

#include "TimeStepLimit.hpp"

namespace billow {

//! Individual (block) or common time steps (time.step_mode).
enum class StepMode {
    Block, //!< individual power-of-two steps (thesis section 2.3.5)
    Global //!< every particle takes the shortest step
};

//! `time:` integration span and step control.
struct TimeOptions {
    double begin = 0.0;                   //!< start time (default: the IC file's Time, else 0)
    bool begin_given = false;             //!< whether the deck set time.begin
    double end = 0.0;                     //!< end time
    int max_steps = 0;                    //!< stop after this many steps (0: no limit)
    StepMode step_mode = StepMode::Block; //!< block | global
    double max_dt = 0.0;                  //!< longest step (0: the output interval)
    bool wake_up = true;                  //!< wake-up limiter (thesis eq. 2.21)
    double wake_up_factor = 3.0;          //!< f_w of eq. 2.21
    kernels::StepCriteria steps;          //!< courant, acceleration_eta, neighbour_step_ratio
};

} // namespace billow
