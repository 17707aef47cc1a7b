#pragma once
// How a batch is interrupted: SIGINT (Ctrl-C), SIGTERM, or SIGUSR1 set one process-wide
// stop request; a second SIGINT (Ctrl-C again) ends the process at once (default action).
//
// The batch stops handing out poses, writes results.csv over the finished records at once,
// and gives the running poses a grace period (kStopGraceSeconds) to finish; what is still
// running then is abandoned, so a stop takes well under two seconds whatever the pose costs.
// The watchdog then writes results.csv again and ends the process with exit status 4
// (records are written atomically, so an abandoned pose leaves at most a temporary file,
// which the store ignores).
//
// Under mpirun: Ctrl-C reaches mpirun, which sends SIGTERM to every rank and SIGKILL one
// second later (OpenMPI's odls_base_sigkill_timeout), and mpirun itself then exits 1
// whatever the ranks do; the grace period is below that second, so rank 0 has written
// results.csv first. SIGUSR1 sent to mpirun is forwarded to the ranks (OpenMPI's default)
// and interrupts without killing: the job ends by itself and mpirun exits 4.
#include <atomic>
#include <functional>
#include <thread>

namespace pkm::batch {

/// Seconds the running poses get to finish after a stop request.
inline constexpr double kStopGraceSeconds = 0.5;

/// Installs the SIGINT, SIGTERM and SIGUSR1 handlers (idempotent; they stay for the life of
/// the process). Call as early as possible, before the case is read, so that a signal in the
/// first second of a batch is a stop request and not the default kill.
void install_stop_handlers();

/// True once a stop signal has arrived (or request_stop was called).
[[nodiscard]] bool stop_requested() noexcept;

/// Requests a stop as a signal would (for tests).
void request_stop() noexcept;

/// The watchdog of one run: a thread that, on a stop request, calls `on_stop` (stop the work
/// queue, write the table), waits up to kStopGraceSeconds for `finished()`, and otherwise calls `on_deadline`
/// (write the table) and ends the process with exit status 4. Destroy it (joins) once the
/// run has finished.
class StopWatchdog {
 public:
  StopWatchdog(std::function<void()> on_stop, std::function<void()> on_deadline);
  ~StopWatchdog();
  StopWatchdog(const StopWatchdog&) = delete;
  StopWatchdog& operator=(const StopWatchdog&) = delete;

  /// Marks the run finished: the watchdog returns without acting.
  void finished() noexcept { done_ = true; }

 private:
  void watch();
  std::function<void()> on_stop_, on_deadline_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace pkm::batch
