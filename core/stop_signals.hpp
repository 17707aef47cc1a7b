#pragma once
// The signals that ask a batch to stop (batch/stop_request.hpp): one list for the handlers,
// for the mask that pkmfem holds across its hand-over to pkmfem-fe, and for the --ranks
// launcher that forwards them to mpirun, so the three cannot drift apart.
#include <signal.h>

#include <array>

namespace pkm::core {

inline constexpr std::array<int, 3> kStopSignals{SIGINT, SIGTERM, SIGUSR1};

/// kStopSignals as a signal set, for sigprocmask.
inline sigset_t stop_signal_set() {
  sigset_t s;
  sigemptyset(&s);
  for (const int sig : kStopSignals) sigaddset(&s, sig);
  return s;
}

}  // namespace pkm::core
