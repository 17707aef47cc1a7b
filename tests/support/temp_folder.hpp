#pragma once
// Fresh temporary paths for tests: under the system's temporary directory, named
// "pkmfem-<tag>-<process id>-<n>" (n counts the calls of the process), so that the tests of
// one program, and programs that ctest runs side by side, never share one.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <string_view>

namespace pkm::testing {

/// A path nothing is at: whatever a previous run left there is removed.
inline std::filesystem::path fresh_temp_path(std::string_view tag) {
  static std::atomic<int> calls{0};
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() /
      ("pkmfem-" + std::string(tag) + "-" + std::to_string(::getpid()) + "-" + std::to_string(calls++));
  std::filesystem::remove_all(p);
  return p;
}

/// fresh_temp_path(tag), created as an empty folder.
inline std::filesystem::path fresh_temp_folder(std::string_view tag) {
  const std::filesystem::path p = fresh_temp_path(tag);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace pkm::testing
