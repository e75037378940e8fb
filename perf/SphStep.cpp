//! \brief SPH cost on the thesis' KHI lattice geometry (perf/LatticeBench.hpp): Wendland C6 at
//! 64, 150 and 295 neighbours, the density pass (h iteration converged), the force pass, and a
//! full global step (every particle updated), with pairs per second, particle updates per second
//! and bytes per particle. Run with OMP_NUM_THREADS=1 and 2 (perf/run does): the ratio is the
//! OpenMP speed-up. Timings only: nothing here asserts a speed.
#include "LatticeBench.hpp"
#include "hydro/sph/SphScheme.hpp"
#include "smoothing/KernelList.hpp"

namespace {

using namespace billow;
using Kernel = kernels::SmoothingKernel<kernels::WendlandC6Def, 3>;
using Scheme = SphScheme<Kernel, true>;

bench::LatticeScene<Scheme>& scene(const benchmark::State& state) {
    return bench::latticeScene<Scheme>(static_cast<double>(state.range(0)));
}

void densityPass(benchmark::State& state) {
    auto& s = scene(state);
    for (auto _ : state)
        s.scheme->density(*s.driver, s.all, TimeLine{}, 0);
    bench::reportCounters(state, s, s.pairs());
}

void forcePass(benchmark::State& state) {
    auto& s = scene(state);
    for (auto _ : state)
        s.scheme->force(*s.driver, s.all, TimeLine{});
    bench::reportCounters(state, s, s.pairs());
}

void fullStep(benchmark::State& state) {
    auto& s = scene(state);
    for (auto _ : state)
        s.integrator->step();
    bench::reportCounters(state, s, 0.0);
}

void neighbours(benchmark::internal::Benchmark* b) {
    for (int ngb : {64, 150, 295})
        b->Arg(ngb);
    b->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
}

BENCHMARK(densityPass)->Apply(neighbours);
BENCHMARK(forcePass)->Apply(neighbours);
BENCHMARK(fullStep)->Apply(neighbours);

} // namespace

int main(int argc, char** argv) {
    return billow::bench::runBenchmarks<Scheme>(argc, argv);
}
