#pragma once
// An exclusive advisory lock (flock) on "<file>.lock" for as long as the object lives, so that of
// several processes that would compute one stored result (MPI ranks, concurrent batches), one
// computes and writes it and the others, waiting, then read its file. The lock file is left in
// place (removing it would let a waiting process lock a file another has already replaced). A
// folder that cannot hold the lock file leaves the object unlocked: that only costs duplicate
// work, as the results are written atomically.
#include <string>

namespace pkm::core {

class FileLock {
 public:
  /// Blocks until the lock on "<file>.lock" is held; an empty `file` takes no lock.
  explicit FileLock(const std::string& file);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  [[nodiscard]] bool held() const noexcept { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace pkm::core
