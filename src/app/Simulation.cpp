//! \brief The run loop: segments between outputs, snapshots, restart files, diagnostics and the
//! closing report.
#include "app/Simulation.hpp"

#include "app/BuildInfo.hpp"
#include "app/StopSignal.hpp"
#include "comm/GatherParticles.hpp"
#include "core/BadStateError.hpp"
#include "core/ProcessMemory.hpp"
#include "io/AtomicFile.hpp"
#include "io/InitialConditions.hpp"
#include "io/Progress.hpp"
#include "io/Restart.hpp"
#include "io/Snapshot.hpp"

#include <Kokkos_Core.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace billow {

namespace {

// The resolved deck, every value as text, and the build: what each snapshot records.
io::SnapshotMeta snapshotMeta(const io::Deck& deck) {
    io::SnapshotMeta meta;
    meta.deck_yaml = deck.resolvedText();
    for (const auto& section : deck.resolved())
        for (const auto& entry : section.second) {
            std::ostringstream value;
            value << entry.second;
            meta.params.emplace_back(
                section.first.as<std::string>() + "." + entry.first.as<std::string>(), value.str());
        }
    meta.code = buildInfo();
    return meta;
}

// Doubles as text that reads back to the same bits.
std::string exactText(double value) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", value);
    return text;
}

} // namespace

Simulation::Simulation(const RunOptions& options, const io::Deck& deck,
                       std::unique_ptr<Stepper> stepper)
    : _options(options), _deck(deck), _stepper(std::move(stepper)) {
    if (options.analysis.khi)
        _khi.emplace(options.analysis, options.scene.gamma);
}

void Simulation::writeSnapshot(double t, const std::string& name) {
    ScopedRegion region("billow::Simulation::snapshot");
    const io::SnapshotMeta meta = snapshotMeta(_deck);
    const auto& comm = _stepper->comm();
    const auto path = std::filesystem::path(_options.output.directory) /
                      (name.empty() ? io::snapshotName(_snapshot_index++) : name);
    // One collective write of each rank's block of the ID order.
    const ParticleData block = orderById(_stepper->toHost(t, false), comm);
    io::writeSnapshot(path.string(), block, meta, comm);
    // The KHI diagnostics of every regular snapshot (not of a failure's last state) need all
    // particles, on rank 0.
    if (_khi && name.empty()) {
        // On one rank the block is the whole set in ID order already: no second copy.
        const bool one_rank = comm.size() == 1;
        const ParticleData gathered = one_rank ? ParticleData() : gatherParticles(block, comm);
        const ParticleData& all = one_rank ? block : gathered;
        if (comm.root()) {
            _khi->add(all, path.string());
            _khi->write(_options.output.directory);
        }
    }
}

void Simulation::writeCheckpoint(double t, long step) {
    ScopedRegion region("billow::Simulation::checkpoint");
    io::SnapshotMeta meta = snapshotMeta(_deck);
    const TimeLoopState loop = _stepper->loopState();
    meta.restart = {{"FormatVersion", "1"},
                    {"Time", exactText(t)},
                    {"Step", std::to_string(step)},
                    {"SnapshotIndex", std::to_string(_snapshot_index)},
                    {"SegmentBegin", exactText(loop.segment_begin)},
                    {"SegmentLength", exactText(loop.segment_length)},
                    {"TickNow", std::to_string(loop.ti_now)},
                    {"MaxTicks", std::to_string(loop.max_ticks)},
                    {"LoopSteps", std::to_string(loop.steps)},
                    {"Ranks", std::to_string(_stepper->comm().size())}};
    const auto counters = _stepper->schemeCounters();
    for (std::size_t k = 0; k < counters.size(); ++k)
        meta.restart.emplace_back("SchemeCounter" + std::to_string(k), std::to_string(counters[k]));
    meta.restart_diagnostics = _diagnostics;
    io::writeSnapshot((std::filesystem::path(_options.output.directory) / "restart.hdf5").string(),
                      orderById(_stepper->toHost(t, true), _stepper->comm()), meta,
                      _stepper->comm());
}

void Simulation::restore(const ParticleData& share, const io::RestartState& state,
                         const std::string& path) {
    TimeLoopState loop;
    loop.segment_begin = state.number(path, "SegmentBegin");
    loop.segment_length = state.number(path, "SegmentLength");
    loop.ti_now = static_cast<int>(state.number(path, "TickNow"));
    loop.max_ticks = static_cast<int>(state.number(path, "MaxTicks"));
    loop.steps = static_cast<long>(state.number(path, "LoopSteps"));
    std::vector<long long> counters;
    for (std::size_t k = 0; k < _stepper->schemeCounters().size(); ++k)
        counters.push_back(
            static_cast<long long>(state.number(path, "SchemeCounter" + std::to_string(k))));
    _stepper->restore(share, loop, counters, path);
    _snapshot_index = static_cast<int>(state.number(path, "SnapshotIndex"));
    _resumed_step = static_cast<long>(state.number(path, "Step"));
    _diagnostics = state.diagnostics;
    _resumed = true;
    // The KHI diagnostics cover every snapshot: add the ones written before the checkpoint.
    if (_khi && _stepper->comm().root())
        for (int k = 0; k < _snapshot_index; ++k) {
            const auto snapshot =
                std::filesystem::path(_options.output.directory) / io::snapshotName(k);
            // Rank 0 alone reads them: a bad file must not stop it while the others wait.
            try {
                _khi->add(io::readSnapshot(snapshot.string(), _options.scene.dimension,
                                           analysis::KhiAnalysis::snapshotDatasets()),
                          snapshot.string());
            } catch (const std::exception& e) {
                std::printf("billow: the KHI diagnostics skip %s: %s\n", snapshot.string().c_str(),
                            e.what());
            }
        }
}

void Simulation::recordDiagnostics(double t, long step, double dt) {
    const analysis::Totals tot = _stepper->totals();
    char row[512];
    std::snprintf(row, sizeof(row), "%.17g,%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  t, step, dt, tot.kinetic, tot.internal, tot.kinetic + tot.internal,
                  tot.momentum[0], tot.momentum[1], tot.momentum[2], tot.mass);
    _diagnostics += row;
}

void Simulation::writeDiagnostics() const {
    if (!_stepper->comm().root())
        return;
    const auto path = std::filesystem::path(_options.output.directory) / "diagnostics.csv";
    io::writeTextAtomically(path.string(), "time,step,dt,kinetic,internal,total,momentum_x,"
                                           "momentum_y,momentum_z,mass\n" +
                                               _diagnostics);
}

int Simulation::run() {
    namespace fs = std::filesystem;
    const auto& tp = _options.time;
    const auto& op = _options.output;
    const auto& comm = _stepper->comm();
    const bool root = comm.root();
    const std::string description = describe();
    if (root) {
        fs::create_directories(op.directory);
        io::writeTextAtomically((fs::path(op.directory) / "run.yaml").string(),
                                _deck.resolvedText());
        std::printf("billow: %s\n%s", description.c_str(), _deck.resolvedSummary().c_str());
    }

    double t = _resumed ? _stepper->time() : tp.begin;
    long step = _resumed ? _resumed_step : 0;
    double last_dt = 0.0;
    // The step loop's own cost, without start-up and outputs: the rate perf/swift compares.
    double step_seconds = 0.0;
    double updates = 0.0;
    io::Progress progress(root ? op.progress : io::ProgressMode::Never, tp.begin, tp.end);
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
            _stepper->beginSegment(t, std::max(segmentEnd(t), t + eps));
            recordDiagnostics(t, step, 0.0);
            writeSnapshot(t);
            writeDiagnostics();
        }
        while (t < tp.end - eps && (tp.max_steps == 0 || step < tp.max_steps)) {
            Kokkos::Timer timer;
            const bool synchronised = _stepper->step();
            ExecSpace().fence();
            step_seconds += timer.seconds();
            updates += _stepper->report().active_global;
            last_dt = _stepper->time() - t;
            t = _stepper->time();
            ++step;
            if (step % op.diagnostics_every == 0)
                recordDiagnostics(t, step, last_dt);
            progress.update(step, t, last_dt, _stepper->report().active_global);
            if (synchronised && t < tp.end - eps) {
                writeSnapshot(t);
                writeDiagnostics();
                _stepper->beginSegment(t, segmentEnd(t));
            }
            // A stop request or a due checkpoint on any rank: every rank writes together.
            if (anyRank(stopSignal() != 0)) {
                stopped_by = static_cast<int>(comm.max(stopSignal()));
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
    const std::string check = _stepper->densitySummary();
    const double n = static_cast<double>(_stepper->nGlobal());
    // Memory summed over ranks, per particle of the whole run.
    const double resident = static_cast<double>(comm.sum(_stepper->residentBytes()));
    const double peak = static_cast<double>(comm.sum(peakResidentBytes()));
    step_seconds = comm.max(step_seconds); // the slowest rank sets the pace
    const auto ghost_rows = _stepper->ghostRows();
    const auto received = static_cast<double>(comm.sum(static_cast<long long>(ghost_rows[0])));
    const auto full = static_cast<double>(comm.sum(static_cast<long long>(ghost_rows[1])));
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
                    received, full > 0.0 ? received / full : 0.0);
    return 0;
}

} // namespace billow
