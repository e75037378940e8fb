//! \brief SPH cost on the thesis' KHI lattice geometry (perf/LatticeBench.hpp): Wendland C6 at
//! 64, 150 and 295 neighbours and the cubic spline at 32 and 64 (issue 7's configurations), the
//! density pass (h iteration converged) and the force pass at ~10^5 particles, and a full global
//! step (every particle updated) at ~10^5 and ~10^6, with pairs per second, particle updates per
//! second and bytes per particle; the force pass with the physical viscosity (its velocity
//! gradients first) at ~10^5. Run with OMP_NUM_THREADS=1 and 2 (perf/run does): the ratio is
//! the OpenMP speed-up. Timings only: nothing here asserts a speed.
#include "LatticeBench.hpp"
#include "hydro/sph/SphScheme.hpp"
#include "smoothing/KernelList.hpp"

namespace {

using namespace billow;
using Wendland = SphScheme<kernels::SmoothingKernel<kernels::WendlandC6Def, 3>, true>;
using Cubic = SphScheme<kernels::SmoothingKernel<kernels::CubicSplineDef, 3>, true>;
//! With the physical viscosity: its velocity-gradient pass, and its terms in the force pass.
using WendlandViscous = SphScheme<kernels::SmoothingKernel<kernels::WendlandC6Def, 3>, true, true>;

} // namespace

//! A constant shear and bulk viscosity.
template <>
struct billow::bench::SceneDeck<WendlandViscous> : billow::bench::ConstantViscosityDeck {};

namespace {

template <class Scheme>
void densityPass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.scheme->density(*s.driver, s.all, TimeLine{}, 0);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void forcePass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.scheme->force(*s.driver, s.all, TimeLine{});
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void fullStep(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.integrator->step();
    bench::reportCounters(state, s, 0.0);
}

void wendlandPasses(benchmark::internal::Benchmark* b) {
    bench::passArguments(b, {64, 150, 295});
}
void wendlandSteps(benchmark::internal::Benchmark* b) {
    bench::stepArguments(b, {64, 150, 295}, bench::kSide1e5);
}
void wendlandSteps1e6(benchmark::internal::Benchmark* b) {
    bench::stepArguments(b, {64, 150, 295}, bench::kSide1e6);
}
void cubicPasses(benchmark::internal::Benchmark* b) {
    bench::passArguments(b, {32, 64});
}
void cubicSteps(benchmark::internal::Benchmark* b) {
    bench::stepArguments(b, {32, 64}, bench::kSide1e5);
}
void cubicSteps1e6(benchmark::internal::Benchmark* b) {
    bench::stepArguments(b, {32, 64}, bench::kSide1e6);
}

BENCHMARK_TEMPLATE(densityPass, Wendland)->Apply(wendlandPasses);
BENCHMARK_TEMPLATE(forcePass, Wendland)->Apply(wendlandPasses);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(wendlandSteps);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(wendlandSteps1e6);
BENCHMARK_TEMPLATE(densityPass, Cubic)->Apply(cubicPasses);
BENCHMARK_TEMPLATE(forcePass, Cubic)->Apply(cubicPasses);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(cubicSteps);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(cubicSteps1e6);
// The physical viscosity's cost: against forcePass<Wendland> at the same neighbour number.
BENCHMARK_TEMPLATE(forcePass, WendlandViscous)->Apply(wendlandPasses);

} // namespace

int main(int argc, char** argv) {
    return billow::bench::runBenchmarks<Wendland, Cubic, WendlandViscous>(argc, argv);
}
