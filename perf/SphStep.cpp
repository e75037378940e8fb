//! \brief SPH cost on the thesis' KHI lattice geometry: a jittered periodic lattice with the
//! Beck et al. box's 8 particle layers in z and x, y cut to reach ~10^5 particles (112 x 112 x 8;
//! at 295 neighbours the support then still fits the 8-layer height). Wendland C6 at 64, 150 and
//! 295 neighbours: the density pass (h iteration converged), the force pass, and a full global
//! step (every particle updated), with pairs per second, particle updates per second and bytes
//! per particle. Run with OMP_NUM_THREADS=1 and 2 (perf/run does): the ratio is the OpenMP
//! speed-up. Timings only: nothing here asserts a speed.
#include "hydro/sph/SphScheme.hpp"
#include "integrate/KickDriftKick.hpp"
#include "smoothing/KernelList.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

namespace {

using namespace billow;
using Kernel = kernels::SmoothingKernel<kernels::WendlandC6Def, 3>;
using Scheme = SphScheme<Kernel, true>;

struct Scene {
    io::RunConfig config;
    std::unique_ptr<Scheme> scheme;
    std::unique_ptr<HydroDriver<3>> driver;
    std::unique_ptr<KickDriftKick<Scheme>> integrator;
    IndexView<> all;

    explicit Scene(double n_ngb) {
        const int nx = 112, ny = 112, nz = 8;
        io::ParticleData ics;
        ics.dimension = 3;
        ics.box = {double(nx), double(ny), double(nz)};
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> jitter(-0.1, 0.1);
        for (int k = 0; k < nx * ny * nz; ++k) {
            const int c[3] = {k % nx, (k / nx) % ny, k / (nx * ny)};
            for (int d = 0; d < 3; ++d)
                ics.coordinates.push_back(c[d] + 0.5 + jitter(rng));
            // The shear of the KHI scenes: +-0.1 of the sound speed in two layers.
            ics.velocities.insert(ics.velocities.end(), {c[1] < ny / 2 ? -0.1 : 0.1, 0.0, 0.0});
            ics.masses.push_back(1.0);
            ics.internal_energy.push_back(1.0);
            ics.ids.push_back(k + 1);
        }
        config.scene.gamma = 5.0 / 3.0;
        config.hydro.neighbours = n_ngb;
        config.time.step_mode = "global";
        scheme = std::make_unique<Scheme>(config);
        Box<3> box;
        for (int d = 0; d < 3; ++d)
            box.length[d] = ics.box[d];
        const double h = Kernel::hForNeighbours(n_ngb, 1.0);
        driver = std::make_unique<HydroDriver<3>>(
            box, particlesFromHost<3>(ics, scheme->fields(), h), 0.1, Scheme::criterion);
        integrator = std::make_unique<KickDriftKick<Scheme>>(*scheme, *driver, config.time);
        integrator->beginSegment(0.0, 1e3);
        all = integrator->everyone();
    }

    Index n() const { return driver->particles().nLocal(); }
    double pairs() const { return static_cast<double>(driver->neighbors().pairs()); }
    // Particle fields (locals and ghosts) and the neighbour list, per local particle.
    double bytesPerParticle() const {
        double bytes = 0.0;
        auto& p = driver->particles();
        p.forEachView([&](const auto& view, FieldMask) {
            bytes += view.span() * sizeof(typename std::decay_t<decltype(view)>::value_type);
        });
        bytes += driver->neighbors().neighbors.span() * sizeof(Index);
        bytes += driver->neighbors().offsets.span() * sizeof(std::size_t);
        return bytes / n();
    }
};

std::unique_ptr<Scene> cached;
double cached_ngb = 0.0;

Scene& scene(double n_ngb) {
    if (!cached || cached_ngb != n_ngb) {
        cached.reset();
        cached = std::make_unique<Scene>(n_ngb);
        cached_ngb = n_ngb;
    }
    return *cached;
}

void counters(benchmark::State& state, Scene& s, double pairs) {
    state.counters["updates_per_s"] =
        benchmark::Counter(s.n(), benchmark::Counter::kIsIterationInvariantRate);
    if (pairs > 0.0)
        state.counters["pairs_per_s"] =
            benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["list_neighbours"] = s.pairs() / s.n();
    state.counters["bytes_per_particle"] = s.bytesPerParticle();
    state.counters["threads"] = ExecSpace().concurrency();
}

void densityPass(benchmark::State& state) {
    auto& s = scene(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.scheme->density(*s.driver, s.all, TimeLine{}, 0);
    counters(state, s, s.pairs());
}

void forcePass(benchmark::State& state) {
    auto& s = scene(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.scheme->force(*s.driver, s.all, TimeLine{});
    counters(state, s, s.pairs());
}

void fullStep(benchmark::State& state) {
    auto& s = scene(static_cast<double>(state.range(0)));
    for (auto _ : state)
        s.integrator->step();
    counters(state, s, 0.0);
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
    Kokkos::ScopeGuard kokkos(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    cached.reset();
    return 0;
}
