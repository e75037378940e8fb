//! \brief Progress line implementation.
#include "io/Progress.hpp"

#include <unistd.h>

namespace billow::io {

Progress::Progress(ProgressMode mode, double t_begin, double t_end)
    : _enabled(mode != ProgressMode::Never), _every_step(mode == ProgressMode::Always),
      _tty(::isatty(STDOUT_FILENO) == 1), _t_begin(t_begin), _t_end(t_end),
      _start(std::chrono::steady_clock::now()), _last(_start) {}

void Progress::update(long step, double t, double dt, double updates) {
    _updates += updates;
    if (!_enabled)
        return;
    const auto now = std::chrono::steady_clock::now();
    // A terminal redraws a few times per second; a log gets a line every 10 s at most.
    const double since = std::chrono::duration<double>(now - _last).count();
    if (!_every_step && since < (_tty ? 0.2 : 10.0) && t < _t_end)
        return;
    _last = now;
    const double elapsed = std::chrono::duration<double>(now - _start).count();
    const double span = _t_end - _t_begin;
    const double done = span > 0.0 ? (t - _t_begin) / span : 1.0;
    const double eta = done > 0.0 ? elapsed * (1.0 - done) / done : 0.0;
    const double rate = elapsed > 0.0 ? _updates / elapsed : 0.0;
    std::printf("%sstep %ld  t %.6g  dt %.3g  %5.1f%%  ETA %.0f s  %.3g updates/s%s",
                _tty ? "\r" : "", step, t, dt, 100.0 * done, eta, rate, _tty ? "   " : "\n");
    std::fflush(stdout);
}

void Progress::finish() {
    if (_enabled && _tty) {
        std::printf("\n");
        std::fflush(stdout);
    }
}

} // namespace billow::io
