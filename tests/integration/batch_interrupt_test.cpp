// Interrupting a batch through the pkmfem binary (batch/stop_request.hpp): SIGINT or SIGTERM
// while a slow pose runs, and SIGINT in the batch's first moments, stop within two seconds
// with exit status 4, keep every finished record (valid: the rerun accepts them), write
// results.csv over them, and a rerun finishes the study. Under mpirun: SIGUSR1 to mpirun
// (forwarded to the ranks) exits 4; SIGINT to mpirun ends the job with mpirun's own status
// after rank 0 has written results.csv; SIGINT to `batch --ranks N` (pkmfem's own mpirun
// launcher) exits 4. Slow: real solid poses (tet10, 3 mm, a few seconds
// each) so that a pose is running when the signal arrives.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tests/batch/batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pkm;
using Clock = std::chrono::steady_clock;

// `n` reachable poses of configuration I (n <= 4), the solid leg at each.
std::string study(int n) {
  const std::vector<std::string> alpha{"0.0", "1.0", "2.0", "0.0"}, beta{"0.0", "2.0", "0.0", "-2.0"};
  auto list = [n](const std::vector<std::string>& v) {
    std::string s;
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + v[static_cast<std::size_t>(i)];
    return "[" + s + "]";
  };
  std::string zc;
  for (int i = 0; i < n; ++i) zc += i ? ", 200.0" : "200.0";
  return "[study]\nmodels = [\"analytic_consistent\", \"fe_solid\"]\ncheck_limits = false\n\n"
         "[[study.poses]]\nname = \"list\"\nkind = \"list\"\nconfiguration = \"I\"\n"
         "alpha_deg = " +
         list(alpha) + "\nbeta_deg = " + list(beta) + "\nzc_mm = [" + zc + "]\n";
}

std::string case_file(int n) {
  const std::string dir = test::fresh_dir("interrupt_case");
  fs::create_directories(dir);
  const std::string p = dir + "/study.toml";
  test::write_text(p, test::config1_with_study(study(n)));
  return p;
}

// Two poses for one process (one finished, one running when the signal comes); four for two
// ranks (two run at once, so that one is still running after the first has finished).
const std::string& case_of(int n) {
  static std::map<int, std::string> files;
  if (!files.count(n)) files[n] = case_file(n);
  return files[n];
}

std::string batch_command(const std::string& out, int n = 2) {
  return std::string(PKMFEM_BINARY) + " batch " + case_of(n) + " --set fe.element_size_mm=3 --out " + out +
         " --progress plain";
}

std::string mpirun(int np) {
  return std::string(PKM_MPIRUN) + " --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " ";
}

struct Finished {
  int status = -1;          ///< exit status, or -signal when killed by a signal
  double after_signal = 0;  ///< seconds from the signal to the exit
};

// Starts `command` (sh -c exec ..., so the pid is the program's), waits until the folder
// `wait_for` holds a record (when given) and then `delay`, sends `sig`, and reaps it.
// The program's output goes to `log` (kept for a failing test: PKM_KEEP_TEST_DIRS).
Finished run_and_signal(const std::string& command, int sig, std::chrono::milliseconds delay,
                        const std::string& wait_for, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string c = "exec " + command + " >" + log + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", c.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto start = Clock::now();
  if (!wait_for.empty()) {
    while (Clock::now() - start < std::chrono::seconds(120)) {
      std::error_code ec;
      bool any = false;
      if (fs::is_directory(wait_for, ec)) {
        for (const auto& e : fs::directory_iterator(wait_for, ec)) any = any || e.path().extension() == ".json";
      }
      if (any) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::this_thread::sleep_for(delay);
  ::kill(pid, sig);
  const auto signalled = Clock::now();
  int st = 0;
  ::waitpid(pid, &st, 0);
  Finished f;
  f.after_signal = std::chrono::duration<double>(Clock::now() - signalled).count();
  f.status = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
  return f;
}

int run(const std::string& cmd) {
  const int rc = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::size_t csv_rows(const std::string& dir) {
  return test::csv_without_timings(dir).size() - 1;  // minus the header
}

// The rerun accepts every stored record (a damaged one would be refused) and finishes the study.
void expect_rerun_finishes(const std::string& dir, int n = 2) {
  ASSERT_EQ(run(batch_command(dir, n)), 0);
  EXPECT_EQ(test::read_records(dir).size(), static_cast<std::size_t>(n));
  EXPECT_EQ(csv_rows(dir), static_cast<std::size_t>(n));
}

TEST(BatchInterrupt, SigintWhileAPoseRunsExitsFourWithTheTableAndResumes) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string dir = test::fresh_dir("interrupt_running");
    // 0.3 s after the first record: the second pose (seconds long) is running.
    const auto f = run_and_signal(batch_command(dir), sig, std::chrono::milliseconds(300), dir + "/records",
                                  test::fresh_dir("interrupt_log"));
    EXPECT_EQ(f.status, 4) << "signal " << sig;
    EXPECT_LT(f.after_signal, 2.0) << "signal " << sig;
    const auto kept = test::read_records(dir).size();
    EXPECT_EQ(kept, 1U);
    ASSERT_TRUE(fs::exists(dir + "/results.csv"));
    EXPECT_EQ(csv_rows(dir), kept);
    expect_rerun_finishes(dir);
  }
}

TEST(BatchInterrupt, SigintInTheFirstMomentsIsAStopNotAKill) {
  const std::string dir = test::fresh_dir("interrupt_early");
  const auto f =
      run_and_signal(batch_command(dir), SIGINT, std::chrono::milliseconds(150), "", test::fresh_dir("interrupt_log"));
  EXPECT_EQ(f.status, 4);
  EXPECT_LT(f.after_signal, 2.0);
  expect_rerun_finishes(dir);
}

TEST(BatchInterrupt, UnderMpirun) {
  {
    // SIGUSR1 to mpirun reaches every rank: the job ends by itself, mpirun exits 4.
    const std::string dir = test::fresh_dir("interrupt_mpi_usr1");
    const auto f = run_and_signal(mpirun(2) + batch_command(dir, 4), SIGUSR1, std::chrono::milliseconds(300),
                                  dir + "/records", test::fresh_dir("interrupt_log"));
    EXPECT_EQ(f.status, 4);
    EXPECT_LT(f.after_signal, 3.0);
    ASSERT_TRUE(fs::exists(dir + "/results.csv"));
    EXPECT_LE(csv_rows(dir), test::read_records(dir).size());
    expect_rerun_finishes(dir, 4);
  }
  {
    // Ctrl-C: mpirun sends SIGTERM to the ranks and SIGKILL a second later; rank 0 writes
    // results.csv within that second. mpirun's own status is then 1 (OpenMPI's).
    const std::string dir = test::fresh_dir("interrupt_mpi_int");
    const auto f = run_and_signal(mpirun(2) + batch_command(dir, 4), SIGINT, std::chrono::milliseconds(300),
                                  dir + "/records", test::fresh_dir("interrupt_log"));
    EXPECT_NE(f.status, 0);
    EXPECT_LT(f.after_signal, 4.0);
    ASSERT_TRUE(fs::exists(dir + "/results.csv"));
    EXPECT_GE(csv_rows(dir), 1U);
    expect_rerun_finishes(dir, 4);
  }
}

TEST(BatchInterrupt, CtrlCUnderTheRanksLauncherExitsFour) {
  // `batch --ranks 2` starts mpirun in its own process group and turns SIGINT into the
  // SIGUSR1 that mpirun forwards: the job stops cleanly and the status is 4, not mpirun's 1.
  const std::string dir = test::fresh_dir("interrupt_ranks");
  const auto f = run_and_signal(batch_command(dir, 4) + " --ranks 2", SIGINT, std::chrono::milliseconds(300),
                                dir + "/records", test::fresh_dir("interrupt_log"));
  EXPECT_EQ(f.status, 4);
  EXPECT_LT(f.after_signal, 3.0);  // measured 1.6 s on 2 idle cores
  ASSERT_TRUE(fs::exists(dir + "/results.csv"));
  EXPECT_GE(csv_rows(dir), 1U);
  EXPECT_LE(csv_rows(dir), test::read_records(dir).size());
  expect_rerun_finishes(dir, 4);
}

}  // namespace
