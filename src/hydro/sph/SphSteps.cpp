//! \brief SPH's kernel-independent steps.
#include "hydro/sph/SphSteps.hpp"

namespace billow {

template <int Dim>
void sphThermodynamics(HydroDriver<Dim>& driver, const IndexView<>& rows,
                       const kernels::SphParams& params) {
    auto& p = driver.particles();
    const auto rho = p.single(Field::Density);
    const auto P = p.single(Field::Pressure);
    const auto c = p.single(Field::SoundSpeed);
    const auto u = p.scalar(Field::InternalEnergy);
    const bool entropy = params.entropy();
    const auto q = p.scalar(entropy ? Field::Entropy : Field::InternalEnergy);
    const auto eos = params.eos;
    driver.forEach(
        "billow::Sph::thermodynamics", rows, KOKKOS_LAMBDA(const Index i) {
            const double u_i = entropy ? eos.energyFromEntropy(rho(i), q(i)) : q(i);
            u(i) = u_i;
            P(i) = eos.pressureFromEnergy(rho(i), u_i);
            c(i) = eos.soundSpeed(rho(i), P(i));
        });
    ExecSpace().fence();
}

template <int Dim>
void sphEntropyFromEnergy(HydroDriver<Dim>& driver, const IndexView<>& rows,
                          const kernels::SphParams& params) {
    auto& p = driver.particles();
    const auto A = p.scalar(Field::Entropy);
    const auto u = p.scalar(Field::InternalEnergy);
    const auto rho = p.single(Field::Density);
    const auto eos = params.eos;
    driver.forEach(
        "billow::Sph::entropyFromEnergy", rows,
        KOKKOS_LAMBDA(const Index i) { A(i) = eos.entropyFromEnergy(rho(i), u(i)); });
}

template <int Dim>
void sphInitialSwitches(HydroDriver<Dim>& driver, const kernels::SphParams& params,
                        bool conduction) {
    auto& p = driver.particles();
    Kokkos::deep_copy(p.single(Field::ViscosityAlpha), params.artificial_viscosity.alpha);
    if (conduction)
        Kokkos::deep_copy(p.single(Field::ConductivityAlpha), params.conductivity.alpha);
}

#define BILLOW_SPH_STEPS(Dim)                                                                      \
    template void sphThermodynamics(HydroDriver<Dim>&, const IndexView<>&,                         \
                                    const kernels::SphParams&);                                    \
    template void sphEntropyFromEnergy(HydroDriver<Dim>&, const IndexView<>&,                      \
                                       const kernels::SphParams&);                                 \
    template void sphInitialSwitches(HydroDriver<Dim>&, const kernels::SphParams&, bool);
BILLOW_SPH_STEPS(1)
BILLOW_SPH_STEPS(2)
BILLOW_SPH_STEPS(3)
#undef BILLOW_SPH_STEPS

} // namespace billow
