//! \brief Simulation: the run loop of any compiled configuration (outputs, segments, restart
//! files, diagnostics and the closing report), over the type-erased Stepper.
#pragma once

#include "analysis/KhiAnalysis.hpp"
#include "app/RunOptions.hpp"
#include "app/Stepper.hpp"
#include "io/Deck.hpp"

#include <memory>
#include <optional>
#include <string>

namespace billow {

namespace io {
struct RestartState;
} // namespace io

//! A fully validated run, ready to start.
class Simulation {
public:
    //! The run of `stepper` with the deck's `options`; `deck` is the resolved deck.
    Simulation(const RunOptions& options, const io::Deck& deck, std::unique_ptr<Stepper> stepper);

    //! Runs to the end time, writing outputs; returns the process exit code.
    int run();
    //! One line describing the compiled configuration (scheme, kernel, dimension, N).
    std::string describe() const { return _stepper->describe(); }
    //! Continues from the restart file `path`: `share` is this rank's share of its rows (sorted
    //! by ID, ascending across ranks), `state` the time loop's. Call before run(). Collective.
    void restore(const ParticleData& share, const io::RestartState& state, const std::string& path);

private:
    void writeSnapshot(double t, const std::string& name = "");
    void writeCheckpoint(double t, long step);
    // Whether any rank was asked to stop, or (rank 0's clock) a periodic checkpoint is due.
    bool anyRank(bool local) const { return _stepper->comm().max(local ? 1.0 : 0.0) > 0.0; }
    void recordDiagnostics(double t, long step, double dt);
    void writeDiagnostics() const;

    RunOptions _options;
    io::Deck _deck;
    std::unique_ptr<Stepper> _stepper;
    int _snapshot_index = 0;
    std::string _diagnostics;
    bool _resumed = false; // restored from a restart file: the first segment is under way
    long _resumed_step = 0;
    std::optional<analysis::KhiAnalysis> _khi; // analysis.khi: the diagnostics per snapshot
};

} // namespace billow
