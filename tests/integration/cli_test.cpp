// The `pkmfem` executable end to end: its conventions (--help, --json, --set, errors on
// stderr with a non-zero exit) on the shipped cases.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/units.hpp"

#include "pkmfem_run.hpp"
#include "tests/support/temp_folder.hpp"

namespace {

using pkm::testing::Run;

Run run(const std::string& args, bool merge_stderr = false) {
  return pkm::testing::run_pkmfem(args, merge_stderr);
}

std::string shipped(const std::string& name) {
  return pkm::testing::shipped_case(name);
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "pose", "workspace", "analytic", "compare", "joints"}) {
    const auto r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << sub;
  }
  EXPECT_NE(run("pose --help").out.find("--set"), std::string::npos);
}

// The error root: every error of the user's making exits 1 with its kind named, never 3
// ("internal"). A Young's modulus of 0.5 Pa and a lead of 1e-300 mm are outside their ranges
// (input, naming the key); a servo of 1e-3 N m/rad is in range but makes the paper's series
// compliance of Eq. 43a negative (numerical, naming the file and the drive keys); an unknown
// key a case-file error (input); a folder that is no results store an io error.
TEST(Cli, TheUsersErrorsExitOneWithTheirKind) {
  const std::string out = pkm::testing::fresh_temp_path("cli-kinds").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"compare " + shipped("default.toml") + " --no-chain --set physical.youngs_modulus_pa=0.5 --out " + out,
       "pkmfem: input error: " + shipped("default.toml") + " (--set): [physical] youngs_modulus_pa: value 0.5 Pa"},
      {"compare " + shipped("default.toml") + " --no-chain --set physical.screw_lead_mm=1e-300 --out " + out,
       "pkmfem: input error: " + shipped("default.toml") + " (--set): [physical] screw_lead_mm: value 1e-300 mm"},
      {"analytic " + shipped("default.toml") + " --set physical.servo_torsional_stiffness_n_m_per_rad=1e-3",
       "pkmfem: numerical error: " + shipped("default.toml") + ": [physical]: limb 1: the series compliance"},
      {"pose " + shipped("default.toml") + " --set mechanism.bogus_mm=1", "pkmfem: input error: "},
      {"report " + out + "/not-a-store", "pkmfem: io error: "}};
  std::filesystem::create_directories(out + "/not-a-store");
  for (const auto& [args, prefix] : cases) {
    const auto r = run(args, true);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(prefix), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << args << "\n" << r.out;
  }
  std::filesystem::remove_all(out);
}

// --samples and --seed are the case's [workspace] keys: the same ranges as in a case file,
// and integers beyond 64 bits are refused, never wrapped.
TEST(Cli, WorkspaceOptionsShareTheCaseFileRanges) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--samples 0", "[workspace] samples: value 0 out of range [1, 1000000000]"},
      {"--samples 1000000001", "out of range [1, 1000000000]"},
      {"--samples 99999999999999999999", "outside the range of a 64-bit integer"},
      {"--seed -1", "[workspace] seed: value -1 out of range"},
      {"--seed 18446744073709551617", "outside the range of a 64-bit integer"}};
  for (const auto& [args, message] : bad) {
    const auto r = run("workspace " + shipped("default.toml") + " " + args, true);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  }
  const auto ok = run("workspace " + shipped("default.toml") + " --samples 1000 --seed 7 --json");
  ASSERT_EQ(ok.exit_code, 0);
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_EQ(j["result"][0]["samples"].get<std::int64_t>(), 1000);
  EXPECT_EQ(j["result"][0]["seed"].get<std::int64_t>(), 7);
  EXPECT_EQ(run("batch " + shipped("config1_subworkspace.toml") + " --out /tmp/never --max-poses 0").exit_code, 2);
}

// analytic at a pose outside the limits of Eqs. 12-14 (zc = 150 mm: limb 1's stroke 111 mm
// > 100 mm) is refused like compare; with --allow-limit-violations it runs and says so.
TEST(Cli, AnalyticSaysWhenThePoseBreaksALimit) {
  const std::string a = "analytic " + shipped("default.toml") + " --set pose.zc_mm=150";
  const auto refused = run(a, true);
  EXPECT_EQ(refused.exit_code, 1) << refused.out;
  EXPECT_NE(refused.out.find("pkmfem: pose error: " + shipped("default.toml") + ": [pose]: limb 1: stroke"),
            std::string::npos)
      << refused.out;
  EXPECT_NE(refused.out.find("--allow-limit-violations"), std::string::npos) << refused.out;
  const auto allowed = run(a + " --allow-limit-violations --json");
  ASSERT_EQ(allowed.exit_code, 0);
  const auto j = nlohmann::json::parse(allowed.out);
  EXPECT_FALSE(j["result"]["within_limits"].get<bool>());
  EXPECT_NE(j["result"]["limit_violation"].get<std::string>().find("limb 1"), std::string::npos);
  const auto home = nlohmann::json::parse(run("analytic " + shipped("default.toml") + " --json").out);
  EXPECT_TRUE(home["result"]["within_limits"].get<bool>());
}

// The shipped configuration-III home breaks limb 3's R-joint limit (170 deg > 165 deg) and says
// so in the case ([pose] allow_limit_violations): every command meant for it runs there, and
// each output names the violation and who allowed it; a mutant without that key is refused.
TEST(Cli, TheShippedConfigurationThreeHomeRunsAndSaysItBreaksALimit) {
  const auto c = run("compare " + shipped("config3_home.toml") + " --fe beam --no-chain", true);
  ASSERT_EQ(c.exit_code, 0) << c.out;
  EXPECT_NE(c.out.find("warning: OUTSIDE THE LIMITS: limb 3: R-joint angle 170.0"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("(allowed by [pose] allow_limit_violations = true in " + shipped("config3_home.toml")),
            std::string::npos)
      << c.out;
  const auto a = nlohmann::json::parse(run("analytic " + shipped("config3_home.toml") + " --json").out);
  EXPECT_FALSE(a["result"]["within_limits"].get<bool>());
  const auto refused =
      run("analytic " + shipped("config3_home.toml") + " --set pose.allow_limit_violations=false", true);
  EXPECT_EQ(refused.exit_code, 1) << refused.out;
  EXPECT_NE(refused.out.find("[pose] allow_limit_violations = true"), std::string::npos) << refused.out;
}

// A modulus of 1e-300 Pa would make K underflow to a singular matrix (trace(K^-1) infinite):
// refused where it enters, naming the key, its value and the range, never a printed "inf".
TEST(Cli, AnalyticNeverPrintsANonFiniteStiffness) {
  const auto r = run("analytic " + shipped("default.toml") + " --set physical.youngs_modulus_pa=1e-300", true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("pkmfem: input error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("youngs_modulus_pa"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("out of range [1000000, 10000000000000] Pa"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf\n"), std::string::npos) << r.out;
}

// An output folder that cannot be made (a file in its way) is an io error naming it, and
// `joints` says so before it spends minutes on the extraction.
TEST(Cli, AnOutputFolderThatCannotBeMadeIsAnIoError) {
  const std::string file = pkm::testing::fresh_temp_path("cli-blocker").string();
  std::ofstream(file) << "in the way\n";
  const auto r = run("joints " + shipped("joints_default.toml") + " --out " + file + "/k.toml", true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("pkmfem: io error: cannot create the folder " + file), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("meshing"), std::string::npos) << r.out;
  std::filesystem::remove(file);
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
  EXPECT_NEAR(j["result"]["coordinates"]["beta_rad"].get<double>(), 5.0 * pkm::core::kPi / 180.0, 1e-15);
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
  const auto dir = pkm::testing::fresh_temp_path("cli-workspace");
  const auto r =
      run("workspace " + shipped("default.toml") + " --samples 20000 --configuration I --json --out " + dir.string());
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
  const auto dir = pkm::testing::fresh_temp_path("cli-compare");
  const auto r = run("compare " + shipped("config1_home.toml") +
                     " --model consistent --theory euler_bernoulli --json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["result"]["summary"]["all_agree"].get<bool>());
  EXPECT_LT(j["result"]["summary"]["max_relative_difference"].get<double>(), 1e-6);
  EXPECT_TRUE(j["result"]["fe"]["positive_definite"].get<bool>());
  EXPECT_EQ(j["result"]["assumption_chain"].size(), 6U);
  for (const char* f : {"leg.vtu", "leg_load_cases.pvd", "leg_Fx.vtu", "leg_Mz.vtu", "comparison.md", "comparison.html",
                        "comparison.json"}) {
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

// A joint stiffness file written by hand (not by pkmfem's writer), one level.
std::string joint_stiffness_toml(double ksp, double krp) {
  std::string conv;
  for (const char* key : {"spherical_radial", "spherical_axial", "revolute_radial_along_link",
                          "revolute_radial_across_clevis", "revolute_axial"}) {
    conv += std::string("[convergence.") + key +
            "]\nelement_size_m = [0.0015]\ninterface_element_size_m = [0.0006]\ndofs = [1000]\n"
            "k_n_per_m = [1.0e8]\nmonotone = false\nextrapolated = false\nvalue_n_per_m = 1.0e8\n";
  }
  return "[file]\nformat = \"pkmfem-joint-stiffness\"\nversion = 1\n"
         "[ksp]\nvalue_n_per_m = " +
         std::to_string(ksp) +
         "\njoint = \"spherical\"\ndirection = \"axial\"\nvalue_source = \"finest\"\nmeaning = \"test\"\n"
         "[krp]\nvalue_n_per_m = " +
         std::to_string(krp) +
         "\njoint = \"revolute\"\ndirection = \"radial_along_link\"\nvalue_source = \"finest\"\nmeaning = \"test\"\n"
         "[model]\ninterface = \"bonded\"\nloading = \"test\"\nlevels = 1\nrefinement_ratio = 1.26\n"
         "[provenance]\ncase_file = \"x\"\ncase_fnv1a64 = \"0\"\npkmfem_version = \"0\"\n" +
         conv;
}

TEST(Cli, AnalyticAndCompareReadTheJointStiffnessFileOfTheCase) {
  const auto dir = pkm::testing::fresh_temp_folder("cli-joint-stiffness-file");
  std::ofstream(dir / "k.toml") << joint_stiffness_toml(4.0e8, 3.0e8);
  // The shipped home case with the two inline values replaced by the file key.
  std::ifstream in(shipped("config1_home.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string c = text.str();
  c.replace(c.find("s_joint_stiffness_n_per_m = 2.5e8"), 33, "joint_stiffness_file = \"k.toml\"");
  c.replace(c.find("r_joint_stiffness_n_per_m = 0.8e8"), 33, "");
  std::ofstream(dir / "case.toml") << c;
  const auto from_file = run("analytic " + (dir / "case.toml").string() + " --json");
  ASSERT_EQ(from_file.exit_code, 0);
  const auto inline_values = run("analytic " + shipped("config1_home.toml") +
                                 " --json --set physical.s_joint_stiffness_n_per_m=4.0e8"
                                 " --set physical.r_joint_stiffness_n_per_m=3.0e8");
  ASSERT_EQ(inline_values.exit_code, 0);
  const auto paper = run("analytic " + shipped("config1_home.toml") + " --json");
  const auto a = nlohmann::json::parse(from_file.out)["result"]["stiffness"];
  const auto b = nlohmann::json::parse(inline_values.out)["result"]["stiffness"];
  const auto p = nlohmann::json::parse(paper.out)["result"]["stiffness"];
  EXPECT_EQ(a, b);
  EXPECT_NE(a, p);
  // The leg FE model (beam) reads it too: compare runs and its analytic side is the same K.
  const auto cmp = run("compare " + (dir / "case.toml").string() + " --json --no-chain");
  ASSERT_EQ(cmp.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(cmp.out)["result"]["analytic"]["stiffness"], a);
  // Both the file and an inline value: exit 1 naming both keys.
  const auto both =
      run("analytic " + (dir / "case.toml").string() + " --set physical.r_joint_stiffness_n_per_m=1e8", true);
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.out.find("r_joint_stiffness_n_per_m"), std::string::npos) << both.out;
  EXPECT_NE(both.out.find("joint_stiffness_file"), std::string::npos) << both.out;
  std::ofstream(dir / "k.toml") << "[file]\nformat = \"pkmfem-joint-stiffness\"\nversion = 7\n";
  const auto version = run("analytic " + (dir / "case.toml").string(), true);
  EXPECT_EQ(version.exit_code, 1);
  EXPECT_NE(version.out.find("k.toml:3: [file] version: version 7 is not supported"), std::string::npos) << version.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, JointsRefusesBadKeysBeforeMeshing) {
  const auto bad =
      run("joints " + shipped("joints_default.toml") + " --set joints.spherical.ball_diameter_mm=-10", true);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("[joints.spherical] ball_diameter_mm: value -10 mm out of range"), std::string::npos)
      << bad.out;
  const auto unknown = run("joints " + shipped("joints_default.toml") + " --set joints.revolute.pin_mm=5", true);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.out.find("unknown key: "), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("(--set): [joints.revolute] pin_mm"), std::string::npos) << unknown.out;
  const auto cross =
      run("joints " + shipped("joints_default.toml") + " --set joints.spherical.housing_top_mm=4.5", true);
  EXPECT_EQ(cross.exit_code, 1);
  EXPECT_NE(cross.out.find("[joints.spherical]: SphericalJointOptions"), std::string::npos) << cross.out;
  const auto levels = run("joints " + shipped("joints_default.toml") + " --levels 0", true);
  EXPECT_EQ(levels.exit_code, 2);
}

}  // namespace
