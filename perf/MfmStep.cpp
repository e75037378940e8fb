//! \brief MFM cost on the thesis' KHI lattice geometry (perf/LatticeBench.hpp), as for SPH
//! (perf/SphStep.cpp): cubic spline at 32 neighbours and Wendland C6 at 295 (the thesis' MFM
//! runs), HLLC and the Springel limiter. Benchmarks at ~10^5 particles: the volume pass (h
//! iteration converged), the gradient, limiter and flux passes (the flux pass timed with every
//! pair owned, i.e. all faces evaluated once from each side, as the owned fluxes plus the
//! reactions of a step do), the flux pass with the physical viscosity too (cubic spline 32); a
//! full global step at ~10^5 and ~10^6; pairs per second, particle
//! updates per second and bytes per particle. Timings only: nothing here asserts a speed.
#include "LatticeBench.hpp"
#include "hydro/mfm/MfmScheme.hpp"
#include "smoothing/KernelList.hpp"

namespace {

using namespace billow;
using Cubic =
    MfmScheme<kernels::SmoothingKernel<kernels::CubicSplineDef, 3>, kernels::riemann::HllcSolver>;
using Wendland =
    MfmScheme<kernels::SmoothingKernel<kernels::WendlandC6Def, 3>, kernels::riemann::HllcSolver>;
//! With the physical viscosity: its terms in each face's flux.
using CubicViscous = MfmScheme<kernels::SmoothingKernel<kernels::CubicSplineDef, 3>,
                               kernels::riemann::HllcSolver, true>;

} // namespace

//! A constant shear and bulk viscosity.
template <>
struct billow::bench::SceneDeck<CubicViscous> : billow::bench::ConstantViscosityDeck {};

namespace {

template <class Scheme>
void volumePass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.steps->density(*s.driver, s.all, TimeLine{}, 0);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void gradientPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.scheme().gradients(*s.driver, s.all);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void limiterPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.scheme().limitGradients(*s.driver, s.all);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void fluxPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.scheme().fluxes(*s.driver, s.all, TimeLine{});
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void fullStep(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.integrator->step();
    bench::reportCounters(state, s, 0.0);
}

BENCHMARK_TEMPLATE(volumePass, Cubic)->Apply(bench::passes<32>);
BENCHMARK_TEMPLATE(gradientPass, Cubic)->Apply(bench::passes<32>);
BENCHMARK_TEMPLATE(limiterPass, Cubic)->Apply(bench::passes<32>);
BENCHMARK_TEMPLATE(fluxPass, Cubic)->Apply(bench::passes<32>);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(bench::steps<bench::kSide1e5, 32>);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(bench::steps<bench::kSide1e6, 32>);
BENCHMARK_TEMPLATE(volumePass, Wendland)->Apply(bench::passes<295>);
BENCHMARK_TEMPLATE(gradientPass, Wendland)->Apply(bench::passes<295>);
BENCHMARK_TEMPLATE(limiterPass, Wendland)->Apply(bench::passes<295>);
BENCHMARK_TEMPLATE(fluxPass, Wendland)->Apply(bench::passes<295>);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(bench::steps<bench::kSide1e5, 295>);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(bench::steps<bench::kSide1e6, 295>);
// The physical viscosity's cost: against fluxPass<Cubic>.
BENCHMARK_TEMPLATE(fluxPass, CubicViscous)->Apply(bench::passes<32>);

} // namespace

int main(int argc, char** argv) {
    return billow::bench::runBenchmarks<Cubic, Wendland, CubicViscous>(argc, argv);
}
