#include "batch/mpi_runner.hpp"
#include "batch/stop_request.hpp"

#include <mpi.h>
#include <omp.h>

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

namespace pkm::batch {

namespace {

using nlohmann::json;

constexpr int kTagRequest =
    1;                       // worker -> 0: the entries of the records of its last chunk (JSON array text), and "more"
constexpr int kTagTask = 2;  // 0 -> worker: pose indices (uint64); none = the work is out
constexpr int kTagDone = 3;  // worker -> 0: it has stopped (empty)

class MpiEnvironment {
 public:
  MpiEnvironment() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiEnvironment() { MPI_Finalize(); }
  MpiEnvironment(const MpiEnvironment&) = delete;
  MpiEnvironment& operator=(const MpiEnvironment&) = delete;
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

std::string vtk_path_for(const casefile::CaseFile& c, const std::string& dir, const StudyPose& p) {
  if (!c.study->outputs.vtk) return {};
  return dir + "/vtk/" + vtk_file_name(p.key, "");
}

// A rank >= 1: its pose list and evaluator, made while rank 0 opens the store (before the
// broadcast that says whether the work starts), so the ranks' set-ups overlap.
struct WorkerSetup {
  std::vector<StudyPose> poses;
  std::unique_ptr<StudyEvaluator> evaluator;
};

void worker(const casefile::CaseFile& c, const std::string& dir, const WorkerSetup& setup) {
  const auto& poses = setup.poses;
  const StudyEvaluator& evaluator = *setup.evaluator;
  // The worker writes its records into the store itself (atomically, as rank 0 would) and
  // sends rank 0 only their table entries: the JSON parse, serialisation and file writes of
  // every record would otherwise all fall on rank 0, which also evaluates (Amdahl).
  const RecordWriter writer(dir, store_identity(c));
  // A stop leaves a rank the same grace as rank 0 for its running pose; then it leaves too
  // (exit 4), rather than wait for the SIGKILL mpirun sends a second after ending the job.
  StopWatchdog watchdog([] {},
                        [] { std::cerr << "pkmfem batch: a rank >= 1: interrupted; its running pose is abandoned\n"; });
  std::size_t exit_after = 0;
  if (const char* e = std::getenv("PKMFEM_TEST_RANK_EXIT_AFTER")) exit_after = std::strtoull(e, nullptr, 10);
  std::size_t sent = 0;
  // Two requests are kept in flight, so the next chunk is there when the current one is
  // done and the rank never waits for rank 0. A request carries the entries (key, status,
  // table row) of the records of the chunk finished before it, one message per chunk.
  auto request = [](const std::string& records) {
    MPI_Send(records.data(), static_cast<int>(records.size()), MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
  };
  auto receive_task = [] {
    MPI_Status st;
    MPI_Probe(0, kTagTask, MPI_COMM_WORLD, &st);
    int n = 0;
    MPI_Get_count(&st, MPI_UINT64_T, &n);
    std::vector<std::uint64_t> task(static_cast<std::size_t>(n));
    MPI_Recv(task.data(), n, MPI_UINT64_T, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return task;
  };
  request("[]");
  request("[]");
  int in_flight = 2;
  for (;;) {
    const auto task = receive_task();
    --in_flight;
    if (task.empty()) break;
    json entries = json::array();
    for (const auto idx : task) {
      // A stop (mpirun forwards SIGUSR1; SIGTERM from mpirun is followed by SIGKILL) ends the
      // chunk after the running pose; its other poses stay unevaluated (rank 0, stopped too,
      // hands out no more), and the rerun evaluates them.
      if (stop_requested()) break;
      if (idx >= poses.size()) {
        std::cerr << fmt::format("pkmfem batch: rank 0 sent pose {} of a study of {}\n", idx, poses.size());
        MPI_Abort(MPI_COMM_WORLD, 3);
      }
      const auto& p = poses[idx];
      try {
        const StoredRecord w = writer.write(evaluator.evaluate(p, vtk_path_for(c, dir, p)));
        entries.push_back({{"key", w.key}, {"status", w.status}, {"row", w.row}});
      } catch (const std::exception& e) {  // a store write failing (disk full): the job cannot go on
        std::cerr << fmt::format("pkmfem batch: a rank >= 1: pose {}: {}\n", p.key, e.what());
        MPI_Abort(MPI_COMM_WORLD, 3);
      }
    }
    sent += entries.size();
    request(entries.dump());
    ++in_flight;
    if (exit_after != 0 && sent >= exit_after) std::_Exit(17);
  }
  while (in_flight-- > 0) (void)receive_task();  // the work is out: the other reply is empty too
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagDone, MPI_COMM_WORLD);
  watchdog.finished();
}

BatchSummary coordinator(BatchSession& session, const MpiEnvironment& env, const BatchOptions& o) {
  const unsigned threads = o.jobs == 0 ? std::max(1U, std::thread::hardware_concurrency()) : o.jobs;
  const auto& todo = session.todo();
  WorkQueue queue(todo.size(), o.max_new_poses);
  std::set<std::string> expected;
  for (const auto i : todo) expected.insert(session.poses()[i].key);
  const std::size_t workers = static_cast<std::size_t>(env.size() - 1) + threads;
  {
    StopWatchdog watchdog(
        [&] {
          queue.stop();
          session.write_table_at_stop();
        },
        [&] { session.write_table_after_stop(); });
    std::exception_ptr local_error;
    std::thread local([&] {
      try {
        run_local_workers(session, queue, threads, true);
      } catch (...) {
        local_error = std::current_exception();
      }
    });
    int active = env.size() - 1;
    std::string buffer;
    try {
      while (active > 0) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (flag == 0) {
          // Leave the core to rank 0's own workers: a worker rank keeps two requests in flight
          // and a chunk lasts >= ~10 ms, so 1 ms of latency costs nothing (200 us polling took
          // ~3 % of the evaluating thread's core: 0.92 s vs 0.89 s for the 37 x 73 beam sweep).
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        if (st.MPI_TAG == kTagRequest) {
          int n = 0;
          MPI_Get_count(&st, MPI_CHAR, &n);
          buffer.resize(static_cast<std::size_t>(n));
          MPI_Recv(buffer.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          for (const json& r : json::parse(buffer)) {
            if (expected.count(r.value("key", "")) == 0) {
              throw std::runtime_error(fmt::format(
                  "rank {} returned pose key {} that is not one rank 0 handed out: the ranks computed different "
                  "pose lists (a different case file or pkmfem build on that machine?)",
                  st.MPI_SOURCE, r.value("key", "")));
            }
            session.adopt(StoredRecord{r.at("key").get<std::string>(), r.at("status").get<std::string>(),
                                       r.at("row").get<std::string>()});
          }
          // Guided chunks: a quarter of the remaining work per worker, 1..16 poses.
          const std::size_t chunk = std::clamp<std::size_t>(queue.remaining() / (4 * workers), 1, 16);
          const auto [first, last] = queue.take(chunk);
          std::vector<std::uint64_t> task;
          for (std::size_t k = first; k < last; ++k) task.push_back(todo[k]);
          MPI_Send(task.data(), static_cast<int>(task.size()), MPI_UINT64_T, st.MPI_SOURCE, kTagTask, MPI_COMM_WORLD);
        } else if (st.MPI_TAG == kTagDone) {
          MPI_Recv(nullptr, 0, MPI_BYTE, st.MPI_SOURCE, kTagDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          --active;
        } else {
          throw std::runtime_error(
              fmt::format("unexpected MPI message tag {} from rank {}", st.MPI_TAG, st.MPI_SOURCE));
        }
      }
    } catch (const std::exception& e) {
      std::cerr << "pkmfem batch: rank 0: " << e.what() << '\n';
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
    local.join();
    if (local_error) {
      try {
        std::rethrow_exception(local_error);
      } catch (const std::exception& e) {
        std::cerr << "pkmfem batch: rank 0: " << e.what() << '\n';
        MPI_Abort(MPI_COMM_WORLD, 3);
      }
    }
    watchdog.finished();
  }
  return session.finish(stop_requested(), static_cast<unsigned>(workers));
}

}  // namespace

bool launched_by_mpi() noexcept {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

std::optional<BatchSummary> run_batch_mpi(const casefile::CaseFile& c, const std::string& dir, const BatchOptions& o) {
  validate(o);
  install_stop_handlers();
  MpiEnvironment env;
  if (env.rank() != 0) {
    omp_set_num_threads(1);  // the ranks are the parallelism; OpenMP pools would spin on their cores
    WorkerSetup setup;
    std::string setup_error;
    try {
      setup.poses = study_poses(c);
      setup.evaluator = std::make_unique<StudyEvaluator>(c);
    } catch (const std::exception& e) {
      setup_error = e.what();
    }
    int ready = 0;
    MPI_Bcast(&ready, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (ready == 0) return std::nullopt;  // rank 0 reports its own error
    if (!setup_error.empty()) {
      std::cerr << fmt::format("pkmfem batch: rank {}: {}\n", env.rank(), setup_error);
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
    worker(c, dir, setup);
    return std::nullopt;
  }
  std::unique_ptr<BatchSession> session;
  std::exception_ptr error;
  try {
    session = std::make_unique<BatchSession>(c, dir, o);
  } catch (...) {
    error = std::current_exception();
  }
  int ready = session ? 1 : 0;
  MPI_Bcast(&ready, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (error) std::rethrow_exception(error);
  if (o.log != nullptr) *o.log << fmt::format("batch: {} MPI ranks, {} thread(s) on rank 0\n", env.size(), o.jobs);
  return coordinator(*session, env, o);
}

}  // namespace pkm::batch
