#include "batch/batch_progress.hpp"

#include "core/stopwatch.hpp"

#include <fmt/format.h>

#include <cmath>

namespace pkm::batch {

std::string format_duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 10.0) return fmt::format("{:.1f} s", s);
  const auto t = static_cast<long long>(std::llround(s));
  if (t < 60) return fmt::format("{} s", t);
  if (t < 3600) return fmt::format("{} min {:02} s", t / 60, t % 60);
  return fmt::format("{} h {:02} min", t / 3600, (t % 3600) / 60);
}

BatchProgress::BatchProgress(std::size_t total, bool tty, std::ostream* out) : total_(total), tty_(tty), out_(out) {}

std::size_t BatchProgress::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void BatchProgress::advance(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  if (out_ == nullptr) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const bool due = tty_ ? since >= 0.1 : since >= 5.0 || (done_ - last_done_) * 10 >= total_;
  if (due) {
    last_ = now;
    last_done_ = done_;
    draw(false);
  }
}

void BatchProgress::draw(bool final_line) {
  const double elapsed = core::seconds_since(start_);
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : HUGE_VAL;
  const double pct = total_ == 0 ? 100.0 : 100.0 * static_cast<double>(done_) / static_cast<double>(total_);
  const std::string line =
      fmt::format("batch: {}/{} poses ({:.1f} %), {:.1f} poses/s, {} {}, {} failed", done_, total_, pct, rate,
                  final_line ? "took" : "ETA", format_duration(final_line ? elapsed : eta), failed_);
  if (tty_) {
    *out_ << '\r' << line << "\x1b[K" << (final_line ? "\n" : "") << std::flush;
  } else {
    *out_ << line << '\n' << std::flush;
  }
}

void BatchProgress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (out_ != nullptr) draw(true);
}

}  // namespace pkm::batch
