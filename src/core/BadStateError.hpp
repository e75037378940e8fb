//! \brief The error that stops a run on a bad particle state (NaN, infinite or out-of-range
//! values, an h iteration that cannot converge, a collapsed time step); the simulation writes
//! a diagnostic snapshot before passing it on.
#pragma once

#include <stdexcept>

namespace billow {

//! A particle state that stops the run; the message names the particle, field, step and time.
class BadStateError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace billow
