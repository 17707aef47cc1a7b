// The `pkmfem` executable end to end: its conventions (--help, --json, --set, errors on
// stderr with a non-zero exit) on the shipped cases.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

namespace {

struct Run {
  int exit_code;
  std::string out;
};

// Runs pkmfem with `args`, capturing stdout (stderr too when `merge_stderr`).
Run run(const std::string& args, bool merge_stderr = false) {
  const std::string cmd = std::string(PKMFEM_BINARY) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = ::popen(cmd.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string shipped(const std::string& name) { return std::string(PKM_SOURCE_DIR) + "/cases/" + name; }

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "pose", "workspace", "analytic", "compare"}) {
    const auto r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << sub;
  }
  EXPECT_NE(run("pose --help").out.find("--set"), std::string::npos);
}

TEST(Cli, PoseJsonCarriesUnitsAndTheStateOfEveryLimb) {
  const auto r = run("pose " + shipped("config1_home.toml") + " --json");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["command"], "pose");
  EXPECT_EQ(j["result"]["configuration"], "I");
  ASSERT_EQ(j["result"]["limbs"].size(), 3U);
  // Home: both PrRS strokes zero, zc = sqrt(280^2 - 125^2) mm (D0 = 265 mm).
  EXPECT_NEAR(j["result"]["limbs"][0]["stroke_m"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["result"]["coordinates"]["zc_m"].get<double>(), std::sqrt(0.0784 - 0.015625), 1e-12);
  EXPECT_TRUE(j["result"]["within_limits"].get<bool>());
}

TEST(Cli, SetOverridesReachTheResult) {
  const auto r = run("pose " + shipped("config1_home.toml") + " --json --set pose.beta_deg=5");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["result"]["coordinates"]["beta_rad"].get<double>(), 5.0 * 3.14159265358979323846 / 180.0, 1e-15);
}

TEST(Cli, BadInputExitsNonZeroWithTheReasonOnStderr) {
  const auto bad_key = run("pose " + shipped("config1_home.toml") + " --set pose.bta_deg=5", true);
  EXPECT_EQ(bad_key.exit_code, 1);
  EXPECT_NE(bad_key.out.find("unknown key"), std::string::npos) << bad_key.out;
  const auto unreachable = run("pose " + shipped("config1_home.toml") + " --set pose.zc_mm=300", true);
  EXPECT_EQ(unreachable.exit_code, 1);
  EXPECT_NE(unreachable.out.find("limb 1"), std::string::npos) << unreachable.out;
  const auto missing = run("pose /nonexistent.toml", true);
  EXPECT_EQ(missing.exit_code, 2);  // usage: CLI11 checks that the case file exists
  EXPECT_NE(missing.out.find("/nonexistent.toml"), std::string::npos) << missing.out;
  const auto usage = run("pose", true);
  EXPECT_EQ(usage.exit_code, 2);
}

TEST(Cli, WorkspaceWritesCsvAndVtpAndReportsEveryLimit) {
  const auto dir = std::filesystem::temp_directory_path() / "pkmfem_cli_ws";
  std::filesystem::remove_all(dir);
  const auto r = run("workspace " + shipped("default.toml") + " --samples 20000 --configuration I --json --out " +
                     dir.string());
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& w = j["result"][0];
  EXPECT_EQ(w["samples"], 20000);
  std::size_t total = w["feasible"].get<std::size_t>();
  for (const auto& [k, v] : w["rejected"].items()) total += v.get<std::size_t>();
  EXPECT_EQ(total, 20000U);
  EXPECT_TRUE(std::filesystem::exists(dir / "workspace_configI.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "workspace_configI.vtp"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, CompareWritesTheReportAndVtkAndTheConsistentModelAgrees) {
  const auto dir = std::filesystem::temp_directory_path() / "pkmfem_cli_compare";
  std::filesystem::remove_all(dir);
  const auto r = run("compare " + shipped("config1_home.toml") +
                     " --model consistent --theory euler_bernoulli --json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["result"]["summary"]["all_agree"].get<bool>());
  EXPECT_LT(j["result"]["summary"]["max_relative_difference"].get<double>(), 1e-6);
  EXPECT_TRUE(j["result"]["fe"]["positive_definite"].get<bool>());
  EXPECT_EQ(j["result"]["assumption_chain"].size(), 6U);
  for (const char* f : {"leg.vtu", "leg_load_cases.pvd", "leg_Fx.vtu", "leg_Mz.vtu", "comparison.md",
                        "comparison.html", "comparison.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  std::filesystem::remove_all(dir);
}

TEST(Cli, CompareRejectsWhatItCannotDo) {
  const auto size = run("compare " + shipped("config1_home.toml") + " --fe solid --set fe.element_size_mm=0", true);
  EXPECT_EQ(size.exit_code, 1);
  EXPECT_NE(size.out.find("[fe] element_size_mm: value 0 mm out of range"), std::string::npos) << size.out;
  const auto limit = run("compare " + shipped("config1_home.toml") + " --set pose.zc_mm=150", true);
  EXPECT_EQ(limit.exit_code, 1);
  EXPECT_NE(limit.out.find("limb 1"), std::string::npos) << limit.out;
  EXPECT_NE(limit.out.find("--allow-limit-violations"), std::string::npos) << limit.out;
}

}  // namespace
