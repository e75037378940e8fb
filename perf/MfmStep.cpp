//! \brief MFM cost on the thesis' KHI lattice geometry (perf/LatticeBench.hpp), as for SPH
//! (perf/SphStep.cpp): cubic spline at 32 neighbours and Wendland C6 at 295 (the thesis' MFM
//! runs), HLLC and the Springel limiter. Benchmarks: the volume pass (h iteration converged),
//! the gradient, limiter and flux passes (the flux pass timed with every pair owned, i.e. all
//! faces evaluated once from each side, as the owned fluxes plus the reactions of a step do),
//! and a full global step; pairs per second, particle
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

template <class Scheme>
void volumePass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.scheme->density(*s.driver, s.all, TimeLine{}, 0);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void gradientPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.scheme->gradients(*s.driver, s.all);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void limiterPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.scheme->limitGradients(*s.driver, s.all);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void fluxPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.scheme->fluxes(*s.driver, s.all, TimeLine{});
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void fullStep(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.integrator->step();
    bench::reportCounters(state, s, 0.0);
}

void cubic(benchmark::internal::Benchmark* b) {
    b->Arg(32)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
}

void wendland(benchmark::internal::Benchmark* b) {
    b->Arg(295)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
}

BENCHMARK_TEMPLATE(volumePass, Cubic)->Apply(cubic);
BENCHMARK_TEMPLATE(gradientPass, Cubic)->Apply(cubic);
BENCHMARK_TEMPLATE(limiterPass, Cubic)->Apply(cubic);
BENCHMARK_TEMPLATE(fluxPass, Cubic)->Apply(cubic);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(cubic);
BENCHMARK_TEMPLATE(volumePass, Wendland)->Apply(wendland);
BENCHMARK_TEMPLATE(gradientPass, Wendland)->Apply(wendland);
BENCHMARK_TEMPLATE(limiterPass, Wendland)->Apply(wendland);
BENCHMARK_TEMPLATE(fluxPass, Wendland)->Apply(wendland);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(wendland);

} // namespace

int main(int argc, char** argv) {
    return billow::bench::runBenchmarks<Cubic, Wendland>(argc, argv);
}
