// Case files: the shipped cases load; every kind of bad input is rejected with a message
// naming file, line, key and value; --set overrides work and are validated like the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "core/units.hpp"
#include "geometry/forward_kinematics.hpp"

namespace pkm::casefile {
namespace {

std::string shipped(const std::string& name) {
  return std::string(PKM_SOURCE_DIR) + "/cases/" + name;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error message of parsing `text`, or "" when it parses.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)parse_case(text, "test.toml", overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

// Line number (1-based) of the first line of `text` containing `needle`.
int line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find(needle) != std::string::npos) return n;
  }
  return -1;
}

TEST(CaseFile, ShippedCasesLoadWithTable1InSI) {
  for (const char* name : {"config1_home.toml", "config3_home.toml", "default.toml"}) {
    const auto c = load_case(shipped(name));
    EXPECT_DOUBLE_EQ(c.mechanism.platform_side_m, 0.280) << name;
    EXPECT_DOUBLE_EQ(c.mechanism.link_length_prps_config3_m, 0.357) << name;
    EXPECT_NEAR(c.mechanism.s_joint_max_rad, 165.0 * core::kPi / 180.0, 1e-15) << name;
    EXPECT_EQ(c.workspace.samples, 300000U) << name;
  }
  const auto c1 = load_case(shipped("config1_home.toml"));
  EXPECT_EQ(c1.pose.configuration, geometry::Configuration::I);
  EXPECT_FALSE(c1.pose.q[2].has_value());  // zc = "home"
  const auto q = resolve_pose(c1);
  EXPECT_NEAR(q.q[2], std::sqrt(0.280 * 0.280 - 0.125 * 0.125), 1e-15);  // D0 = 265 mm
  const auto c3 = load_case(shipped("config3_home.toml"));
  EXPECT_EQ(c3.pose.kind, PoseSpec::Kind::strokes);
  EXPECT_DOUBLE_EQ(c3.pose.strokes_m[2], 0.150);
}

TEST(CaseFile, SetOverridesAnyKeyWithUnitsConverted) {
  const auto c = load_case(shipped("config1_home.toml"), {"pose.beta_deg=5", "mechanism.dc_mm=42.5"});
  ASSERT_TRUE(c.pose.q[1].has_value());
  EXPECT_NEAR(*c.pose.q[1], 5.0 * core::kPi / 180.0, 1e-16);
  EXPECT_DOUBLE_EQ(c.mechanism.dc_m, 0.0425);
  // A bare word is taken as a string; arrays use TOML syntax.
  const auto c3 =
      load_case(shipped("config3_home.toml"), {"pose.configuration=III", "pose.strokes_mm=[125, 121, 140]"});
  EXPECT_EQ(c3.pose.configuration, geometry::Configuration::III);
  EXPECT_DOUBLE_EQ(c3.pose.strokes_m[0], 0.125);
  EXPECT_DOUBLE_EQ(c3.pose.strokes_m[2], 0.140);
  // A quoted component of the key holds what a bare one cannot: a space, a dot.
  const auto cj =
      load_case(shipped("config1_home.toml"),
                {"sensitivity.uncertain.\"R E_eye\"={normal=[2.03e11, 0.03e11]}",
                 "sensitivity.uncertain.'joints.spherical.stud_youngs_modulus_pa'={interval=[2.0e11, 2.1e11]}"});
  ASSERT_TRUE(cj.uncertainty.has_value());
  ASSERT_EQ(cj.uncertainty->inputs.size(), 2u);
  std::vector<std::string> keys;
  for (const auto& in : cj.uncertainty->inputs) keys.emplace_back(in.key());
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"joints.revolute.eye_youngs_modulus_pa",
                                            "joints.spherical.stud_youngs_modulus_pa"}));
}

TEST(CaseFile, UnknownKeyNamesFileLineAndKey) {
  const std::string text = replace(read(shipped("config1_home.toml")), "dc_mm = 40.0", "dc_mm = 40.0\nd_c_mm = 40.0");
  const std::string m = error_of(text);
  const std::string expected = "test.toml:" + std::to_string(line_of(text, "d_c_mm")) + ": [mechanism] d_c_mm";
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find(expected), std::string::npos) << m;
}

TEST(CaseFile, MissingKeyIsNamed) {
  const std::string text = replace(read(shipped("config1_home.toml")), "end_link_mm = 180.0", "");
  const std::string m = error_of(text);
  EXPECT_NE(m.find("[mechanism] end_link_mm: missing required key"), std::string::npos) << m;
}

TEST(CaseFile, WrongTypeNamesTheValue) {
  const std::string text =
      replace(read(shipped("config1_home.toml")), "platform_side_mm = 280.0", "platform_side_mm = \"280\"");
  const std::string m = error_of(text);
  EXPECT_NE(m.find("test.toml:" + std::to_string(line_of(text, "platform_side_mm")) + ": [mechanism] platform_side_mm"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("expected a number, got a string \"280\""), std::string::npos) << m;
}

TEST(CaseFile, OutOfRangeValueNamesValueAndRange) {
  const std::string m = error_of(read(shipped("config1_home.toml")), {"pose.beta_deg=270"});
  EXPECT_NE(m.find("[pose] beta_deg"), std::string::npos) << m;
  EXPECT_NE(m.find("value 270 deg out of range [-180, 180] deg"), std::string::npos) << m;
  const std::string m2 = error_of(read(shipped("config1_home.toml")), {"mechanism.link_length_prrs_mm=-3"});
  EXPECT_NE(m2.find("link_length_prrs_mm"), std::string::npos) << m2;
  EXPECT_NE(m2.find("-3"), std::string::npos) << m2;
}

TEST(CaseFile, InconsistentMechanismIsRejected) {
  const std::string m = error_of(read(shipped("config1_home.toml")), {"mechanism.segment_end_mm=100"});
  EXPECT_NE(m.find("Sd1 + Sd2 + Sd3"), std::string::npos) << m;
}

TEST(CaseFile, BadOverridesAreErrorsThatSayTheyCameFromSet) {
  const std::string base = read(shipped("config1_home.toml"));
  EXPECT_NE(error_of(base, {"pose.beta_deg"}).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of(base, {"pose..beta_deg=5"}).find("empty component in key \"pose..beta_deg\""), std::string::npos);
  EXPECT_NE(error_of(base, {"sensitivity.uncertain.\"R E_eye={normal=[2e11, 1e9]}"}).find("is not closed"),
            std::string::npos);
  const std::string m = error_of(base, {"pose.bta_deg=5"});
  EXPECT_NE(m.find("(--set): [pose] bta_deg"), std::string::npos) << m;
  EXPECT_NE(error_of(base, {"pose.configuration=IV"}).find("\"IV\" is not one of: I, III"), std::string::npos);
}

// The contact tangents' preload sign is a name; taking the tangents from a joint stiffness file
// needs the file.
TEST(CaseFile, TheJointContactTangentsKeysAreCheckedWhereTheyEnter) {
  const std::string base = read(shipped("config1_home.toml"));
  const CaseFile c = parse_case(
      base, "test.toml", {"fe.joint_springs=\"contact_tangent_solids\"", "fe.joint_contact_link_load=\"tension\""});
  EXPECT_EQ(c.fe.joint_springs, mesh::JointRepresentation::contact_tangent_solids);
  EXPECT_EQ(c.fe.joint_contact_link_load, mesh::LinkLoad::tension);
  EXPECT_NE(describe(c.fe).find("contact_tangent_solids (preloaded with the link in tension)"), std::string::npos)
      << describe(c.fe);
  const std::string sideways = error_of(base, {"fe.joint_contact_link_load=\"sideways\""});
  EXPECT_NE(sideways.find("[fe] joint_contact_link_load"), std::string::npos) << sideways;
  EXPECT_NE(sideways.find("\"sideways\" is not one of: compression, tension"), std::string::npos) << sideways;
  const std::string from_file =
      error_of(base, {"fe.joint_springs=\"contact_tangent_solids\"", "fe.joint_matrices=\"joint_stiffness_file\""});
  EXPECT_NE(from_file.find("test.toml: [fe] joint_matrices = \"joint_stiffness_file\""), std::string::npos)
      << from_file;
  EXPECT_NE(from_file.find("needs [physical] joint_stiffness_file"), std::string::npos) << from_file;
}

TEST(CaseFile, SyntaxErrorGivesTheLine) {
  const std::string text = replace(read(shipped("config1_home.toml")), "seed = 1", "seed = = 1");
  const std::string m = error_of(text);
  EXPECT_NE(m.find("test.toml:" + std::to_string(line_of(text, "seed = = 1")) + ":"), std::string::npos) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST(CaseFile, PoseSpecificationsAreExclusiveAndPerConfiguration) {
  const std::string base = read(shipped("config1_home.toml"));
  EXPECT_NE(error_of(base, {"pose.gamma_deg=1"}).find("other configuration"), std::string::npos);
  EXPECT_NE(error_of(base, {"pose.strokes_mm=[0, 0, 50]"}).find("either strokes_mm or the pose coordinates"),
            std::string::npos);
  EXPECT_NE(error_of(base, {"pose.zc_mm=\"hom\""}).find("expected a number or \"home\""), std::string::npos);
}

TEST(CaseFile, MissingFileIsNamed) {
  try {
    (void)load_case("/nonexistent/case.toml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.toml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace pkm::casefile
