//! \brief The progress line: updated in place on a terminal, plain lines otherwise.
#pragma once

#include <chrono>
#include <cstdio>

namespace billow::io {

//! When the progress line prints (output.progress).
enum class ProgressMode {
    Auto,   //!< redraws a terminal line a few times a second, or a line every 10 s to a log
    Always, //!< a line after every step
    Never   //!< nothing
};

//! Prints step, time, dt, percentage, ETA and particle updates per second.
class Progress {
public:
    //! A progress line for a run from t_begin to t_end.
    Progress(ProgressMode mode, double t_begin, double t_end);
    //! Reports the state after a step that updated `updates` particles.
    void update(long step, double t, double dt, double updates);
    //! Ends the line on a terminal.
    void finish();

private:
    bool _enabled;
    bool _every_step;
    bool _tty;
    double _t_begin, _t_end;
    double _updates = 0.0;
    std::chrono::steady_clock::time_point _start, _last;
};

} // namespace billow::io
