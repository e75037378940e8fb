//! \brief Steps both schemes take the same way: the wake-up pass over the inactive particles
//! (thesis eq. 2.21) and the prediction of rho and h of drifted particles from div v.
#pragma once

#include "core/TimeLine.hpp"
#include "hydro/HydroDriver.hpp"

#include <string>

namespace billow {

//! Fields the wake-up pass reads from neighbours.
template <int Dim>
FieldMask wakeUpFields();

//! Wakes the inactive particles `rows` next to active ones with much faster signals or much
//! shorter steps (eq. 2.21; `beta` is the scheme's signal-velocity factor); returns how many.
//! With `correct_kicks` a woken particle's opening half kick is redone for its shorter step.
//! `support`: the kernel's support per unit h, which bounds the pairs that count.
template <int Dim>
int wakeUpInactive(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line,
                   int ti_now, double factor, double step_ratio, double beta, double support,
                   bool correct_kicks, const std::string& label);

//! Predicts rho and h of the locals `all` over dt from div v, as Gadget does:
//! rho ~ exp(-div v dt), h ~ rho^(-1/d).
template <int Dim>
void predictDensityAndH(HydroDriver<Dim>& driver, const IndexView<>& all, double dt);

} // namespace billow
