#pragma once
// Progress of a batch: on a terminal, one line redrawn in place with count, rate and ETA;
// otherwise (a log file, CI) plain lines, at most one every 5 s or 10 % of the work.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace pkm::batch {

class BatchProgress {
 public:
  /// `total` poses to evaluate; `tty` selects the redrawn line; `out` null: silent.
  BatchProgress(std::size_t total, bool tty, std::ostream* out);
  /// One more pose done (failed: it recorded an error). Thread-safe.
  void advance(bool failed);
  /// Ends the display with a final line.
  void finish();
  [[nodiscard]] std::size_t done() const;

 private:
  void draw(bool final_line);
  using Clock = std::chrono::steady_clock;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool tty_;
  std::ostream* out_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
  std::size_t last_done_ = 0;
  mutable std::mutex mutex_;
};

/// "1 h 02 min", "3 min 05 s", "12 s", "0.4 s".
[[nodiscard]] std::string format_duration(double seconds);

}  // namespace pkm::batch
