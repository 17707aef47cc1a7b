// `pkmfem compare` with the joints as their contact tangents (slow: coarse joints meshed and
// solved in contact). The tangents are stored in the superelement folder and read back by the
// next process with the same stiffness to the last bit; a stored file that is not the key's is
// recomputed and replaced; a preload the contact cannot carry is an input error naming the keys.
// `pkmfem joints` with a contact interface writes the tangents of both link loads into the joint
// stiffness file, and a case that takes them from there has the leg of a case that computes them
// from the same [joints].
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "pkmfem_run.hpp"
#include "tests/support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> tangent_files(const std::string& folder) {
  std::vector<fs::path> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().rfind("contact-tangents-", 0) == 0 && e.path().extension() == ".txt")
      files.push_back(e.path());  // not the lock beside it
  return files;
}

TEST(ContactJointsCli, TheTangentsAreStoredInTheCacheFolderAndReadBackBitForBit) {
  const std::string cache = pkm::testing::fresh_temp_path("contact-cli-cache").string();
  const std::string out = pkm::testing::fresh_temp_path("contact-cli-out").string();
  const std::string args = "compare " + pkm::testing::shipped_case("default.toml") +
                           " --no-chain --set 'fe.joint_springs=\"contact_tangent_solids\"' --set "
                           "joints.mesh.element_size_mm=3 --set joints.mesh.interface_element_size_mm=1.5 "
                           "--superelement-cache " +
                           cache + " --out " + out;
  auto stiffness = [&] { return nlohmann::json::parse(read_text(out + "/comparison.json"))["fe"]["stiffness"]; };

  const auto first = pkm::testing::run_pkmfem(args, true);
  ASSERT_EQ(first.exit_code, 0) << first.out;
  EXPECT_NE(first.out.find("computed the joints' contact tangents"), std::string::npos) << first.out;
  const auto files = tangent_files(cache);
  ASSERT_EQ(files.size(), 1u);
  const auto computed = stiffness();

  const auto second = pkm::testing::run_pkmfem(args, true);
  ASSERT_EQ(second.exit_code, 0) << second.out;
  EXPECT_NE(second.out.find("read the joints' contact tangents from " + files[0].string()), std::string::npos)
      << second.out;
  EXPECT_EQ(stiffness(), computed);

  // Another key in the file (a file of another pkmfem, or a hash collision): recomputed.
  std::string text = read_text(files[0].string());
  const auto key_end = text.find('\n', text.find('\n') + 1);
  text.replace(text.find('\n') + 1, key_end - text.find('\n') - 1, "another key");
  std::ofstream(files[0]) << text;
  const auto third = pkm::testing::run_pkmfem(args, true);
  ASSERT_EQ(third.exit_code, 0) << third.out;
  EXPECT_NE(third.out.find("computed the joints' contact tangents"), std::string::npos) << third.out;
  EXPECT_EQ(stiffness(), computed);
  EXPECT_EQ(read_text(files[0].string()).find("another key"), std::string::npos);

  // A ball pulled out of an open socket: the case's error, naming the keys and values.
  const auto open = pkm::testing::run_pkmfem(
      args + " --set joints.spherical.housing_top_mm=-1 --set 'fe.joint_contact_link_load=\"tension\"'", true);
  EXPECT_EQ(open.exit_code, 1) << open.out;
  EXPECT_NE(open.out.find("pkmfem: input error:"), std::string::npos) << open.out;
  EXPECT_NE(open.out.find("[fe] joint_springs = \"contact_tangent_solids\": the S joint's contact tangent with "
                          "[joints.contact] preload_n = 250 N"),
            std::string::npos)
      << open.out;
  EXPECT_NE(open.out.find("joint_contact_link_load = \"tension\""), std::string::npos) << open.out;
  fs::remove_all(cache);
  fs::remove_all(out);
}

// The coarse default joints in contact, level 0: the tangents in the joint stiffness file.
TEST(ContactJointsCli, TheJointsCommandWritesTheTangentsAndTheLegTakesThemFromTheFile) {
  const fs::path dir = pkm::testing::fresh_temp_folder("contact-joints-file");
  const std::string coarse =
      " --set joints.mesh.element_size_mm=3 --set joints.mesh.interface_element_size_mm=1.5 --set "
      "'joints.contact.interface=\"contact\"'";
  const auto joints = pkm::testing::run_pkmfem(
      "joints " + pkm::testing::shipped_case("default.toml") + " --levels 1 --json" + coarse + " --out " +
      (dir / "joint_stiffness.toml").string() + " --vtk " + (dir / "vtk").string());
  ASSERT_EQ(joints.exit_code, 0) << joints.out;
  const auto result = nlohmann::json::parse(joints.out)["result"];
  for (const auto& j : result["contact"]["joints"]) {
    ASSERT_EQ(j["contact_tangents"].size(), 2u) << j.dump();
    const auto &compression = j["contact_tangents"][0], &tension = j["contact_tangents"][1];
    EXPECT_EQ(compression["link_load"], "compression");
    EXPECT_EQ(tension["link_load"], "tension");
    ASSERT_TRUE(compression["ok"].get<bool>()) << compression.dump();
    ASSERT_TRUE(tension["ok"].get<bool>()) << tension.dump();
    // Along the link (z), the joints bear on less in tension: the ball on the socket's rim above
    // its equator, the pin on the far side of the eye bore across its clearance.
    const double kc = compression["stiffness"][2][2].get<double>(), kt = tension["stiffness"][2][2].get<double>();
    std::printf("%s joint along the link: tangent %.4e N/m in compression, %.4e in tension\n",
                j["joint"].get<std::string>().c_str(), kc, kt);
    EXPECT_LT(kt, kc);
    const std::string name = j["joint"].get<std::string>();
    const std::vector<std::string> files =
        name == "spherical"
            ? std::vector<std::string>{"spherical_joint_tangent_compression.vtu", "spherical_joint_tangent_tension.vtu"}
            : std::vector<std::string>{"revolute_joint_tangent_compression.vtu", "revolute_joint_tangent_tension.vtu"};
    for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / "vtk" / f)) << f;
  }
  const std::string file_text = read_text((dir / "joint_stiffness.toml").string());
  for (const char* table : {"[contact_tangents.spherical_compression]", "[contact_tangents.spherical_tension]",
                            "[contact_tangents.revolute_compression]", "[contact_tangents.revolute_tension]"})
    EXPECT_NE(file_text.find(table), std::string::npos) << table;

  // The default case beside the file, taking Ksp, Krp and the tension tangents from it.
  std::string case_text = read_text(pkm::testing::shipped_case("default.toml"));
  for (const char* key : {"s_joint_stiffness_n_per_m", "r_joint_stiffness_n_per_m"}) {
    const auto at = case_text.find(std::string("\n") + key);
    ASSERT_NE(at, std::string::npos) << key;
    case_text.erase(at + 1, case_text.find('\n', at + 1) - at);
  }
  const auto physical = case_text.find("[physical]");
  ASSERT_NE(physical, std::string::npos);
  case_text.insert(case_text.find('\n', physical) + 1, "joint_stiffness_file = \"joint_stiffness.toml\"\n");
  std::ofstream(dir / "case.toml") << case_text;
  const std::string tension =
      " --no-chain --set 'fe.joint_springs=\"contact_tangent_solids\"' --set "
      "'fe.joint_contact_link_load=\"tension\"'";
  const auto from_file = pkm::testing::run_pkmfem("compare " + (dir / "case.toml").string() + tension +
                                                  " --set 'fe.joint_matrices=\"joint_stiffness_file\"' --out " +
                                                  (dir / "from_file").string());
  ASSERT_EQ(from_file.exit_code, 0) << from_file.out;
  const auto computed = pkm::testing::run_pkmfem("compare " + pkm::testing::shipped_case("default.toml") + tension +
                                                 coarse + " --superelement-cache " + (dir / "cache").string() +
                                                 " --out " + (dir / "computed").string());
  ASSERT_EQ(computed.exit_code, 0) << computed.out;
  auto stiffness = [&](const char* out) {
    return nlohmann::json::parse(read_text((dir / out / "comparison.json").string()))["fe"]["stiffness"];
  };
  EXPECT_EQ(stiffness("from_file"), stiffness("computed"));
  EXPECT_NE(from_file.out.find("matrices from the joint stiffness file"), std::string::npos) << from_file.out;
  fs::remove_all(dir);
}

}  // namespace
