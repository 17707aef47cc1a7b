// I/O failures of a batch and a report through the pkmfem binary, on real file systems: a
// full disk (a 48 KiB tmpfs) while records are written, a results store on a read-only mount,
// and a report --out that names a file. Each is an io error (exit 1) naming the final file or
// folder and the operating system's reason, never a temporary file or "internal error".
// Mounting needs root (the test command runs as root); without it the tests are skipped.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/batch/batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pkm;

const std::string kStudy = R"(
[study]
models = ["analytic_consistent", "fe_beam"]
check_limits = false

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [3, 5]
)";

struct Output {
  int code = -1;
  std::string text;  ///< stdout and stderr
};

Output run(const std::string& cmd) {
  Output o;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  while (p != nullptr && std::fgets(buf.data(), buf.size(), p) != nullptr) o.text += buf.data();
  const int st = p == nullptr ? -1 : ::pclose(p);
  o.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return o;
}

std::string case_file() {
  static const std::string path = [] {
    const std::string dir = test::fresh_dir("io_case");
    fs::create_directories(dir);
    const std::string p = dir + "/study.toml";
    test::write_text(p, test::config1_with_study(kStudy));
    return p;
  }();
  return path;
}

std::string pkmfem() {
  return PKMFEM_BINARY;
}

// A mount point that is unmounted (and removed) at the end of the test.
class Mount {
 public:
  Mount(const std::string& options, const std::string& source, const std::string& type = "")
      : dir_(test::fresh_dir("io_mount")) {
    fs::create_directories(dir_);
    const std::string t = type.empty() ? "" : " -t " + type;
    ok_ = run("mount" + t + " -o " + options + " " + source + " " + dir_).code == 0;
  }
  ~Mount() {
    if (ok_) (void)run("umount " + dir_);
  }
  Mount(const Mount&) = delete;
  Mount& operator=(const Mount&) = delete;
  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] const std::string& dir() const { return dir_; }
  /// Makes a bind mount read-only (a second step on Linux).
  bool remount_read_only() { return run("mount -o remount,bind,ro " + dir_).code == 0; }

 private:
  std::string dir_;
  bool ok_ = false;
};

TEST(BatchIo, AFullDiskIsAnIoErrorNamingTheFileAndTheReason) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  Mount full("size=48k", "tmpfs", "tmpfs");
  if (!full.ok()) GTEST_SKIP() << "cannot mount a tmpfs here";
  const auto r = run(pkmfem() + " batch " + case_file() + " --out " + full.dir() + "/store --quiet");
  EXPECT_EQ(r.code, 1) << r.text;
  // The first file that does not fit is a record or the table the batch rewrites at every
  // tenth of the work: either is named by its final path, never the temporary.
  const std::string named = "pkmfem: io error: cannot write " + full.dir() + "/store/";
  EXPECT_TRUE(r.text.find(named + "records/") != std::string::npos ||
              r.text.find(named + "results.csv") != std::string::npos)
      << r.text;
  EXPECT_NE(r.text.find("No space left on device"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find(".tmp."), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("internal error"), std::string::npos) << r.text;
}

TEST(BatchIo, AReadOnlyStoreIsReadButNotWritten) {
  if (::geteuid() != 0) GTEST_SKIP() << "a bind mount needs root";
  const std::string store = test::fresh_dir("io_store");
  ASSERT_EQ(run(pkmfem() + " batch " + case_file() + " --out " + store + " --quiet").code, 0);
  Mount ro("bind", store);
  if (!ro.ok() || !ro.remount_read_only()) GTEST_SKIP() << "cannot make a read-only bind mount here";
  // report: the default DIR/report cannot be made; the message says to give --out.
  auto r = run(pkmfem() + " report " + ro.dir() + " --no-figures");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("pkmfem: io error: cannot create the folder " + ro.dir() + "/report"), std::string::npos)
      << r.text;
  EXPECT_NE(r.text.find("Read-only file system"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("give --out DIR"), std::string::npos) << r.text;
  // ... and with --out elsewhere it reads the store and writes the report.
  const std::string out = test::fresh_dir("io_report");
  r = run(pkmfem() + " report " + ro.dir() + " --no-figures --out " + out);
  EXPECT_EQ(r.code, 0) << r.text;
  EXPECT_TRUE(fs::exists(out + "/report.html"));
  // batch: the store cannot be locked for writing.
  r = run(pkmfem() + " batch " + case_file() + " --out " + ro.dir() + " --quiet");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("pkmfem: io error: " + ro.dir()), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("Read-only file system"), std::string::npos) << r.text;
}

TEST(BatchIo, AReportOutThatIsAFileIsRefusedNamingIt) {
  const std::string store = test::fresh_dir("io_store_file");
  ASSERT_EQ(run(pkmfem() + " batch " + case_file() + " --out " + store + " --quiet").code, 0);
  const std::string file = test::fresh_dir("io_a_file");
  test::write_text(file, "not a folder");
  const auto r = run(pkmfem() + " report " + store + " --no-figures --out " + file);
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("pkmfem: io error: cannot create the folder " + file), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("Not a directory"), std::string::npos) << r.text;
}

}  // namespace
