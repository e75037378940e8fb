//! \brief Maps a deck to a compiled scheme, kernel and dimension, and its Simulation (the only
//! run-time dispatch).
#pragma once

#include "app/RunOptions.hpp"
#include "core/ParticleData.hpp"
#include "io/Deck.hpp"

#include <memory>
#include <string>
#include <vector>

namespace billow {

class Simulation;

//! A deck read, its initial conditions loaded and validated, and the simulation built.
struct PreparedRun {
    RunOptions config;               //!< resolved options
    std::unique_ptr<Simulation> sim; //!< ready to run

    PreparedRun();
    PreparedRun(PreparedRun&&) noexcept;
    ~PreparedRun();
    //! Runs the simulation to its end time; returns the process exit code.
    int run();
    //! One line describing the compiled configuration (scheme, kernel, dimension, N).
    std::string describe() const;
};

//! Reads the deck, loads or generates the initial conditions and builds the simulation.
//! Throws InputError for anything wrong in the input; creates no file or directory.
PreparedRun prepareRun(io::Deck& deck);

//! Continues the run of restart file `path` (docs/restart.md): its own deck with `overrides`
//! applied, its particles on any number of ranks, its time loop's state. Throws InputError
//! for a missing, truncated or corrupted file.
PreparedRun prepareRestart(const std::string& path, const std::vector<std::string>& overrides);

//! Loads (file) or generates the initial conditions of `config` and reconciles the box.
ParticleData loadInitialConditions(io::Deck& deck, RunOptions& config);

} // namespace billow
