#pragma once
// Running the built pkmfem program from a test (PKMFEM_BINARY, set by pkm_add_test's
// RUNS_PKMFEM) and capturing what it prints, and the shipped cases by name.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pkm::testing {

struct Run {
  int exit_code;    ///< the program's exit status; -1 when it did not exit normally
  std::string out;  ///< stdout, and stderr too when asked
};

/// Runs `pkmfem ARGS` through the shell (ARGS may quote), stderr merged into out or discarded.
inline Run run_pkmfem(const std::string& args, bool merge_stderr = false) {
  const std::string cmd = std::string(PKMFEM_BINARY) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = ::popen(cmd.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  std::string out;
  if (pipe == nullptr) return {-1, out};
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// The path of a shipped case file, cases/NAME.
inline std::string shipped_case(const std::string& name) {
  return std::string(PKM_SOURCE_DIR) + "/cases/" + name;
}

}  // namespace pkm::testing
