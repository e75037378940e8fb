//! \brief The progress line: updated in place on a terminal, plain lines otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace billow::io {

//! Prints step, time, dt, percentage, ETA and particle updates per second.
class Progress {
public:
    //! `mode` (output.progress): auto redraws a terminal line a few times a second or prints a
    //! line every 10 s to a log; always prints after every step; never prints nothing.
    Progress(const std::string& mode, double t_begin, double t_end);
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
