//! \brief The stop request: a flag set by an async-signal-safe handler.
#include "app/StopSignal.hpp"

#include <csignal>

namespace billow {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void requestStop(int signal) {
    g_signal = signal;
    // A second Ctrl-C (or TERM) while the restart file is written ends the process at once.
    std::signal(signal, SIG_DFL);
}

} // namespace

void installStopHandlers() {
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
}

int stopSignal() {
    return g_signal;
}

} // namespace billow
