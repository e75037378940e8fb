//! \brief The run-time face of a compiled Simulation<Scheme>: what main() and the factory see.
#pragma once

#include <string>

namespace billow {

//! A fully validated run, ready to start.
class SimulationBase {
public:
    virtual ~SimulationBase() = default;
    //! Runs to the end time, writing outputs; returns the process exit code.
    virtual int run() = 0;
    //! One line describing the compiled configuration (scheme, kernel, dimension, N).
    virtual std::string describe() const = 0;
};

} // namespace billow
