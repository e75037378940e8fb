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
        s.steps->density(*s.driver, s.all, TimeLine{}, 0);
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void forcePass(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.steps->force(*s.driver, s.all, TimeLine{});
    bench::reportCounters(state, s, s.pairs());
}

template <class Scheme>
void fullStep(benchmark::State& state) {
    auto& s = bench::latticeScene<Scheme>(state);
    for (auto _ : state)
        s.integrator->step();
    bench::reportCounters(state, s, 0.0);
}

BENCHMARK_TEMPLATE(densityPass, Wendland)->Apply(bench::passes<64, 150, 295>);
BENCHMARK_TEMPLATE(forcePass, Wendland)->Apply(bench::passes<64, 150, 295>);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(bench::steps<bench::kSide1e5, 64, 150, 295>);
BENCHMARK_TEMPLATE(fullStep, Wendland)->Apply(bench::steps<bench::kSide1e6, 64, 150, 295>);
BENCHMARK_TEMPLATE(densityPass, Cubic)->Apply(bench::passes<32, 64>);
BENCHMARK_TEMPLATE(forcePass, Cubic)->Apply(bench::passes<32, 64>);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(bench::steps<bench::kSide1e5, 32, 64>);
BENCHMARK_TEMPLATE(fullStep, Cubic)->Apply(bench::steps<bench::kSide1e6, 32, 64>);
// The physical viscosity's cost: against forcePass<Wendland> at the same neighbour number.
BENCHMARK_TEMPLATE(forcePass, WendlandViscous)->Apply(bench::passes<64, 150, 295>);

} // namespace

int main(int argc, char** argv) {
    return billow::bench::runBenchmarks<Wendland, Cubic, WendlandViscous>(argc, argv);
}
