//! \brief Steps both schemes take the same way: the wake-up pass over the inactive particles
//! (thesis eq. 2.21) and the prediction of rho and h of drifted particles from div v.
#pragma once

#include "hydro/HydroDriver.hpp"
#include "integrate/TimeLine.hpp"
#include "sph/WakeUp.hpp"

#include <string>

namespace billow {

//! Fields the wake-up pass reads from neighbours.
constexpr FieldMask kWakeUpGhosts = FieldBit::Velocity | FieldBit::SmoothingLength |
                                    Field::SoundSpeed | Field::StepBegin | Field::StepEnd;

//! Wakes the inactive particles `rows` next to active ones with much faster signals or much
//! shorter steps (eq. 2.21; `beta` is the scheme's signal-velocity factor); returns how many.
//! With `correct_kicks` a woken particle's opening half kick is redone for its shorter step.
//! `support`: the kernel's support per unit h, which bounds the pairs that count.
template <int Dim>
int wakeUpInactive(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line,
                   int ti_now, double factor, double step_ratio, double beta, double support,
                   bool correct_kicks, const std::string& label) {
    auto& p = driver.particles();
    Kokkos::View<int, MemSpace> woken("billow::WakeUp::woken");
    kernels::WakeUpPass<Dim, MemSpace> pass;
    pass.factor = factor;
    pass.step_ratio = step_ratio;
    pass.beta = beta;
    pass.correct_kicks = correct_kicks;
    pass.tick = line.tick();
    pass.support = support;
    pass.ti_now = ti_now;
    pass.v = p.v;
    pass.h = p.h;
    pass.c = p.single(Field::SoundSpeed);
    pass.signal = p.single(Field::SignalVelocity);
    pass.step_begin = p.integer(Field::StepBegin);
    pass.step_end = p.integer(Field::StepEnd);
    pass.acceleration = p.vector(Field::Acceleration);
    pass.kick_velocity = p.vector(Field::KickVelocity);
    pass.rate = p.scalar(Field::ThermalRate);
    pass.kick_thermal = p.scalar(Field::KickThermal);
    pass.woken = woken;
    driver.pass(label.c_str(), kWakeUpGhosts, pass, rows);
    int count = 0;
    Kokkos::deep_copy(count, woken);
    return count;
}

//! Predicts rho and h of the locals `all` over dt from div v, as Gadget does:
//! rho ~ exp(-div v dt), h ~ rho^(-1/d).
template <int Dim>
void predictDensityAndH(HydroDriver<Dim>& driver, const IndexView<>& all, double dt) {
    auto& p = driver.particles();
    const auto rho = p.single(Field::Density);
    const auto div = p.single(Field::VelocityDivergence);
    const auto h = p.h;
    forEachIndex(
        "billow::Prediction::densityAndH", all, KOKKOS_LAMBDA(const Index i) {
            const double x = div(i) * dt;
            rho(i) *= math::exp(-x);
            h(i) *= math::exp(x / Dim);
        });
}

} // namespace billow
