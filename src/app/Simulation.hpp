//! \brief Simulation<Scheme>: the time loop, outputs and logging of one compiled configuration.
//!
//! Included only by the generated instantiation files (one per scheme, kernel and dimension),
//! so each combination compiles in its own translation unit.
#pragma once

#include "analysis/KhiAnalysis.hpp"
#include "app/BuildInfo.hpp"
#include "app/Registry.hpp"
#include "app/SimulationBase.hpp"
#include "core/ProcessMemory.hpp"
#include "core/Reduce.hpp"
#include "hydro/HydroDriver.hpp"
#include "integrate/KickDriftKick.hpp"
#include "io/AtomicFile.hpp"
#include "io/Deck.hpp"
#include "io/Params.hpp"
#include "io/Progress.hpp"
#include "io/Snapshot.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

namespace billow {

//! One run of scheme `Scheme` (which fixes kernel and dimension).
template <class Scheme>
class Simulation final : public SimulationBase {
public:
    static constexpr int Dim = Scheme::dim; //!< spatial dimension

    //! Builds the particle state from validated host data.
    Simulation(const io::RunConfig& config, const io::Deck& deck, const io::ParticleData& ics)
        : _config(config), _deck(deck), _scheme(config),
          _driver(makeBox(config, ics), makeParticles(config, _scheme.fields(), ics),
                  config.hydro.search_skin, Scheme::criterion),
          _integrator(_scheme, _driver, config.time) {
        checkSearchWidth();
        if (config.analysis.khi)
            _khi.emplace(config.analysis, config.scene.gamma);
    }

    std::string describe() const override {
        std::ostringstream s;
        s << Scheme::name << " scheme, " << Scheme::KernelType::Definition::name << " kernel, "
          << Dim << "D, " << _driver.particles().nLocal() << " particles";
        return s.str();
    }

    int run() override;

private:
    static Box<Dim> makeBox(const io::RunConfig& config, const io::ParticleData& ics) {
        Box<Dim> box;
        for (int d = 0; d < Dim; ++d)
            box.length[d] = ics.box[d];
        box.periodic = config.scene.periodic;
        return box;
    }

    static ParticleSet<Dim> makeParticles(const io::RunConfig& config, FieldMask fields,
                                          const io::ParticleData& ics) {
        double volume = 1.0;
        for (int d = 0; d < Dim; ++d)
            volume *= ics.box[d];
        const double h =
            Scheme::KernelType::hForNeighbours(config.hydro.neighbours, ics.size() / volume);
        ParticleSet<Dim> p = particlesFromHost<Dim>(ics, fields, h);
        return p;
    }

    // The periodic halo only holds images within one box length: fail before any output when
    // the initial support (from hydro.neighbours or the ICs' SmoothingLength) is wider.
    void checkSearchWidth() const {
        if (!_config.scene.periodic)
            return;
        const double width = _driver.searchWidth();
        for (int d = 0; d < Dim; ++d)
            if (width > _driver.box().length[d]) {
                std::ostringstream msg;
                msg << _deck.name()
                    << ": the neighbour search radius 2h(1 + hydro.search_skin) = " << width
                    << " exceeds the periodic box length " << _driver.box().length[d]
                    << " along dimension " << d << " (scene.box); use fewer hydro.neighbours, "
                    << "a larger box or smaller SmoothingLength in the ICs";
                throw InputError(msg.str());
            }
    }

    void writeSnapshot(double t, const std::string& name = "");
    void recordDiagnostics(double t, long step, double dt);
    void writeDiagnostics() const;

    io::RunConfig _config;
    io::Deck _deck;
    Scheme _scheme;
    HydroDriver<Dim> _driver;
    KickDriftKick<Scheme> _integrator;
    int _snapshot_index = 0;
    std::string _diagnostics;
    std::optional<analysis::KhiAnalysis> _khi; // analysis.khi: the diagnostics per snapshot
};

namespace Impl {

//! Mass-weighted mean and range of the SPH density against the box mean M/V.
template <int Dim>
std::string densitySummary(const HydroDriver<Dim>& driver) {
    const auto& p = driver.particles();
    if (!p.has(Field::Density))
        return "";
    const auto rho = p.scalar(Field::Density);
    const auto m = p.m;
    const auto sums = deterministicSum<1>(
        "billow::Simulation::densityCheck", p.nLocal(),
        KOKKOS_LAMBDA(const Index i, double* s) { s[0] += m(i); });
    double lo = 0.0, hi = 0.0;
    Kokkos::parallel_reduce(
        "billow::Simulation::densityRange", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()),
        KOKKOS_LAMBDA(const Index i, double& a, double& b) {
            a = rho(i) < a ? rho(i) : a;
            b = rho(i) > b ? rho(i) : b;
        },
        Kokkos::Min<double>(lo), Kokkos::Max<double>(hi));
    const double mean = sums[0] / driver.box().volume();
    std::ostringstream s;
    s << "density check: box mean M/V = " << mean << ", SPH density min " << lo << " max " << hi
      << " (max relative deviation " << std::max(hi - mean, mean - lo) / mean << ")";
    return s.str();
}

} // namespace Impl

template <class Scheme>
void Simulation<Scheme>::writeSnapshot(double t, const std::string& name) {
    ScopedRegion region("billow::Simulation::snapshot");
    io::SnapshotMeta meta;
    meta.deck_yaml = _deck.resolvedText();
    for (const auto& section : _deck.resolved())
        for (const auto& entry : section.second) {
            std::ostringstream value;
            value << entry.second;
            meta.params.emplace_back(
                section.first.as<std::string>() + "." + entry.first.as<std::string>(), value.str());
        }
    meta.code = buildInfo();
    const auto path = std::filesystem::path(_config.output.directory) /
                      (name.empty() ? io::snapshotName(_snapshot_index++) : name);
    const io::ParticleData host = _driver.toHost(t);
    io::writeSnapshot(path.string(), host, meta);
    // The KHI diagnostics of every regular snapshot (not of a failure's last state).
    if (_khi && name.empty()) {
        _khi->add(host, path.string());
        _khi->write(_config.output.directory);
    }
}

template <class Scheme>
void Simulation<Scheme>::recordDiagnostics(double t, long step, double dt) {
    const Totals tot = _driver.totals();
    char row[512];
    std::snprintf(row, sizeof(row), "%.17g,%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  t, step, dt, tot.kinetic, tot.internal, tot.kinetic + tot.internal,
                  tot.momentum[0], tot.momentum[1], tot.momentum[2], tot.mass);
    _diagnostics += row;
}

template <class Scheme>
void Simulation<Scheme>::writeDiagnostics() const {
    const auto path = std::filesystem::path(_config.output.directory) / "diagnostics.csv";
    io::writeTextAtomically(path.string(), "time,step,dt,kinetic,internal,total,momentum_x,"
                                           "momentum_y,momentum_z,mass\n" +
                                               _diagnostics);
}

template <class Scheme>
int Simulation<Scheme>::run() {
    namespace fs = std::filesystem;
    const auto& tp = _config.time;
    const auto& op = _config.output;
    fs::create_directories(op.directory);
    io::writeTextAtomically((fs::path(op.directory) / "run.yaml").string(), _deck.resolvedText());
    std::printf("billow: %s\n%s", describe().c_str(), _deck.resolvedSummary().c_str());

    double t = tp.begin;
    long step = 0;
    double last_dt = 0.0;
    // The step loop's own cost, without start-up and outputs: the rate perf/swift compares.
    double step_seconds = 0.0;
    double updates = 0.0;
    io::Progress progress(op.progress, tp.begin, tp.end);
    const double eps = 1e-12 * std::max(1.0, std::abs(tp.end));
    // Segments end at outputs; all particles are synchronised there.
    auto segmentEnd = [&](double from) {
        return op.snapshot_every > 0.0 ? std::min(from + op.snapshot_every, tp.end) : tp.end;
    };
    try {
        _integrator.beginSegment(t, std::max(segmentEnd(t), t + eps));
        recordDiagnostics(t, step, 0.0);
        writeSnapshot(t);
        writeDiagnostics();
        while (t < tp.end - eps && (tp.max_steps == 0 || step < tp.max_steps)) {
            Kokkos::Timer timer;
            const bool synchronised = _integrator.step();
            ExecSpace().fence();
            step_seconds += timer.seconds();
            updates += _integrator.report().active;
            last_dt = _integrator.time() - t;
            t = _integrator.time();
            ++step;
            if (step % op.diagnostics_every == 0)
                recordDiagnostics(t, step, last_dt);
            progress.update(step, t, last_dt, _integrator.report().active);
            if (synchronised && t < tp.end - eps) {
                writeSnapshot(t);
                writeDiagnostics();
                _integrator.beginSegment(t, segmentEnd(t));
            }
        }
    } catch (const BadStateError&) {
        progress.finish();
        writeSnapshot(t, "snapshot_failure.hdf5");
        writeDiagnostics();
        throw;
    }
    progress.finish();
    if (step % op.diagnostics_every != 0)
        recordDiagnostics(t, step, last_dt);
    if (step > 0)
        writeSnapshot(t);
    writeDiagnostics();
    const std::string check = Impl::densitySummary(_driver);
    if (!check.empty())
        std::printf("billow: %s\n", check.c_str());
    std::printf("billow: %ld steps to t = %g; %d snapshots, diagnostics.csv and run.yaml in %s\n",
                step, t, _snapshot_index, fs::absolute(op.directory).string().c_str());
    const double n = static_cast<double>(_driver.particles().nLocal());
    std::printf("billow: timing: %.6g s in %ld steps, %.6g particle updates, %.6g updates/s on "
                "%d threads; memory: %.0f bytes/particle resident in particle fields and lists, "
                "peak RSS %.0f bytes/particle\n",
                step_seconds, step, updates, step_seconds > 0.0 ? updates / step_seconds : 0.0,
                ExecSpace().concurrency(), _driver.residentBytes() / n, peakResidentBytes() / n);
    return 0;
}

//! Creates a Simulation<Scheme>; instantiated once per combination in generated files.
template <class Scheme>
std::unique_ptr<SimulationBase> makeSimulationOf(const io::RunConfig& config, const io::Deck& deck,
                                                 const io::ParticleData& ics) {
    return std::make_unique<Simulation<Scheme>>(config, deck, ics);
}

} // namespace billow
