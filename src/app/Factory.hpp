//! \brief Maps a deck to a compiled Simulation<Scheme<Kernel, Dim>> (the only run-time dispatch).
#pragma once

#include "app/SimulationBase.hpp"
#include "io/Deck.hpp"
#include "io/Params.hpp"
#include "io/ParticleData.hpp"

#include <memory>
#include <string>
#include <vector>

namespace billow {

//! A deck read, its initial conditions loaded and validated, and the simulation built.
struct PreparedRun {
    io::RunConfig config;                //!< resolved parameters
    std::unique_ptr<SimulationBase> sim; //!< ready to run
};

//! Reads the deck, loads or generates the initial conditions and builds the simulation.
//! Throws InputError for anything wrong in the input; creates no file or directory.
PreparedRun prepareRun(io::Deck& deck);

//! Continues the run of restart file `path` (docs/restart.md): its own deck with `overrides`
//! applied, its particles on any number of ranks, its time loop's state. Throws InputError
//! for a missing, truncated or corrupted file.
PreparedRun prepareRestart(const std::string& path, const std::vector<std::string>& overrides);

//! Loads (file) or generates the initial conditions of `config` and reconciles the box.
io::ParticleData loadInitialConditions(io::Deck& deck, io::RunConfig& config);

} // namespace billow
