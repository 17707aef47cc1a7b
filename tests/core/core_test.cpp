#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_lock.hpp"
#include "core/hash.hpp"
#include "core/text_escape.hpp"
#include "core/units.hpp"

namespace pkm::core {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("pkmfem-core-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Whether another process can take "<file>.lock" at once (a child forked to try, LOCK_NB).
bool another_process_can_lock(const std::string& file) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open((file + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    ::_exit(fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0 ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The lock is another process's to wait for while the object lives, and free once it is gone;
// an empty name takes none.
TEST(FileLock, AnotherProcessCannotTakeTheLockUntilItIsReleased) {
  const fs::path dir = fresh_folder("lock");
  const std::string file = (dir / "stored.txt").string();
  {
    const FileLock lock(file);
    ASSERT_TRUE(lock.held());
    EXPECT_TRUE(fs::exists(file + ".lock"));
    EXPECT_FALSE(another_process_can_lock(file));
  }
  EXPECT_TRUE(another_process_can_lock(file));
  const FileLock none("");
  EXPECT_FALSE(none.held());
  const FileLock nowhere((dir / "missing-folder" / "stored.txt").string());
  EXPECT_FALSE(nowhere.held());
  fs::remove_all(dir);
}

TEST(ErrorKind, UserErrorsExitOneInternalThree) {
  for (const auto k : {ErrorKind::input, ErrorKind::pose, ErrorKind::numerical, ErrorKind::io}) {
    EXPECT_EQ(exit_code(k), 1) << to_string(k);
  }
  EXPECT_EQ(exit_code(ErrorKind::internal), 3);
  EXPECT_STREQ(to_string(ErrorKind::numerical), "numerical");
  const Error e(ErrorKind::io, "x.csv: no space left");
  EXPECT_EQ(e.kind(), ErrorKind::io);
  EXPECT_STREQ(e.what(), "x.csv: no space left");
}

// The FNV-1a-64 test vectors of the algorithm's authors (Fowler, Noll, Vo).
TEST(Hash, Fnv1a64KnownVectors) {
  EXPECT_EQ(hex64(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex64(fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(hex64(fnv1a64("foobar")), "85944171f73967e8");
  // Continuing from a seed equals hashing the concatenation.
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
}

TEST(TextEscape, HtmlEntities) {
  EXPECT_EQ(html_escape("a<b & \"c\">d"), "a&lt;b &amp; &quot;c&quot;&gt;d");
  EXPECT_EQ(html_escape("plain"), "plain");
}

TEST(Units, DegreesAndMillimetres) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(90.0 * kPi / 180.0 * kDegreesPerRadian, 90.0);
  EXPECT_DOUBLE_EQ(mm_to_m(280.0), 0.28);
}

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporary) {
  const fs::path dir = fresh_folder("write");
  const std::string path = (dir / "sub" / "out.txt").string();
  write_file_atomically(path, [](std::ostream& o) { o << "first\n"; });
  write_file_atomically(path, [](std::ostream& o) { o << "second\n"; });
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "second\n");
  EXPECT_FALSE(fs::exists(temporary_path_for(path)));
  fs::remove_all(dir);
}

// A folder that is a file: an io error naming the final path and the OS reason, and the
// file in the way is untouched.
TEST(AtomicFile, NotADirectoryIsAnIoErrorNamingTheTarget) {
  const fs::path dir = fresh_folder("notdir");
  const fs::path blocker = dir / "results";
  std::ofstream(blocker) << "keep me\n";
  const std::string path = (blocker / "results.csv").string();
  try {
    write_file_atomically(path, [](std::ostream& o) { o << "x"; });
    FAIL() << "expected an io error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_EQ(what.find(".tmp."), std::string::npos) << what;
  }
  std::ifstream in(blocker);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "keep me");
  fs::remove_all(dir);
}

// A rename that fails (a file over a non-empty folder) is an io error, and the temporary goes.
TEST(AtomicFile, CommitFailureRemovesTheTemporary) {
  const fs::path dir = fresh_folder("rename");
  const std::string tmp = (dir / "a.tmp").string();
  std::ofstream(tmp) << "x";
  fs::create_directories(dir / "target" / "inside");
  EXPECT_THROW(commit_temporary(tmp, (dir / "target").string()), Error);
  EXPECT_FALSE(fs::exists(tmp));
  fs::remove_all(dir);
}

// A writer that throws: its error passes through, the old file stays, no temporary is left.
TEST(AtomicFile, AThrowingWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = fresh_folder("throw");
  const std::string path = (dir / "out.txt").string();
  write_file_atomically(path, [](std::ostream& o) { o << "old\n"; });
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& o) {
                                       o << "half";
                                       throw Error(ErrorKind::input, "writer failed");
                                     }),
               Error);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old");
  EXPECT_FALSE(fs::exists(temporary_path_for(path)));
  fs::remove_all(dir);
}

TEST(AtomicFile, AFolderThatCannotBeMadeIsAnIoErrorNamingIt) {
  const fs::path dir = fresh_folder("folders");
  std::ofstream(dir / "file") << "x";
  const std::string wanted = (dir / "file" / "sub").string();
  try {
    create_folders(wanted);
    FAIL() << "expected an io error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(std::string(e.what()).find(wanted), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(create_folders((dir / "a" / "b").string()));
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pkm::core
