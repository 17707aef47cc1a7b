#pragma once
// A batch: every pose of a case's [study] through StudyEvaluator into a ResultStore,
// skipping the poses the store already holds. Local threads here; MPI in mpi_runner.hpp.
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "batch/batch_progress.hpp"
#include "batch/result_store.hpp"
#include "batch/study_evaluation.hpp"
#include "batch/study_poses.hpp"
#include "casefile/case_file.hpp"

namespace pkm::batch {

struct BatchOptions {
  unsigned jobs = 1;              ///< worker threads; 0: std::thread::hardware_concurrency()
  std::size_t max_new_poses = 0;  ///< stop (as if interrupted) after this many new poses; 0: no limit
  int progress = -1;              ///< -1: redrawn line if the log is a terminal, else plain lines; 0 plain; 1 line
  std::ostream* log = nullptr;    ///< progress and messages; null: silent
};
/// Throws std::invalid_argument naming the option when unusable (jobs > 1024).
void validate(const BatchOptions& o);

/// The identity of the case's results store: its content hash and model list.
[[nodiscard]] StoreIdentity store_identity(const casefile::CaseFile& c);

/// What a batch did. Counts of the study's distinct poses (equal poses share one record).
struct BatchSummary {
  std::size_t poses = 0;                        ///< study poses (all sets)
  std::size_t distinct = 0;                     ///< distinct keys among them
  std::size_t skipped = 0;                      ///< already in the store when the batch started
  std::size_t evaluated = 0;                    ///< evaluated by this batch
  std::size_t remaining = 0;                    ///< not in the store at the end (interrupted batch)
  std::size_t ok = 0, partial = 0, failed = 0;  ///< statuses of all stored study poses
  double seconds = 0.0;
  bool interrupted = false;
  unsigned workers = 1;  ///< threads (x ranks under MPI)
  [[nodiscard]] nlohmann::json to_json() const;
};

/// The writing side of a batch: opens (or creates) the store for the case, writes
/// study.json, lists the poses to evaluate and collects the records. One per batch, on the
/// process that writes (rank 0 under MPI).
class BatchSession {
 public:
  /// Throws casefile::CaseError (no [study]), StoreError (foreign or corrupt folder).
  BatchSession(const casefile::CaseFile& c, const std::string& dir, const BatchOptions& o);

  [[nodiscard]] const std::vector<StudyPose>& poses() const noexcept { return poses_; }
  /// Indices into poses() of the distinct poses not in the store, in study order.
  [[nodiscard]] const std::vector<std::size_t>& todo() const noexcept { return todo_; }
  [[nodiscard]] const StudyEvaluator& evaluator() const noexcept { return evaluator_; }
  /// Where the FE result of a pose goes as .vtu ("" when the study writes no VTK).
  [[nodiscard]] std::string vtk_path(const StudyPose& p) const;

  /// Stores one record (thread-safe) and advances the progress display. At every tenth of
  /// the work (every record when there are fewer than ten) results.csv is rewritten, so a
  /// batch killed outright (SIGKILL, out of memory, mpirun's SIGKILL after Ctrl-C) still leaves
  /// the table of what it had stored by the last tenth.
  void record(const PoseRecord& r);
  /// Takes in a record another process wrote into the store (ResultStore::adopt) and
  /// advances the progress display and the table as record() does. Thread-safe.
  void adopt(const StoredRecord& written);
  /// Writes results.csv and the .pvd files and returns the summary.
  BatchSummary finish(bool interrupted, unsigned workers);
  /// Writes results.csv over the records stored so far, poses may still be running
  /// (thread-safe), and says so on the log. At a stop request, batch/stop_request.hpp.
  void write_table_at_stop();
  /// The same at the stop watchdog's deadline, saying on the log that the running poses
  /// are abandoned.
  void write_table_after_stop();

 private:
  /// results.csv rewritten when `evaluated` (the count after this record) ends a tenth.
  void table_at_tenths(std::size_t evaluated);
  const casefile::CaseFile& case_;
  BatchOptions options_;
  std::vector<StudyPose> poses_;
  std::vector<std::size_t> todo_;
  StudyEvaluator evaluator_;
  ResultStore store_;
  nlohmann::json study_;
  std::unique_ptr<BatchProgress> progress_;
  std::atomic<std::size_t> evaluated_{0};
  std::size_t skipped_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Hands out positions 0..n-1 of a work list in chunks, to threads and ranks alike.
class WorkQueue {
 public:
  explicit WorkQueue(std::size_t n, std::size_t limit = 0) : n_(limit == 0 ? n : std::min(n, limit)) {}
  /// Up to `chunk` next positions as [first, last); first == last when the work is out.
  std::pair<std::size_t, std::size_t> take(std::size_t chunk);
  void stop() { stopped_ = true; }
  /// Positions not handed out yet.
  [[nodiscard]] std::size_t remaining() const noexcept {
    const std::size_t n = next_.load();
    return n >= n_ ? 0 : n_ - n;
  }
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  [[nodiscard]] bool stopped() const noexcept { return stopped_; }

 private:
  std::size_t n_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stopped_{false};
};

/// Runs `threads` threads that take positions from `queue` one at a time and evaluate
/// session.poses()[session.todo()[pos]] into the session. Returns when the queue is out.
/// With threads > 1 or `one_openmp_thread` (MPI ranks sharing a node), each worker limits
/// OpenMP (Gmsh, CHOLMOD) to one thread: concurrent OpenMP pools busy-wait on each other.
void run_local_workers(BatchSession& session, WorkQueue& queue, unsigned threads, bool one_openmp_thread = false);

/// The whole batch in this process with o.jobs threads. Interruptible (SIGINT, SIGTERM,
/// SIGUSR1; batch/stop_request.hpp): finished poses stay stored, results.csv is written, and
/// the summary's `remaining` counts the poses left.
[[nodiscard]] BatchSummary run_batch(const casefile::CaseFile& c, const std::string& dir, const BatchOptions& o);

}  // namespace pkm::batch
