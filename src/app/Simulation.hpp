//! \brief Simulation<Scheme>: the time loop, outputs and logging of one compiled configuration.
//!
//! Included only by the generated instantiation files (one per scheme, kernel and dimension),
//! so each combination compiles in its own translation unit.
#pragma once

#include "analysis/KhiAnalysis.hpp"
#include "app/BuildInfo.hpp"
#include "app/Registry.hpp"
#include "app/SimulationBase.hpp"
#include "app/StopSignal.hpp"
#include "comm/GatherParticles.hpp"
#include "core/ProcessMemory.hpp"
#include "core/Reduce.hpp"
#include "hydro/HydroDriver.hpp"
#include "integrate/KickDriftKick.hpp"
#include "io/AtomicFile.hpp"
#include "io/Deck.hpp"
#include "io/InitialConditions.hpp"
#include "io/Params.hpp"
#include "io/Progress.hpp"
#include "io/Restart.hpp"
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
          _driver(makeBox(config, ics),
                  makeParticles(config, _scheme.fields(), Scheme::ghostFields(), ics),
                  config.hydro.search_skin, Scheme::criterion, Communicator::world(),
                  config.parallel.imbalance, neighborStorage(config.hydro.neighbour_list)),
          _integrator(_scheme, _driver, config.time) {
        checkSearchWidth();
        if (config.analysis.khi)
            _khi.emplace(config.analysis, config.scene.gamma);
    }

    std::string describe() const override {
        std::ostringstream s;
        s << Scheme::name << " scheme, " << Scheme::KernelType::Definition::name << " kernel, "
          << Dim << "D, " << _driver.nGlobal() << " particles";
        if (_driver.comm().size() > 1)
            s << " on " << _driver.comm().size() << " ranks";
        return s.str();
    }

    int run() override;
    void restore(const io::ParticleData& share, const io::RestartState& state,
                 const std::string& path) override;

private:
    static Box<Dim> makeBox(const io::RunConfig& config, const io::ParticleData& ics) {
        Box<Dim> box;
        for (int d = 0; d < Dim; ++d)
            box.length[d] = ics.box[d];
        box.periodic = config.scene.periodic;
        return box;
    }

    //! The list's form named by hydro.neighbour_list (validated by io::HydroParams).
    static NeighborStorage neighborStorage(const std::string& name) {
        if (name == "bits")
            return NeighborStorage::Bits;
        return name == "cells" ? NeighborStorage::Cells : NeighborStorage::Indices;
    }

    static ParticleSet<Dim> makeParticles(const io::RunConfig& config, FieldMask fields,
                                          FieldMask ghost_fields, const io::ParticleData& ics) {
        double volume = 1.0;
        for (int d = 0; d < Dim; ++d)
            volume *= ics.box[d];
        const double h =
            Scheme::KernelType::hForNeighbours(config.hydro.neighbours, ics.globalSize() / volume);
        // Each rank starts from its share; the first list build moves particles to their owners.
        return particlesFromHost<Dim>(ics, fields, ghost_fields, h);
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

    io::SnapshotMeta snapshotMeta() const;
    void writeSnapshot(double t, const std::string& name = "");
    void writeCheckpoint(double t, long step);
    // Whether any rank was asked to stop, or (rank 0's clock) a periodic checkpoint is due.
    bool anyRank(bool local) const { return _driver.comm().max(local ? 1.0 : 0.0) > 0.0; }
    void recordDiagnostics(double t, long step, double dt);
    void writeDiagnostics() const;

    io::RunConfig _config;
    io::Deck _deck;
    Scheme _scheme;
    HydroDriver<Dim> _driver;
    KickDriftKick<Scheme> _integrator;
    int _snapshot_index = 0;
    std::string _diagnostics;
    bool _resumed = false; // restored from a restart file: the first segment is under way
    long _resumed_step = 0;
    std::optional<analysis::KhiAnalysis> _khi; // analysis.khi: the diagnostics per snapshot
};

namespace Impl {

//! Mass-weighted mean and range of the SPH density against the box mean M/V.
template <int Dim>
std::string densitySummary(const HydroDriver<Dim>& driver) {
    const auto& p = driver.particles();
    if (!p.has(Field::Density))
        return "";
    const auto rho = p.single(Field::Density);
    const auto m = p.m;
    const auto mass = deterministicSum<1>(
        "billow::Simulation::densityCheck", p.nLocal(),
        KOKKOS_LAMBDA(const Index i, double* s) { s[0] += m(i); });
    const auto sums = driver.comm().sumInRankOrder(std::vector<double>{mass[0]});
    double lo = 0.0, hi = 0.0;
    Kokkos::parallel_reduce(
        "billow::Simulation::densityRange", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()),
        KOKKOS_LAMBDA(const Index i, double& a, double& b) {
            a = rho(i) < a ? rho(i) : a;
            b = rho(i) > b ? rho(i) : b;
        },
        Kokkos::Min<double>(lo), Kokkos::Max<double>(hi));
    lo = driver.comm().min(lo);
    hi = driver.comm().max(hi);
    const double mean = sums[0] / driver.box().volume();
    std::ostringstream s;
    s << "density check: box mean M/V = " << mean << ", SPH density min " << lo << " max " << hi
      << " (max relative deviation " << std::max(hi - mean, mean - lo) / mean << ")";
    return s.str();
}

} // namespace Impl

template <class Scheme>
io::SnapshotMeta Simulation<Scheme>::snapshotMeta() const {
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
    return meta;
}

template <class Scheme>
void Simulation<Scheme>::writeSnapshot(double t, const std::string& name) {
    ScopedRegion region("billow::Simulation::snapshot");
    const io::SnapshotMeta meta = snapshotMeta();
    const auto path = std::filesystem::path(_config.output.directory) /
                      (name.empty() ? io::snapshotName(_snapshot_index++) : name);
    // One collective write of each rank's block of the ID order.
    const io::ParticleData block = orderById(_driver.toHost(t), _driver.comm());
    io::writeSnapshot(path.string(), block, meta, _driver.comm());
    // The KHI diagnostics of every regular snapshot (not of a failure's last state) need all
    // particles, on rank 0.
    if (_khi && name.empty()) {
        // On one rank the block is the whole set in ID order already: no second copy.
        const bool one_rank = _driver.comm().size() == 1;
        const io::ParticleData gathered =
            one_rank ? io::ParticleData() : gatherParticles(block, _driver.comm());
        const io::ParticleData& all = one_rank ? block : gathered;
        if (_driver.comm().root()) {
            _khi->add(all, path.string());
            _khi->write(_config.output.directory);
        }
    }
}

// Doubles as text that reads back to the same bits.
inline std::string exactText(double value) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", value);
    return text;
}

template <class Scheme>
void Simulation<Scheme>::writeCheckpoint(double t, long step) {
    ScopedRegion region("billow::Simulation::checkpoint");
    io::SnapshotMeta meta = snapshotMeta();
    const TimeLoopState loop = _integrator.state();
    meta.restart = {{"FormatVersion", "1"},
                    {"Time", exactText(t)},
                    {"Step", std::to_string(step)},
                    {"SnapshotIndex", std::to_string(_snapshot_index)},
                    {"SegmentBegin", exactText(loop.segment_begin)},
                    {"SegmentLength", exactText(loop.segment_length)},
                    {"TickNow", std::to_string(loop.ti_now)},
                    {"MaxTicks", std::to_string(loop.max_ticks)},
                    {"LoopSteps", std::to_string(loop.steps)},
                    {"Ranks", std::to_string(_driver.comm().size())}};
    const auto counters = _scheme.restartState();
    for (std::size_t k = 0; k < counters.size(); ++k)
        meta.restart.emplace_back("SchemeCounter" + std::to_string(k), std::to_string(counters[k]));
    meta.restart_diagnostics = _diagnostics;
    io::writeSnapshot((std::filesystem::path(_config.output.directory) / "restart.hdf5").string(),
                      orderById(_driver.toHost(t, true), _driver.comm()), meta, _driver.comm());
}

template <class Scheme>
void Simulation<Scheme>::restore(const io::ParticleData& share, const io::RestartState& state,
                                 const std::string& path) {
    _driver.restore(share, path);
    TimeLoopState loop;
    loop.segment_begin = state.number(path, "SegmentBegin");
    loop.segment_length = state.number(path, "SegmentLength");
    loop.ti_now = static_cast<int>(state.number(path, "TickNow"));
    loop.max_ticks = static_cast<int>(state.number(path, "MaxTicks"));
    loop.steps = static_cast<long>(state.number(path, "LoopSteps"));
    _integrator.restore(loop);
    std::vector<long long> counters;
    for (std::size_t k = 0; k < _scheme.restartState().size(); ++k)
        counters.push_back(
            static_cast<long long>(state.number(path, "SchemeCounter" + std::to_string(k))));
    _scheme.restoreState(counters);
    _snapshot_index = static_cast<int>(state.number(path, "SnapshotIndex"));
    _resumed_step = static_cast<long>(state.number(path, "Step"));
    _diagnostics = state.diagnostics;
    _resumed = true;
    // The KHI diagnostics cover every snapshot: add the ones written before the checkpoint.
    if (_khi && _driver.comm().root())
        for (int k = 0; k < _snapshot_index; ++k) {
            const auto snapshot =
                std::filesystem::path(_config.output.directory) / io::snapshotName(k);
            // Rank 0 alone reads them: a bad file must not stop it while the others wait.
            try {
                _khi->add(io::readSnapshot(snapshot.string(), Dim,
                                           analysis::KhiAnalysis::snapshotDatasets()),
                          snapshot.string());
            } catch (const std::exception& e) {
                std::printf("billow: the KHI diagnostics skip %s: %s\n", snapshot.string().c_str(),
                            e.what());
            }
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
    if (!_driver.comm().root())
        return;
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
    const bool root = _driver.comm().root();
    const std::string description = describe();
    if (root) {
        fs::create_directories(op.directory);
        io::writeTextAtomically((fs::path(op.directory) / "run.yaml").string(),
                                _deck.resolvedText());
        std::printf("billow: %s\n%s", description.c_str(), _deck.resolvedSummary().c_str());
    }

    double t = _resumed ? _integrator.time() : tp.begin;
    long step = _resumed ? _resumed_step : 0;
    double last_dt = 0.0;
    // The step loop's own cost, without start-up and outputs: the rate perf/swift compares.
    double step_seconds = 0.0;
    double updates = 0.0;
    io::Progress progress(root ? op.progress : "never", tp.begin, tp.end);
    const double eps = 1e-12 * std::max(1.0, std::abs(tp.end));
    // Segments end at outputs; all particles are synchronised there.
    auto segmentEnd = [&](double from) {
        return op.snapshot_every > 0.0 ? std::min(from + op.snapshot_every, tp.end) : tp.end;
    };
    installStopHandlers();
    Kokkos::Timer since_checkpoint;
    int stopped_by = 0;
    try {
        if (!_resumed) {
            _integrator.beginSegment(t, std::max(segmentEnd(t), t + eps));
            recordDiagnostics(t, step, 0.0);
            writeSnapshot(t);
            writeDiagnostics();
        }
        while (t < tp.end - eps && (tp.max_steps == 0 || step < tp.max_steps)) {
            Kokkos::Timer timer;
            const bool synchronised = _integrator.step();
            ExecSpace().fence();
            step_seconds += timer.seconds();
            updates += _integrator.report().active_global;
            last_dt = _integrator.time() - t;
            t = _integrator.time();
            ++step;
            if (step % op.diagnostics_every == 0)
                recordDiagnostics(t, step, last_dt);
            progress.update(step, t, last_dt, _integrator.report().active_global);
            if (synchronised && t < tp.end - eps) {
                writeSnapshot(t);
                writeDiagnostics();
                _integrator.beginSegment(t, segmentEnd(t));
            }
            // A stop request or a due checkpoint on any rank: every rank writes together.
            if (anyRank(stopSignal() != 0)) {
                stopped_by = static_cast<int>(_driver.comm().max(stopSignal()));
                break;
            }
            if (op.checkpoint_every > 0.0 &&
                anyRank(root && since_checkpoint.seconds() >= op.checkpoint_every)) {
                writeCheckpoint(t, step);
                since_checkpoint.reset();
            }
        }
    } catch (const BadStateError&) {
        progress.finish();
        writeSnapshot(t, "snapshot_failure.hdf5");
        writeDiagnostics();
        throw;
    }
    progress.finish();
    // Stopped by a signal, or by time.max_steps with checkpoints on: continue with --restart.
    // Written before the closing row below, which a run that goes on would not have.
    const bool unfinished = t < tp.end - eps;
    if (unfinished && (stopped_by != 0 || op.checkpoint_every > 0.0))
        writeCheckpoint(t, step);
    if (step % op.diagnostics_every != 0)
        recordDiagnostics(t, step, last_dt);
    if (stopped_by != 0 && unfinished) {
        writeDiagnostics();
        if (root)
            std::printf("billow: stopped by signal %d at step %ld, t = %g; continue with "
                        "billow run --restart %s\n",
                        stopped_by, step, t,
                        (fs::path(op.directory) / "restart.hdf5").string().c_str());
        return 0;
    }
    if (step > 0)
        writeSnapshot(t);
    writeDiagnostics();
    const std::string check = Impl::densitySummary(_driver);
    const auto& comm = _driver.comm();
    const double n = static_cast<double>(_driver.nGlobal());
    // Memory summed over ranks, per particle of the whole run.
    const double resident = static_cast<double>(comm.sum(_driver.residentBytes()));
    const double peak = static_cast<double>(comm.sum(peakResidentBytes()));
    step_seconds = comm.max(step_seconds); // the slowest rank sets the pace
    const auto ghost_rows =
        static_cast<double>(comm.sum(static_cast<long long>(_driver.ghostRowsReceived())));
    const auto ghost_rows_full =
        static_cast<double>(comm.sum(static_cast<long long>(_driver.ghostRowsOfFullExchanges())));
    if (!root)
        return 0;
    if (!check.empty())
        std::printf("billow: %s\n", check.c_str());
    std::printf("billow: %ld steps to t = %g; %d snapshots, diagnostics.csv and run.yaml in %s\n",
                step, t, _snapshot_index, fs::absolute(op.directory).string().c_str());
    std::printf("billow: timing: %.6g s in %ld steps, %.6g particle updates, %.6g updates/s on "
                "%d ranks x %d threads; memory: %.0f bytes/particle resident in particle fields "
                "and lists, peak RSS %.0f bytes/particle\n",
                step_seconds, step, updates, step_seconds > 0.0 ? updates / step_seconds : 0.0,
                comm.size(), ExecSpace().concurrency(), resident / n, peak / n);
    if (comm.size() > 1)
        std::printf("billow: halo: %.6g ghost rows received (one per ghost and field), %.3g of "
                    "what exchanging every ghost at every pass would move\n",
                    ghost_rows, ghost_rows_full > 0.0 ? ghost_rows / ghost_rows_full : 0.0);
    return 0;
}

//! Creates a Simulation<Scheme>; instantiated once per combination in generated files.
template <class Scheme>
std::unique_ptr<SimulationBase> makeSimulationOf(const io::RunConfig& config, const io::Deck& deck,
                                                 const io::ParticleData& ics) {
    return std::make_unique<Simulation<Scheme>>(config, deck, ics);
}

} // namespace billow
