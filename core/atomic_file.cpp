#include "core/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace pkm::core {

std::string temporary_path_for(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

void commit_temporary(const std::string& temporary_path, const std::string& path) {
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary_path.c_str());
    throw Error(ErrorKind::io, "cannot write " + path + " (rename of " + temporary_path + " failed): " + why);
  }
}

void create_folders(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw Error(ErrorKind::io, "cannot create the folder " + path + ": " + ec.message());
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) throw Error(ErrorKind::io, "cannot write " + path + ": cannot create its folder: " + ec.message());
  }
  const std::string tmp = temporary_path_for(path);
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::io, "cannot write " + path + ": " + std::strerror(errno));
    errno = 0;
    try {
      write(out);
    } catch (...) {  // the writer's own error: no half-written temporary is left behind
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    // A full disk fails the stream inside write() (a buffer overflow writing out), which is
    // when errno holds the reason (ENOSPC); after that, at the flush.
    int err = out ? 0 : errno;
    if (out) {
      errno = 0;
      out.flush();
      err = errno;
    }
    if (!out) {
      std::remove(tmp.c_str());
      throw Error(ErrorKind::io, "cannot write " + path + ": " + (err != 0 ? std::strerror(err) : "the stream failed"));
    }
    errno = 0;
    out.close();
    if (out.fail()) {
      err = errno;
      std::remove(tmp.c_str());
      throw Error(ErrorKind::io,
                  "cannot write " + path + ": " + (err != 0 ? std::strerror(err) : "closing the file failed"));
    }
  }
  commit_temporary(tmp, path);
}

}  // namespace pkm::core
