#include "apps/fe_handover.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "core/stop_signals.hpp"

namespace pkm::apps {

int hand_over_to_fe_program(int argc, char** argv) {
  // Beside the running executable; beside argv[0] when that is not where pkmfem lives (a
  // wrapper such as valgrind runs pkmfem under its own executable).
  std::error_code ec;
  std::filesystem::path folder = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec || !std::filesystem::exists(folder / "pkmfem-fe")) folder = std::filesystem::path(argv[0]).parent_path();
  const std::string fe = (folder / "pkmfem-fe").string();
  std::vector<char*> args{const_cast<char*>(fe.c_str())};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  // A batch treats SIGINT/SIGTERM/SIGUSR1 as a stop request (batch/stop_request.hpp). The
  // handlers cannot survive exec, but the signal mask and pending signals do: blocked here,
  // a signal that arrives while pkmfem-fe loads waits until its handlers are in place.
  const sigset_t stops = core::stop_signal_set();
  sigset_t previous;
  const bool batch = std::string(argv[1]) == "batch";
  if (batch) ::sigprocmask(SIG_BLOCK, &stops, &previous);
  ::execv(fe.c_str(), args.data());
  if (batch) ::sigprocmask(SIG_SETMASK, &previous, nullptr);
  std::cerr << "pkmfem: internal error: cannot run " << fe << " for the command " << argv[1] << ": "
            << std::strerror(errno) << '\n';
  return 3;
}

}  // namespace pkm::apps
