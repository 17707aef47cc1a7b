#include "batch/stop_request.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "core/stop_signals.hpp"

namespace pkm::batch {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_installed{false};

// Async-signal-safe: an atomic store, signal() and raise() only. Only a repeated SIGINT
// (Ctrl-C pressed again) kills: OpenMPI delivers its SIGTERM to a rank more than once (to the
// process and to its process group), and a second SIGTERM must not cut the stop short.
extern "C" void on_stop_signal(int sig) {
  if (g_stop.exchange(true) && sig == SIGINT) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

constexpr auto kPoll = std::chrono::milliseconds(10);

}  // namespace

void install_stop_handlers() {
  if (g_installed.exchange(true)) return;
  for (const int sig : core::kStopSignals) std::signal(sig, on_stop_signal);
}

bool stop_requested() noexcept {
  return g_stop.load();
}

void request_stop() noexcept {
  g_stop = true;
}

StopWatchdog::StopWatchdog(std::function<void()> on_stop, std::function<void()> on_deadline)
    : on_stop_(std::move(on_stop)), on_deadline_(std::move(on_deadline)), thread_([this] { watch(); }) {}

StopWatchdog::~StopWatchdog() {
  done_ = true;
  thread_.join();
}

void StopWatchdog::watch() {
  while (!done_ && !stop_requested()) std::this_thread::sleep_for(kPoll);
  if (done_) return;
  try {
    on_stop_();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pkmfem batch: interrupted; could not write the table: %s\n", e.what());
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kStopGraceSeconds);
  while (!done_ && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(kPoll);
  if (done_) return;
  // The running poses did not finish in the grace period: keep what is stored and leave.
  // Nothing may throw out of a thread: a failing table write is reported and still exits 4,
  // since the records themselves are on disk.
  try {
    on_deadline_();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pkmfem batch: interrupted; could not write the table: %s\n", e.what());
  }
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(4);
}

}  // namespace pkm::batch
