// How every process stops: SIGINT or SIGTERM sets one flag, the process's loop sees it at the end of the tick it is
// in, publishes its final status and returns 0 (exit codes: README.md, "The processes"). The handler only stores to a
// sig_atomic_t, the one thing a signal handler may safely do.
#pragma once

#include <csignal>

namespace csb {

// The process's stop flag: set by SIGINT or SIGTERM once InstallStopSignals() has run.
inline volatile std::sig_atomic_t& StopFlag() {
  static volatile std::sig_atomic_t flag = 0;  // constant-initialised: safe to touch from the handler
  return flag;
}

inline void RequestStop(int) { StopFlag() = 1; }

// Routes SIGINT and SIGTERM to the stop flag and returns it, for the loop to poll.
inline volatile std::sig_atomic_t* InstallStopSignals() {
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  return &StopFlag();
}

inline bool StopRequested(const volatile std::sig_atomic_t* stop) { return stop != nullptr && *stop != 0; }

}  // namespace csb
