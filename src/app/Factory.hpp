//! \brief Maps a deck to a compiled Simulation<Scheme<Kernel, Dim>> (the only run-time dispatch).
#pragma once

#include "app/SimulationBase.hpp"
#include "io/Deck.hpp"
#include "io/Params.hpp"
#include "io/ParticleData.hpp"

#include <memory>

namespace billow {

//! A deck read, its initial conditions loaded and validated, and the simulation built.
struct PreparedRun {
    io::RunConfig config;                //!< resolved parameters
    std::unique_ptr<SimulationBase> sim; //!< ready to run
};

//! Reads the deck, loads or generates the initial conditions and builds the simulation.
//! Throws InputError for anything wrong in the input; creates no file or directory.
PreparedRun prepareRun(io::Deck& deck);

//! Loads (file) or generates the initial conditions of `config` and reconciles the box.
io::ParticleData loadInitialConditions(io::Deck& deck, io::RunConfig& config);

} // namespace billow
