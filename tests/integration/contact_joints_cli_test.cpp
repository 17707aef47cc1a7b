// `pkmfem compare` with the joints as their contact tangents (slow: coarse joints meshed and
// solved in contact). The tangents are stored in the superelement folder and read back by the
// next process with the same stiffness to the last bit; a stored file that is not the key's is
// recomputed and replaced; a preload the contact cannot carry is an input error naming the keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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
    if (e.path().filename().string().rfind("contact-tangents-", 0) == 0) files.push_back(e.path());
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

}  // namespace
