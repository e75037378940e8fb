//! \brief The benchmark scene shared by the scheme benchmarks: the thesis' KHI lattice geometry,
//! a jittered periodic lattice with the Beck et al. box's 8 particle layers in z and x, y cut to
//! reach ~10^5 particles (112 x 112 x 8; at 295 neighbours the support then still fits the
//! 8-layer height) or ~10^6 (354 x 354 x 8), with the KHI's shear of +-0.1 of the sound speed in
//! two layers. One scene per neighbour number and size is cached between benchmarks; counters
//! report pairs and particle updates per second and resident bytes per particle.
#pragma once

#include "app/RunOptions.hpp"
#include "hydro/SchemeRegistry.hpp"
#include "integrate/KickDriftKick.hpp"
#include "io/HostTransfer.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <stdexcept>

namespace billow::bench {

constexpr int kSide1e5 = 112; //!< the lattice's x and y for ~10^5 particles (with 8 in z)
constexpr int kSide1e6 = 354; //!< for ~10^6

//! The deck keys scheme `Scheme` needs beyond the defaults and the neighbour number (e.g. its
//! physical viscosity); a benchmark file specialises it.
template <class Scheme>
struct SceneDeck {
    //! Sets the keys in `config`.
    static void apply(RunOptions& /*config*/) {}
};

//! The deck keys of a benchmark's viscous variant: a constant shear and bulk viscosity (the
//! passes are Braginskii's, whose coefficient is computed either way). A SceneDeck
//! specialisation derives from it.
struct ConstantViscosityDeck {
    //! Sets the keys in `config`.
    static void apply(RunOptions& config) {
        config.physical_viscosity.mode = kernels::PhysicalViscosityMode::Constant;
        config.physical_viscosity.shear_viscosity = 0.01;
        config.physical_viscosity.bulk_ratio = 1.0;
    }
};

//! The lattice, its driver and an integrator for scheme `Scheme`, with global steps. The
//! scheme is the build's compiled one (the registry's, as a run takes it), so a benchmark of a
//! step or of density and force instantiates nothing of the scheme; `scheme()` is a second
//! object of the type itself, for a benchmark of one of its passes alone.
template <class Scheme>
struct LatticeScene {
    using Kernel = typename Scheme::KernelType;
    RunOptions config;                            //!< options (defaults + n_ngb)
    std::unique_ptr<SchemeSteps<3>> steps;        //!< the compiled scheme
    std::unique_ptr<Scheme> bare;                 //!< the same scheme, for single passes
    std::unique_ptr<HydroDriver<3>> driver;       //!< particles and lists
    std::unique_ptr<KickDriftKick<3>> integrator; //!< time loop
    IndexView<> all;                              //!< every local

    //! Builds the side x side x 8 lattice and takes the first force evaluation.
    LatticeScene(double n_ngb, int side) {
        const int nx = side, ny = side, nz = 8;
        ParticleData ics;
        ics.dimension = 3;
        ics.box = {double(nx), double(ny), double(nz)};
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> jitter(-0.1, 0.1);
        for (int k = 0; k < nx * ny * nz; ++k) {
            const int c[3] = {k % nx, (k / nx) % ny, k / (nx * ny)};
            for (int d = 0; d < 3; ++d)
                ics.coordinates.push_back(c[d] + 0.5 + jitter(rng));
            ics.velocities.insert(ics.velocities.end(), {c[1] < ny / 2 ? -0.1 : 0.1, 0.0, 0.0});
            ics.masses.push_back(1.0);
            ics.internal_energy.push_back(1.0);
            ics.ids.push_back(k + 1);
        }
        config.scene.gamma = 5.0 / 3.0;
        config.hydro.neighbours = n_ngb;
        config.time.step_mode = StepMode::Global;
        SceneDeck<Scheme>::apply(config);
        const RegistryEntry* entry =
            findScheme(Scheme::variant, Kernel::Definition::name, Kernel::dim);
        if (!entry)
            throw std::runtime_error("billow: this build lacks the benchmark's scheme " +
                                     variantName(Scheme::variant));
        const SchemeParams params = schemeParamsOf(config);
        steps = std::get<std::unique_ptr<SchemeSteps<3>>>(entry->make(params));
        bare = std::make_unique<Scheme>(std::get<typename Scheme::Params>(params));
        Box<3> box;
        for (int d = 0; d < 3; ++d)
            box.length[d] = ics.box[d];
        const double h = Kernel::hForNeighbours(n_ngb, 1.0);
        driver = std::make_unique<HydroDriver<3>>(
            box, io::particlesFromHost<3>(ics, steps->fields(), steps->ghostFields(), h), 0.1,
            Scheme::criterion);
        integrator = std::make_unique<KickDriftKick<3>>(*steps, *driver, config.time);
        integrator->beginSegment(0.0, 1e3);
        all = integrator->everyone();
    }

    //! The scheme as its own type, on the same particles (its single passes).
    Scheme& scheme() { return *bare; }
    //! Local particles.
    Index n() const { return driver->particles().nLocal(); }
    //! Stored pairs of the neighbour list.
    double pairs() const { return static_cast<double>(driver->neighbors().pairs()); }
    //! Particle fields (locals and ghosts), the neighbour list and the search bookkeeping,
    //! per local particle (HydroDriver::residentBytes).
    double bytesPerParticle() const { return double(driver->residentBytes()) / n(); }
};

//! The cached scene of scheme `Scheme` (one at a time: the benchmarks run in order).
template <class Scheme>
struct SceneCache {
    static inline std::unique_ptr<LatticeScene<Scheme>> scene; //!< current scene
    static inline double n_ngb = 0.0;                          //!< its neighbour number
    static inline int side = 0;                                //!< its lattice's x and y
};

//! The scene for `n_ngb` neighbours on the side x side x 8 lattice, rebuilt only when either
//! changes.
template <class Scheme>
LatticeScene<Scheme>& latticeScene(double n_ngb, int side) {
    using Cache = SceneCache<Scheme>;
    if (!Cache::scene || Cache::n_ngb != n_ngb || Cache::side != side) {
        Cache::scene.reset();
        Cache::scene = std::make_unique<LatticeScene<Scheme>>(n_ngb, side);
        Cache::n_ngb = n_ngb;
        Cache::side = side;
    }
    return *Cache::scene;
}

//! The scene of a benchmark whose arguments are (neighbours, lattice side).
template <class Scheme>
LatticeScene<Scheme>& latticeScene(const benchmark::State& state) {
    return latticeScene<Scheme>(static_cast<double>(state.range(0)),
                                static_cast<int>(state.range(1)));
}

//! Arguments (neighbours, side) of a pass benchmark at neighbour numbers `Ngb`: ~10^5 particles.
template <int... Ngb>
void passes(benchmark::internal::Benchmark* b) {
    (b->Args({Ngb, kSide1e5}), ...);
    b->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
}

//! Arguments of a full-step benchmark on the Side x Side x 8 lattice. The same steps at every
//! thread count (8 at ~10^5 particles, 2 at ~10^6): a step that rebuilds the list costs more, so
//! iterations counted by time would compare different work.
template <int Side, int... Ngb>
void steps(benchmark::internal::Benchmark* b) {
    (b->Args({Ngb, Side}), ...);
    b->Iterations(Side == kSide1e5 ? 8 : 2)->Unit(benchmark::kMillisecond)->UseRealTime();
}

//! Rates and sizes of one benchmark; `pairs` = 0 leaves out the pair rate.
template <class Scheme>
void reportCounters(benchmark::State& state, LatticeScene<Scheme>& s, double pairs) {
    state.counters["updates_per_s"] =
        benchmark::Counter(s.n(), benchmark::Counter::kIsIterationInvariantRate);
    if (pairs > 0.0)
        state.counters["pairs_per_s"] =
            benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["list_neighbours"] = s.pairs() / s.n();
    state.counters["bytes_per_particle"] = s.bytesPerParticle();
    state.counters["threads"] = ExecSpace().concurrency();
}

//! Benchmark main for the schemes `Schemes`: the cached scene holds Views, so it is freed before
//! Kokkos finalizes.
template <class... Schemes>
int runBenchmarks(int argc, char** argv) {
    Kokkos::ScopeGuard kokkos(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    (SceneCache<Schemes>::scene.reset(), ...);
    return 0;
}

} // namespace billow::bench
