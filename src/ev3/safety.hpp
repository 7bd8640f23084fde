#pragma once
// Never leave a motor running. SIGINT, SIGTERM and SIGHUP (the ssh session
// that started forager-ev3 went away; unless started under nohup) ask the run
// loop to stop; it then stops the motors the ordinary way. A second such signal, or a crash (SIGSEGV,
// SIGBUS, SIGILL, SIGFPE, SIGABRT, so also std::terminate), stops them from
// the signal handler itself with open/write/close only, then exits.
// SIGKILL cannot be caught: see docs/ev3.md.
#include <string>
#include <vector>

namespace forager::ev3 {

// Remembers the motors' `command` paths for the signal handlers (copied into
// fixed buffers: a handler may not allocate). Call before install_safety().
// Throws std::invalid_argument for more than three paths or an overlong one.
void arm_emergency_stop(const std::vector<std::string>& command_paths);

// Writes `stop` to every armed motor; async-signal-safe.
void emergency_stop() noexcept;

// Installs the handlers; SIGPIPE is ignored (a closed pipe on stdout must not
// kill the program with the motors running).
void install_safety();

// The stop-asking signal received (SIGINT, SIGTERM, SIGHUP), or 0.
int stop_signal();

} // namespace forager::ev3
