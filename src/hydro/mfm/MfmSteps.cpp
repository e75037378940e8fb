//! \brief MFM's kernel-independent steps.
#include "hydro/mfm/MfmSteps.hpp"

namespace billow {

template <int Dim>
void mfmTotalEnergy(HydroDriver<Dim>& driver, const IndexView<>& rows) {
    auto& p = driver.particles();
    const auto e = p.scalar(Field::TotalEnergy);
    const auto u = p.scalar(Field::InternalEnergy);
    const auto v = p.v;
    driver.forEach(
        "billow::Mfm::totalEnergy", rows, KOKKOS_LAMBDA(const Index i) {
            double v2 = 0.0;
            for (int d = 0; d < Dim; ++d)
                v2 += v(i, d) * v(i, d);
            e(i) = u(i) + 0.5 * v2;
        });
}

template <int Dim>
void mfmThermodynamics(HydroDriver<Dim>& driver, const IndexView<>& rows,
                       const kernels::MfmParams& params) {
    auto& p = driver.particles();
    const auto rho = p.single(Field::Density);
    const auto P = p.single(Field::Pressure);
    const auto c = p.single(Field::SoundSpeed);
    const auto u = p.scalar(Field::InternalEnergy);
    const auto e = p.scalar(Field::TotalEnergy);
    const auto v = p.v;
    const auto eos = params.eos;
    const double floor = params.energy_floor;
    driver.forEach(
        "billow::Mfm::thermodynamics", rows, KOKKOS_LAMBDA(const Index i) {
            double v2 = 0.0;
            for (int d = 0; d < Dim; ++d)
                v2 += v(i, d) * v(i, d);
            const double u_min = floor * e(i);
            const double u_i = e(i) - 0.5 * v2;
            u(i) = u_i > u_min ? u_i : u_min;
            P(i) = eos.pressureFromEnergy(rho(i), u(i));
            c(i) = eos.soundSpeed(rho(i), P(i));
        });
    ExecSpace().fence();
}

template <int Dim>
void addImpulses(HydroDriver<Dim>& driver, Field momentum, Field energy, int skip_begin) {
    auto& p = driver.particles();
    const auto m = p.m;
    const auto v = p.v;
    const auto v_kick = p.vector(Field::KickVelocity);
    const auto e = p.scalar(Field::TotalEnergy);
    const auto e_kick = p.scalar(Field::KickThermal);
    const auto step_begin = p.integer(Field::StepBegin);
    const auto dp = p.vector(momentum);
    const auto dE = p.scalar(energy);
    driver.forEachLocal(
        "billow::Mfm::addImpulses", KOKKOS_LAMBDA(const Index q) {
            const bool mid_step = step_begin(q) != skip_begin;
            for (int d = 0; d < Dim; ++d) {
                const double dv = dp(q, d) / m(q);
                v_kick(q, d) += dv;
                if (mid_step)
                    v(q, d) += dv;
            }
            e_kick(q) += dE(q) / m(q);
            if (mid_step)
                e(q) += dE(q) / m(q);
        });
    ExecSpace().fence();
}

#define BILLOW_MFM_STEPS(Dim)                                                                      \
    template void mfmTotalEnergy(HydroDriver<Dim>&, const IndexView<>&);                           \
    template void mfmThermodynamics(HydroDriver<Dim>&, const IndexView<>&,                         \
                                    const kernels::MfmParams&);                                    \
    template void addImpulses(HydroDriver<Dim>&, Field, Field, int);
BILLOW_MFM_STEPS(1)
BILLOW_MFM_STEPS(2)
BILLOW_MFM_STEPS(3)
#undef BILLOW_MFM_STEPS

} // namespace billow
