//! \brief The run-time face of a compiled Simulation<Scheme>: what main() and the factory see.
#pragma once

#include <string>

namespace billow {

namespace io {
struct ParticleData;
struct RestartState;
} // namespace io

//! A fully validated run, ready to start.
class SimulationBase {
public:
    virtual ~SimulationBase() = default;
    //! Runs to the end time, writing outputs; returns the process exit code.
    virtual int run() = 0;
    //! One line describing the compiled configuration (scheme, kernel, dimension, N).
    virtual std::string describe() const = 0;
    //! Continues from the restart file `path`: `share` is this rank's share of its rows (sorted
    //! by ID, ascending across ranks), `state` the time loop's. Call before run(). Collective.
    virtual void restore(const io::ParticleData& share, const io::RestartState& state,
                         const std::string& path) = 0;
};

} // namespace billow
