//! \brief The steps both schemes share, compiled once per dimension.
#include "hydro/SharedSteps.hpp"

#include "sph/WakeUp.hpp"

namespace billow {

template <int Dim>
FieldMask wakeUpFields() {
    return neighbourFields<kernels::WakeUpPass<Dim, MemSpace>>();
}

template <int Dim>
int wakeUpInactive(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line,
                   int ti_now, double factor, double step_ratio, double beta, double support,
                   bool correct_kicks, const std::string& label) {
    Kokkos::View<int, MemSpace> woken("billow::WakeUp::woken");
    kernels::WakeUpPass<Dim, MemSpace> pass;
    pass.factor = factor;
    pass.step_ratio = step_ratio;
    pass.beta = beta;
    pass.correct_kicks = correct_kicks;
    pass.tick = line.tick();
    pass.support = support;
    pass.ti_now = ti_now;
    driver.bind(pass);
    pass.woken = woken;
    driver.pass(label, pass, rows);
    int count = 0;
    Kokkos::deep_copy(count, woken);
    return count;
}

template <int Dim>
void predictDensityAndH(HydroDriver<Dim>& driver, const IndexView<>& all, double dt) {
    auto& p = driver.particles();
    const auto rho = p.single(Field::Density);
    const auto div = p.single(Field::VelocityDivergence);
    const auto h = p.h;
    driver.forEach(
        "billow::Prediction::densityAndH", all, KOKKOS_LAMBDA(const Index i) {
            const double x = div(i) * dt;
            rho(i) *= math::exp(-x);
            h(i) *= math::exp(x / Dim);
        });
}

#define BILLOW_SHARED_STEPS(Dim)                                                                   \
    template int wakeUpInactive(HydroDriver<Dim>&, const IndexView<>&, const TimeLine&, int,       \
                                double, double, double, double, bool, const std::string&);         \
    template void predictDensityAndH(HydroDriver<Dim>&, const IndexView<>&, double);               \
    template FieldMask wakeUpFields<Dim>();
BILLOW_SHARED_STEPS(1)
BILLOW_SHARED_STEPS(2)
BILLOW_SHARED_STEPS(3)
#undef BILLOW_SHARED_STEPS

} // namespace billow
