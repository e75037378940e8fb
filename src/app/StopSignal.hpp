//! \brief SIGINT and SIGTERM as a request to stop: the time loop checks it after each step,
//! writes a restart file and exits cleanly instead of dying mid-write.
#pragma once

namespace billow {

//! Installs the handlers (idempotent). A second signal of the same kind kills as usual.
void installStopHandlers();
//! The signal received since the handlers were installed, or 0.
int stopSignal();

} // namespace billow
