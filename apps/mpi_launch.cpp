#include "apps/mpi_launch.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>

#include "batch/stop_request.hpp"
#include "core/error.hpp"
#include "core/stop_signals.hpp"

namespace pkm::apps {

namespace {

std::atomic<int> g_signals{0};

extern "C" void count_signal(int) {
  g_signals.fetch_add(1);
}

std::string find_mpirun() {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / "mpirun";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  throw core::Error(
      core::ErrorKind::input,
      "batch --ranks: no mpirun on PATH (install OpenMPI: scripts/install-deps.sh), or run without --ranks");
}

}  // namespace

int run_under_mpirun(int ranks, const std::vector<std::string>& args) {
  const std::string mpirun = find_mpirun();
  std::error_code ec;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  std::vector<std::string> argv{mpirun, "-np", std::to_string(ranks), "--stdin", "none"};
  if (::geteuid() == 0) argv.emplace_back("--allow-run-as-root");
  argv.push_back(ec ? std::string("pkmfem-fe") : self);
  argv.insert(argv.end(), args.begin(), args.end());

  // Stop signals are counted by the handler and forwarded by the polling loop below, which
  // also sees a stop that arrived before this function (batch::stop_requested, the handlers
  // pkmfem-fe installs at start): nothing can fall between a check and a blocking wait.
  struct sigaction sa {};
  sa.sa_handler = count_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : core::kStopSignals) ::sigaction(sig, &sa, nullptr);

  const pid_t child = ::fork();
  if (child < 0) throw core::Error(core::ErrorKind::io, std::string("batch --ranks: fork: ") + std::strerror(errno));
  if (child == 0) {
    ::setpgid(0, 0);  // out of the terminal's foreground group: Ctrl-C reaches only pkmfem
    for (const int sig : core::kStopSignals) std::signal(sig, SIG_DFL);
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    ::execv(mpirun.c_str(), cargv.data());
    std::cerr << "pkmfem batch --ranks: cannot run " << mpirun << ": " << std::strerror(errno) << '\n';
    std::_Exit(127);
  }
  ::setpgid(child, child);
  int forwarded = 0;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(child, &status, WNOHANG);
    if (r == child) {
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      return 128 + WTERMSIG(status);
    }
    if (r < 0 && errno != EINTR) {
      throw core::Error(core::ErrorKind::internal, std::string("batch --ranks: waitpid: ") + std::strerror(errno));
    }
    // The first stop signal stops the job cleanly (SIGUSR1, which mpirun forwards to the
    // ranks); a further one ends it (SIGINT: mpirun's own abort).
    const int pending = std::max(g_signals.load(), batch::stop_requested() ? 1 : 0);
    while (forwarded < pending) {
      ::kill(child, forwarded == 0 ? SIGUSR1 : SIGINT);
      ++forwarded;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace pkm::apps
