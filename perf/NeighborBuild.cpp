//! \brief Neighbour-build rate: cell sort + compressed-row list on a jittered periodic 3D
//! lattice, Serial against OpenMP in the same process, at 10^5 and 10^6 particles.
//!
//! Reports particles per second and pairs per second; run with --benchmark_format=csv for CSV.
//! Timings only: nothing here asserts a speed.
#include "comm/Halo.hpp"
#include "neighbors/NeighborList.hpp"
#include "neighbors/PeriodicLayout.hpp"
#include "smoothing/KernelList.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace billow;

// Jittered lattice (uniform +-0.3 spacing) of side^3 particles with h for `n_ngb` neighbours
// in a periodic box, and the grid wrapping over it.
struct Scene {
    ParticleSet<3> particles{0};
    ScalarView<> radius;
    CellGrid<3> grid;
    Index n_local = 0;

    Scene(int side, double n_ngb) {
        const Index n = side * side * side;
        particles = ParticleSet<3>(n);
        auto x = Kokkos::create_mirror_view(particles.x);
        auto h = Kokkos::create_mirror_view(particles.h);
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> jitter(-0.3, 0.3);
        const double h0 =
            kernels::SmoothingKernel<kernels::WendlandC6Def, 3>::hForNeighbours(n_ngb, 1.0);
        for (Index i = 0; i < n; ++i) {
            const int c[3] = {i % side, (i / side) % side, i / (side * side)};
            for (int d = 0; d < 3; ++d)
                x(i, d) = c[d] + 0.5 + jitter(rng);
            h(i) = h0;
        }
        Kokkos::deep_copy(particles.x, x);
        Kokkos::deep_copy(particles.h, h);
        const Box<3> box{{{double(side), double(side), double(side)}}, true};
        const double width = 2.0 * h0;
        // As the driver does (in a box this long: nearest images along every dimension, so the
        // plan has no ghosts and the grid wraps over the box).
        const PeriodicLayout<3> layout = periodicLayout(box, width);
        const auto plan = buildHaloPlan(particles, box, width, layout.wrap);
        updateGhosts(particles, box, plan, FieldBit::Position | FieldBit::SmoothingLength);
        radius = ScalarView<>("radius", particles.nTotal());
        Kokkos::deep_copy(radius, width);
        grid =
            CellGrid<3>::make(layout.lo, layout.hi, width, 4L * particles.nTotal(), 2, layout.wrap);
        n_local = n;
    }
};

// Views must die before Kokkos::finalize, so main() resets this before the guard ends.
std::unique_ptr<Scene> cached;

Scene& scene(int side, double n_ngb) {
    static int cached_side = 0;
    static double cached_ngb = 0;
    if (!cached || cached_side != side || cached_ngb != n_ngb) {
        cached.reset();
        cached = std::make_unique<Scene>(side, n_ngb);
        cached_side = side;
        cached_ngb = n_ngb;
    }
    return *cached;
}

template <class Space>
void neighborBuild(benchmark::State& state) {
    auto& s = scene(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)));
    std::size_t pairs = 0;
    for (auto _ : state) {
        auto list =
            buildNeighborList<3, Space>(s.particles.x, s.radius, s.n_local, s.particles.nTotal(),
                                        s.grid, NeighborCriterion::Gather);
        pairs = list.pairs();
        benchmark::DoNotOptimize(list.neighbors.data()); // the default form: indices
    }
    state.counters["particles_per_s"] = benchmark::Counter(
        static_cast<double>(s.n_local), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pairs_per_s"] = benchmark::Counter(
        static_cast<double>(pairs), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["neighbours"] = static_cast<double>(pairs) / s.n_local;
    state.counters["threads"] = Space().concurrency();
}

template <class Space>
void cellSortOnly(benchmark::State& state) {
    auto& s = scene(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)));
    for (auto _ : state) {
        auto r = cellSort<3, Space>(s.particles.x, s.particles.nTotal(), s.grid);
        benchmark::DoNotOptimize(r.sorted.data());
    }
    state.counters["particles_per_s"] = benchmark::Counter(
        static_cast<double>(s.particles.nTotal()), benchmark::Counter::kIsIterationInvariantRate);
}

// Arguments: lattice side (46^3 ~ 10^5, 100^3 = 10^6) and neighbour number.
void sizes(benchmark::internal::Benchmark* b) {
    for (int side : {46, 100})
        for (int ngb : {64, 295})
            b->Args({side, ngb});
    b->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
}

// The default space always; Serial beside it when both share host memory (OpenMP builds),
// so the ratio OpenMP / Serial comes from one run.
BENCHMARK_TEMPLATE(neighborBuild, ExecSpace)->Apply(sizes);
BENCHMARK_TEMPLATE(cellSortOnly, ExecSpace)->Apply(sizes);
#if defined(KOKKOS_ENABLE_SERIAL) && defined(KOKKOS_ENABLE_OPENMP)
BENCHMARK_TEMPLATE(neighborBuild, Kokkos::Serial)->Apply(sizes);
BENCHMARK_TEMPLATE(cellSortOnly, Kokkos::Serial)->Apply(sizes);
#endif

} // namespace

int main(int argc, char** argv) {
    Kokkos::ScopeGuard kokkos(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    cached.reset();
    return 0;
}
