// The [joints] case section, the joint stiffness file and [physical] joint_stiffness_file:
// defaults are the C++ defaults, keys convert to SI, every bad input names its key; the
// file round-trips; the analytic K computed through the file equals the K computed with
// the same numbers written inline (a separate path: parse_physical's inline keys).
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analytic/component_stiffness.hpp"
#include "analytic/stiffness_model.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "core/units.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "joints/joint_k10_change.hpp"
#include "tests/support/temp_folder.hpp"

namespace pkm::joints {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string home_case() {
  return read(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

std::string error_of(const std::string& text, const std::string& origin = "test.toml") {
  try {
    (void)casefile::parse_case(text, origin);
  } catch (const casefile::CaseError& e) {
    return e.what();
  }
  return "";
}

// A temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path = pkm::testing::fresh_temp_folder(std::string("joint-case-") +
                                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ~TempDir() { fs::remove_all(path); }
};

casefile::JointStiffnessFile sample_file() {
  casefile::JointStiffnessFile f;
  f.ksp = {3.25e8, mesh::JointDirection::spherical_axial, casefile::ValueSource::richardson,
           "S joint \"along\" the link"};
  f.krp = {1.5e8, mesh::JointDirection::revolute_radial_along_link, casefile::ValueSource::finest,
           "R joint along the link"};
  f.loading = "bonded";
  f.levels = 3;
  f.refinement_ratio = 1.2599210498948732;
  f.case_file = "cases/x.toml";
  f.case_fnv1a64 = casefile::fnv1a64_hex("abc");
  f.case_overrides = "joints.levels=2 joints.spherical.ball_diameter_mm=11";
  f.pkmfem_version = "0.1.0";
  for (const auto d : casefile::joint_direction_keys()) {
    casefile::JointDirectionConvergence c;
    c.direction = d;
    c.element_size_m = {1.5e-3, 1.19e-3, 0.945e-3};
    c.interface_element_size_m = {0.6e-3, 0.476e-3, 0.378e-3};
    c.dofs = {57144, 110000, 220000};
    c.k_n_per_m = {2.1e7, 2.05e7, 2.03e7};
    c.monotone = std::string(mesh::name(d)) != "axial";
    c.observed_order = 2.1;
    c.extrapolated = c.monotone;
    c.extrapolated_n_per_m = c.monotone ? 2.0e7 : 2.03e7;
    f.convergence.push_back(c);
  }
  for (const auto joint : {mesh::JointType::spherical, mesh::JointType::revolute}) {
    casefile::JointMatrixRecord m;
    m.joint = joint;
    m.level = 2;
    m.dofs = 220000;
    m.frame = std::string("the ") + mesh::name(joint) + " joint's frame";
    m.freedoms = casefile::joint_freedom_names(joint);
    m.relative_angle_deg = m.joint == mesh::JointType::revolute ? 12.5 : 0.0;
    m.stiffness.assign(36, 0.0);
    const bool s = m.joint == mesh::JointType::spherical;
    for (int i = 0; i < (s ? 3 : 6); ++i)
      m.stiffness[static_cast<std::size_t>(7 * i)] = i < 3 ? 5.0e8 + 1e7 * i : 6.4e3;
    if (!s) m.stiffness[6 * 4 + 4] = 0.0;                               // ry free
    m.stiffness[6 * 1 + 3] = m.stiffness[6 * 3 + 1] = s ? 0.0 : 7.5e5;  // uy-rx
    m.stiffness[6 * 0 + 1] = m.stiffness[6 * 1 + 0] = -1.25e6;
    f.matrices.push_back(m);
  }
  return f;
}

TEST(JointsSection, DefaultsAreTheCppDefaultsAndKeysConvertToSi) {
  const auto c = casefile::parse_case(home_case(), "test.toml");
  const mesh::SphericalJointOptions s;
  EXPECT_EQ(c.joints.spherical.ball_diameter_m, s.ball_diameter_m);
  EXPECT_EQ(c.joints.spherical.housing_top_m, s.housing_top_m);
  EXPECT_EQ(c.joints.revolute.axial_gap_m, mesh::RevoluteJointOptions{}.axial_gap_m);
  EXPECT_EQ(c.joints.spherical.mesh.element_size_m, mesh::JointMeshOptions{}.element_size_m);
  EXPECT_EQ(c.joints.levels, 3);
  EXPECT_EQ(c.joints.ksp_direction, mesh::JointDirection::spherical_axial);

  const auto d = casefile::parse_case(home_case() + R"(
[joints]
levels = 2
refinement_ratio = 1.5
ksp_direction = "radial"
[joints.mesh]
element_size_mm = 2.0
interface_element_size_mm = 1.0
interface_refinement_distance_mm = 3.0
[joints.spherical]
ball_diameter_mm = 12.0
housing_top_mm = -1.0
housing_youngs_modulus_pa = 7.0e10
housing_poisson_ratio = 0.33
[joints.revolute]
pin_diameter_mm = 6.0
clevis_youngs_modulus_pa = 1.1e11
)",
                                      "test.toml");
  EXPECT_EQ(d.joints.levels, 2);
  EXPECT_EQ(d.joints.refinement_ratio, 1.5);
  EXPECT_EQ(d.joints.ksp_direction, mesh::JointDirection::spherical_radial);
  EXPECT_DOUBLE_EQ(d.joints.spherical.mesh.element_size_m, 2.0e-3);
  EXPECT_DOUBLE_EQ(d.joints.revolute.mesh.interface_element_size_m, 1.0e-3);
  EXPECT_DOUBLE_EQ(d.joints.revolute.mesh.interface_refinement_distance_m, 3.0e-3);
  EXPECT_DOUBLE_EQ(d.joints.spherical.ball_diameter_m, 12.0e-3);
  EXPECT_DOUBLE_EQ(d.joints.spherical.housing_top_m, -1.0e-3);
  EXPECT_EQ(d.joints.spherical.housing_material.youngs_modulus_pa, 7.0e10);
  EXPECT_EQ(d.joints.spherical.housing_material.poisson_ratio, 0.33);
  EXPECT_EQ(d.joints.spherical.stud_material.youngs_modulus_pa, 210.0e9);
  EXPECT_DOUBLE_EQ(d.joints.revolute.pin_diameter_m, 6.0e-3);
  EXPECT_EQ(d.joints.revolute.clevis_material.youngs_modulus_pa, 1.1e11);
  // Level 2 divides both sizes by 1.5^2 and keeps the refinement distance.
  const auto l2 = casefile::revolute_at_level(d.joints, 2);
  EXPECT_DOUBLE_EQ(l2.mesh.element_size_m, 2.0e-3 / 2.25);
  EXPECT_DOUBLE_EQ(l2.mesh.interface_element_size_m, 1.0e-3 / 2.25);
  EXPECT_DOUBLE_EQ(l2.mesh.interface_refinement_distance_m, 3.0e-3);
  EXPECT_EQ(l2.mesh.uniform_splits, 0);
  // refinement = "split": level i is the level-0 mesh split i times, the ratio 2.
  const auto split = casefile::parse_case(home_case() + "\n[joints]\nrefinement = \"split\"\n", "test.toml");
  EXPECT_EQ(split.joints.refinement_ratio, 2.0);
  const auto s2 = casefile::spherical_at_level(split.joints, 2);
  EXPECT_EQ(s2.mesh.uniform_splits, 2);
  EXPECT_DOUBLE_EQ(s2.mesh.element_size_m, mesh::JointMeshOptions{}.element_size_m);
  EXPECT_DOUBLE_EQ(s2.mesh.effective_interface_element_size_m(), mesh::JointMeshOptions{}.interface_element_size_m / 4);
}

TEST(JointsSection, BadInputNamesTheKeyAndTheValue) {
  const std::string base = home_case();
  auto err = [&](const std::string& extra) { return error_of(base + extra); };
  std::string e = err("[joints.spherical]\nball_diameter_mm = -10\n");
  EXPECT_NE(e.find("[joints.spherical] ball_diameter_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("-10"), std::string::npos) << e;
  e = err("[joints.revolute]\npin_diamter_mm = 5\n");
  EXPECT_NE(e.find("[joints.revolute] pin_diamter_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  e = err("[joints.revolute]\nclevis_angle_deg = 120\n");
  EXPECT_NE(e.find("[joints.revolute] clevis_angle_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("120"), std::string::npos) << e;
  EXPECT_NEAR(casefile::parse_case(base + "[joints.revolute]\nclevis_angle_deg = -12\n", "test.toml")
                  .joints.revolute.clevis_angle_rad,
              -12.0 * core::kPi / 180.0, 1e-15);
  e = err("[joints.spherical]\nhousing_tilt_deg = 60\n");
  EXPECT_NE(e.find("[joints.spherical] housing_tilt_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("60"), std::string::npos) << e;
  // 30 deg is in range, but the default socket's rim then cuts the neck (the limit is ~23 deg).
  e = err("[joints.spherical]\nhousing_tilt_deg = 30\n");
  EXPECT_NE(e.find("does not clear the neck"), std::string::npos) << e;
  EXPECT_NEAR(casefile::parse_case(base + "[joints.spherical]\nhousing_tilt_deg = -12\n", "test.toml")
                  .joints.spherical.housing_tilt_rad,
              -12.0 * core::kPi / 180.0, 1e-15);
  e = err("[joints.revolute]\npin_poisson_ratio = 0.5\n");
  EXPECT_NE(e.find("[joints.revolute] pin_poisson_ratio"), std::string::npos) << e;
  e = err("[joints]\nlevels = 9\n");
  EXPECT_NE(e.find("[joints] levels"), std::string::npos) << e;
  e = err("[joints]\nrefinement = \"split\"\nrefinement_ratio = 1.5\n");
  EXPECT_NE(e.find("[joints] refinement_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("the ratio is 2"), std::string::npos) << e;
  e = err("[joints]\nrefinement = \"split\"\nlevels = 6\n");
  EXPECT_NE(e.find("[joints] levels"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 5 levels"), std::string::npos) << e;
  EXPECT_EQ(err("[joints]\nrefinement = \"split\"\n[joints.contact]\nlevel = 3\nlevels = 2\n"),
            "");  // level 4: allowed
  e = err("[joints]\nrefinement = \"split\"\n[joints.contact]\nlevel = 4\nlevels = 2\n");
  EXPECT_NE(e.find("reach level 5"), std::string::npos) << e;
  EXPECT_NE(e.find("at most level 4"), std::string::npos) << e;
  e = err("[joints]\nrefinement = \"bisect\"\n");
  EXPECT_NE(e.find("[joints] refinement"), std::string::npos) << e;
  e = err("[joints]\nksp_direction = \"sideways\"\n");
  EXPECT_NE(e.find("[joints] ksp_direction: value \"sideways\" is not one of: axial, radial"), std::string::npos) << e;
  e = err("[joints]\nkrp_direction = \"radial\"\n");  // an S joint's direction
  EXPECT_NE(e.find("is not one of: radial_along_link, radial_across_clevis, axial"), std::string::npos) << e;
  e = err("[joints.mesh]\ninterface_element_size_mm = 3.0\n");
  EXPECT_NE(e.find("[joints.mesh] interface_element_size_mm"), std::string::npos) << e;
  // A cross-key condition of mesh::validate: the neck wider than the ball.
  e = err("[joints.spherical]\nneck_diameter_mm = 11.0\n");
  EXPECT_NE(e.find("[joints.spherical]"), std::string::npos) << e;
  EXPECT_NE(e.find("d_neck=0.011"), std::string::npos) << e;
}

TEST(JointStiffnessFile, RoundTripKeepsEveryValue) {
  TempDir dir;
  const auto f = sample_file();
  const std::string path = (dir.path / "k.toml").string();
  casefile::write_joint_stiffness_file(path, f);
  const auto g = casefile::read_joint_stiffness_file(path);
  EXPECT_EQ(g.ksp.value_n_per_m, f.ksp.value_n_per_m);
  EXPECT_EQ(g.ksp.meaning, f.ksp.meaning);
  EXPECT_EQ(g.krp.value_n_per_m, f.krp.value_n_per_m);
  EXPECT_EQ(g.krp.value_source, casefile::ValueSource::finest);
  EXPECT_EQ(g.refinement_ratio, f.refinement_ratio);
  EXPECT_EQ(g.case_fnv1a64, f.case_fnv1a64);
  EXPECT_EQ(g.case_overrides, f.case_overrides);
  ASSERT_EQ(g.convergence.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(g.convergence[i].k_n_per_m, f.convergence[i].k_n_per_m);
    EXPECT_EQ(g.convergence[i].dofs, f.convergence[i].dofs);
    EXPECT_EQ(g.convergence[i].monotone, f.convergence[i].monotone);
    EXPECT_EQ(g.convergence[i].extrapolated, f.convergence[i].extrapolated);
    EXPECT_EQ(g.convergence[i].observed_order, f.convergence[i].monotone ? f.convergence[i].observed_order : 0.0);
    EXPECT_EQ(g.convergence[i].extrapolated_n_per_m, f.convergence[i].extrapolated_n_per_m);
  }
  ASSERT_EQ(g.matrices.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(g.matrices[i].joint, f.matrices[i].joint);
    EXPECT_EQ(g.matrices[i].freedoms, f.matrices[i].freedoms);
    EXPECT_EQ(g.matrices[i].frame, f.matrices[i].frame);
    EXPECT_EQ(g.matrices[i].level, 2);
    EXPECT_EQ(g.matrices[i].dofs, 220000);
    EXPECT_EQ(g.matrices[i].stiffness, f.matrices[i].stiffness);
    EXPECT_EQ(g.matrices[i].relative_angle_deg, f.matrices[i].relative_angle_deg);
  }
  // FNV-1a-64 test vectors (the published offset basis and the value for "a").
  EXPECT_EQ(casefile::fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(casefile::fnv1a64_hex("a"), "af63dc4c8601ec8c");
}

TEST(JointStiffnessFile, AnalyticStiffnessThroughTheFileEqualsTheInlineNumbers) {
  TempDir dir;
  casefile::write_joint_stiffness_file((dir.path / "k.toml").string(), sample_file());
  const std::string base = home_case();
  // Inline: the same numbers typed as [physical] keys.
  const std::string inline_text =
      replace(replace(base, "s_joint_stiffness_n_per_m = 2.5e8", "s_joint_stiffness_n_per_m = 3.25e8"),
              "r_joint_stiffness_n_per_m = 0.8e8", "r_joint_stiffness_n_per_m = 1.5e8");
  const std::string file_text =
      replace(replace(base, "s_joint_stiffness_n_per_m = 2.5e8", "joint_stiffness_file = \"k.toml\""),
              "r_joint_stiffness_n_per_m = 0.8e8", "");
  const auto a = casefile::parse_case(inline_text, (dir.path / "inline.toml").string());
  const auto b = casefile::parse_case(file_text, (dir.path / "case.toml").string());  // k.toml relative to this
  EXPECT_EQ(b.joint_stiffness_file, (dir.path / "k.toml").lexically_normal().string());
  EXPECT_TRUE(a.joint_stiffness_file.empty());
  auto k = [](const casefile::CaseFile& c) {
    const auto o = analytic::default_options(analytic::ModelKind::paper);
    const auto constants = analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m);
    return analytic::stiffness_matrix(constants, geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c)));
  };
  const auto ka = k(a), kb = k(b), kp = k(casefile::parse_case(base, "paper.toml"));
  EXPECT_EQ((ka - kb).cwiseAbs().maxCoeff(), 0.0);
  // ... and the joint values matter: K differs from the paper's numbers.
  EXPECT_GT((ka - kp).cwiseAbs().maxCoeff(), 1e-6 * kp.cwiseAbs().maxCoeff());
  // k10_change with the paper's own values changes nothing.
  const auto same = k10_change(a, kPaperKsp, kPaperKrp);
  EXPECT_EQ((same.paper - same.extracted).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((same.paper - kp).cwiseAbs().maxCoeff(), 0.0);
}

TEST(JointStiffnessFile, AStudyHashCoversTheFilesValuesNotOnlyItsPath) {
  // A results store is keyed by the study's content hash: rewriting the stiffness file under
  // the same name (other Ksp) must change it, so that stored records are not reused.
  TempDir dir;
  const std::string study = R"(
[study]
models = ["analytic_paper"]
[[study.poses]]
kind = "list"
configuration = "I"
alpha_deg = [0.0]
beta_deg = [0.0]
)";
  const std::string text =
      replace(replace(home_case(), "s_joint_stiffness_n_per_m = 2.5e8", "joint_stiffness_file = \"k.toml\""),
              "r_joint_stiffness_n_per_m = 0.8e8", "") +
      study;
  const std::string case_path = (dir.path / "case.toml").string();
  casefile::JointStiffnessFile f = sample_file();
  casefile::write_joint_stiffness_file((dir.path / "k.toml").string(), f);
  const auto first = casefile::parse_case(text, case_path).study->content_hash;
  EXPECT_EQ(casefile::parse_case(text, case_path).study->content_hash, first);  // deterministic
  f.ksp.value_n_per_m *= 1.01;
  casefile::write_joint_stiffness_file((dir.path / "k.toml").string(), f);
  EXPECT_NE(casefile::parse_case(text, case_path).study->content_hash, first);
}

TEST(JointStiffnessFile, BadFilesAndConflictingKeysAreRefusedWithFileAndKey) {
  TempDir dir;
  const std::string base = home_case();
  const std::string case_path = (dir.path / "case.toml").string();
  const std::string with_file =
      replace(replace(base, "s_joint_stiffness_n_per_m = 2.5e8", "joint_stiffness_file = \"k.toml\""),
              "r_joint_stiffness_n_per_m = 0.8e8", "");
  // Missing file.
  std::string e = error_of(with_file, case_path);
  EXPECT_NE(e.find("[physical] joint_stiffness_file"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
  // Both the file and an explicit value.
  casefile::write_joint_stiffness_file((dir.path / "k.toml").string(), sample_file());
  e = error_of(replace(base, "s_joint_stiffness_n_per_m = 2.5e8", "joint_stiffness_file = \"k.toml\""), case_path);
  EXPECT_NE(e.find("r_joint_stiffness_n_per_m"), std::string::npos) << e;
  EXPECT_NE(e.find("joint_stiffness_file"), std::string::npos) << e;
  // Foreign, wrong version, malformed, mistyped value.
  const std::string good = read((dir.path / "k.toml").string());
  auto file_error = [&](const std::string& content) {
    std::ofstream((dir.path / "k.toml").string()) << content;
    return error_of(with_file, case_path);
  };
  e = file_error(replace(good, "format = \"pkmfem-joint-stiffness\"", "format = \"something-else\""));
  EXPECT_NE(e.find("k.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("[file] format"), std::string::npos) << e;
  e = file_error(replace(good, "version = 5", "version = 6"));
  EXPECT_NE(e.find("[file] version"), std::string::npos) << e;
  EXPECT_NE(e.find("version 6 is not supported"), std::string::npos) << e;
  // The joint matrices: missing, not symmetric, the wrong freedoms, a level that was not run.
  e = file_error(replace(good, "[matrices.revolute]", "[matrices.prismatic]"));
  EXPECT_NE(e.find("missing required table [matrices.revolute]"), std::string::npos) << e;
  e = file_error(replace(good, "stiffness = [500000000, -1250000, 0", "stiffness = [500000000, -1250001, 0"));
  EXPECT_NE(e.find("[matrices.spherical] stiffness"), std::string::npos) << e;
  EXPECT_NE(e.find("not symmetric"), std::string::npos) << e;
  e = file_error(replace(good, "freedoms = \"ry\"", "freedoms = \"rx ry rz\""));
  EXPECT_NE(e.find("[matrices.revolute] freedoms"), std::string::npos) << e;
  e = file_error(replace(good, "level = 2\ndofs = 220000", "level = 3\ndofs = 220000"));
  EXPECT_NE(e.find("[matrices.spherical] level"), std::string::npos) << e;
  e = file_error("[ksp\nvalue_n_per_m = 1\n");
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
  e = file_error(replace(good, "value_n_per_m = 325000000", "value_n_per_m = -325000000"));
  EXPECT_NE(e.find("[ksp] value_n_per_m"), std::string::npos) << e;
  e = file_error(replace(good, "value_n_per_m = 150000000", "value_n_per_m = \"1.5e8\""));
  EXPECT_NE(e.find("[krp] value_n_per_m"), std::string::npos) << e;
  e = file_error("[case]\nname = \"x\"\n");
  EXPECT_NE(e.find("missing table [file]"), std::string::npos) << e;
  // The levels' numbers: stiffnesses and sizes > 0, counts positive integers, a ratio > 1,
  // Richardson only over monotone levels.
  e = file_error(replace(good, "k_n_per_m = [21000000,", "k_n_per_m = [-21000000,"));
  EXPECT_NE(e.find("[convergence.spherical_radial] k_n_per_m: entry 0 is -21000000 N/m, must be > 0"),
            std::string::npos)
      << e;
  e = file_error(replace(good, "element_size_m = [0.0015,", "element_size_m = [0,"));
  EXPECT_NE(e.find("[convergence.spherical_radial] element_size_m: entry 0 is 0 m"), std::string::npos) << e;
  e = file_error(replace(good, "dofs = [57144,", "dofs = [57144.5,"));
  EXPECT_NE(e.find("[convergence.spherical_radial] dofs: value 57144.5 is not a positive integer"), std::string::npos)
      << e;
  e = file_error(replace(good, "refinement_ratio = 1.2599210498948732", "refinement_ratio = 1"));
  EXPECT_NE(e.find("[model] refinement_ratio: value 1 must be > 1"), std::string::npos) << e;
  e = file_error(
      replace(good, "interface_element_size_m = [0.00059999999999999995,", "interface_element_size_m = [-1,"));
  EXPECT_NE(e.find("[convergence.spherical_radial] interface_element_size_m: entry 0 is -1 m"), std::string::npos) << e;
  e = file_error(replace(good, "value_n_per_m = 20000000 ", "value_n_per_m = 0 "));
  EXPECT_NE(e.find("[convergence.spherical_radial] value_n_per_m: value 0 N/m must be > 0"), std::string::npos) << e;
  e = file_error(replace(good, "monotone = true", "monotone = false"));
  EXPECT_NE(e.find("[convergence.spherical_radial] extrapolated: true, but monotone is not"), std::string::npos) << e;
}

TEST(JointsSection, ContactKeysDefaultToBondedAndConvertToSi) {
  const auto d = casefile::parse_case(home_case(), "test.toml");
  EXPECT_EQ(d.joints.contact.interface_model, "bonded");
  EXPECT_FALSE(d.joints.contact.contact());
  const auto c = casefile::parse_case(home_case() + R"(
[joints.contact]
interface = "contact"
clearance_um = 4.5
preload_n = 100
load_n = 400
load_steps = 3
stiffness = "tangent"
penalty_factor = 50
level = 1
)",
                                      "test.toml");
  const auto& k = c.joints.contact;
  EXPECT_TRUE(k.contact());
  EXPECT_DOUBLE_EQ(k.clearance_m, 4.5e-6);
  EXPECT_EQ(k.stiffness, mesh::ContactMeasure::tangent);
  EXPECT_EQ(k.penalty_factor, 50.0);
  EXPECT_EQ(k.level, 1);
  const std::vector<double> loads{100.0, 200.0, 300.0, 400.0};
  EXPECT_EQ(k.loads_n(), loads);
  // The shipped contact case: joints_default.toml plus interface = "contact".
  const auto s = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/joints_contact.toml");
  EXPECT_TRUE(s.joints.contact.contact());
  EXPECT_EQ(s.joints.contact.loads_n(), (std::vector<double>{250.0, 625.0, 1000.0}));
}

TEST(JointsSection, BadContactKeysNameFileLineKeyAndValue) {
  const std::string base = home_case();
  auto err = [&](const std::string& extra) { return error_of(base + "\n[joints.contact]\n" + extra); };
  std::string e = err("interface = \"glued\"\n");
  EXPECT_NE(e.find("[joints.contact] interface"), std::string::npos) << e;
  EXPECT_NE(e.find("glued"), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:"), std::string::npos) << e;
  e = err("clearance_um = -1\n");
  EXPECT_NE(e.find("[joints.contact] clearance_um"), std::string::npos) << e;
  EXPECT_NE(e.find("-1"), std::string::npos) << e;
  e = err("preload_n = 0\n");
  EXPECT_NE(e.find("[joints.contact] preload_n"), std::string::npos) << e;
  e = err("preload_n = 500\nload_n = 400\n");
  EXPECT_NE(e.find("[joints.contact] load_n"), std::string::npos) << e;
  EXPECT_NE(e.find("400"), std::string::npos) << e;
  EXPECT_NE(e.find("preload_n = 500"), std::string::npos) << e;
  e = err("load_steps = 0\n");
  EXPECT_NE(e.find("[joints.contact] load_steps"), std::string::npos) << e;
  e = err("stiffness = \"chord\"\n");
  EXPECT_NE(e.find("[joints.contact] stiffness"), std::string::npos) << e;
  e = err("penalty_factor = 0\n");
  EXPECT_NE(e.find("[joints.contact] penalty_factor"), std::string::npos) << e;
  e = err("level = 6\n");
  EXPECT_NE(e.find("[joints.contact] level"), std::string::npos) << e;
  e = err("clearence_um = 1\n");
  EXPECT_NE(e.find("clearence_um"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  // The R joint's axial direction (the thrust face) can be a contact Krp.
  const auto axial = casefile::parse_case(
      base + "\n[joints]\nkrp_direction = \"axial\"\n[joints.contact]\ninterface = \"contact\"\n", "test.toml");
  EXPECT_EQ(axial.joints.krp_direction, mesh::JointDirection::revolute_axial);
  EXPECT_TRUE(axial.joints.contact.contact());
}

casefile::JointStiffnessFile sample_contact_file() {
  casefile::JointStiffnessFile f = sample_file();
  f.interface_model = "contact";
  f.contact = {2e-6, 250.0, 1000.0, 2, mesh::ContactMeasure::secant, 100.0, 2, 3, 1.5e-3, 0.6e-3};
  for (const auto d : casefile::joint_contact_direction_keys()) {
    casefile::JointContactCurveRecord c;
    c.direction = d;
    c.load_direction = {0.0, 0.0, -1.0};
    const double scale = 1.0 + 0.1 * static_cast<double>(f.contact_curves.size());  // distinct curves
    const double loads[3] = {250.0, 625.0, 1000.0}, deflections[3] = {1.1e-6 * scale, 2.3e-6 * scale, 3.4e-6 * scale};
    const double tangents[3] = {loads[0] / deflections[0], 375.0 / (1.2e-6 * scale), 375.0 / (1.1e-6 * scale)};
    const std::size_t active[3] = {100, 150, 170};
    const int iterations[3] = {6, 2, 1};
    for (std::size_t i = 0; i < 3; ++i) {
      c.steps.push_back({loads[i], deflections[i], loads[i] / deflections[i], tangents[i], active[i], iterations[i],
                         1e-9 * static_cast<double>(i + 1)});
    }
    c.paired_nodes = 480;
    c.dofs = 65370;
    c.bonded_n_per_m = 5.2e8;
    const double finest = c.steps[2].secant_n_per_m;
    c.level_k_n_per_m = {1.2 * finest, 1.05 * finest, finest};
    c.level_dofs = {20000, 40000, 80000};
    // The first curve extrapolated (monotone, p = 1.7), the others the finest level's value.
    c.monotone = f.contact_curves.empty();
    c.observed_order = c.monotone ? 1.7 : 0.0;
    c.extrapolated = c.monotone;
    c.value_n_per_m = c.extrapolated ? 0.98 * finest : finest;
    f.contact_curves.push_back(c);
  }
  f.ksp = {f.contact_curves[1].value_n_per_m, mesh::JointDirection::spherical_axial,
           casefile::ValueSource::contact_secant, "S joint, contact"};
  f.krp = {f.contact_curves[2].value_n_per_m, mesh::JointDirection::revolute_radial_along_link,
           casefile::ValueSource::contact_secant, "R joint, contact"};
  // The contact tangents (version 5): three with a tangent, the R joint in tension without one.
  for (const auto& [joint, link] : casefile::joint_contact_tangent_order()) {
    casefile::JointContactTangentRecord t;
    t.joint = joint;
    t.link = link;
    t.preload_n = 250.0;
    t.level = 0;  // the first of the three contact levels ending at 2
    t.frame = "joint frame";
    t.freedoms = casefile::joint_freedom_names(joint);
    t.models = "contact models";
    const std::size_t parts = 1;
    if (joint == mesh::JointType::revolute && link == mesh::LinkLoad::tension) {
      t.no_tangent = "the active set changes under every load increment";
    } else {
      t.active_nodes.assign(parts, 120);
      t.paired_nodes.assign(parts, 400);
      t.asymmetry.assign(parts, 3e-11);
      t.stiffness.assign(36, 0.0);
      const double scale = link == mesh::LinkLoad::compression ? 1.0 : 0.5;
      for (int i = 0; i < 6; ++i) {
        const bool freedom = joint == mesh::JointType::spherical ? i >= 3 : i == 4;
        t.stiffness[static_cast<std::size_t>(7 * i)] = freedom ? 0.0 : scale * (i < 3 ? 3e8 : 4e3);
      }
      t.stiffness[1] = t.stiffness[6] = 1.5e5;  // ux-uy
    }
    f.contact_tangents.push_back(t);
  }
  return f;
}

// The file without its [contact_tangents.*] tables (the content of a version-4 contact file).
std::string without_tangents(const std::string& v5) {
  const auto at = v5.find("\n[contact_tangents.");
  return at == std::string::npos ? v5 : v5.substr(0, at) + "\n";
}

TEST(JointStiffnessFile, ContactFileRoundTripKeepsTheCurves) {
  TempDir dir;
  const auto f = sample_contact_file();
  const std::string path = (dir.path / "k.toml").string();
  casefile::write_joint_stiffness_file(path, f);
  const auto g = casefile::read_joint_stiffness_file(path);
  EXPECT_EQ(g.version, casefile::kJointStiffnessVersion);
  EXPECT_EQ(g.interface_model, "contact");
  EXPECT_EQ(g.ksp.value_n_per_m, f.ksp.value_n_per_m);
  EXPECT_EQ(g.ksp.value_source, casefile::ValueSource::contact_secant);
  EXPECT_EQ(g.krp.value_n_per_m, f.krp.value_n_per_m);
  EXPECT_EQ(g.contact.clearance_m, 2e-6);
  EXPECT_EQ(g.contact.preload_n, 250.0);
  EXPECT_EQ(g.contact.load_n, 1000.0);
  EXPECT_EQ(g.contact.load_steps, 2);
  EXPECT_EQ(g.contact.stiffness, mesh::ContactMeasure::secant);
  EXPECT_EQ(g.contact.penalty_factor, 100.0);
  EXPECT_EQ(g.contact.element_size_m, 1.5e-3);
  ASSERT_EQ(g.contact_curves.size(), 5u);  // R axial (the thrust face) included from version 3
  EXPECT_EQ(g.contact_curves.back().direction, mesh::JointDirection::revolute_axial);
  for (std::size_t k = 0; k < 5; ++k) {
    const auto &a = f.contact_curves[k], &b = g.contact_curves[k];
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.load_direction, b.load_direction);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
      const auto &p = a.steps[i], &q = b.steps[i];
      EXPECT_EQ(p.load_n, q.load_n);
      EXPECT_EQ(p.deflection_m, q.deflection_m);
      EXPECT_EQ(p.secant_n_per_m, q.secant_n_per_m);
      EXPECT_EQ(p.tangent_n_per_m, q.tangent_n_per_m);
      EXPECT_EQ(p.active_nodes, q.active_nodes);
      EXPECT_EQ(p.iterations, q.iterations);
      EXPECT_EQ(p.max_penetration_m, q.max_penetration_m);
    }
    EXPECT_EQ(a.paired_nodes, b.paired_nodes);
    EXPECT_EQ(a.dofs, b.dofs);
    EXPECT_EQ(a.bonded_n_per_m, b.bonded_n_per_m);
    EXPECT_EQ(a.level_k_n_per_m, b.level_k_n_per_m);
    EXPECT_EQ(a.level_dofs, b.level_dofs);
    EXPECT_EQ(a.monotone, b.monotone);
    EXPECT_EQ(a.observed_order, b.observed_order);
    EXPECT_EQ(a.extrapolated, b.extrapolated);
    EXPECT_EQ(a.value_n_per_m, b.value_n_per_m);
  }
  EXPECT_EQ(g.contact.levels, 3);
  EXPECT_EQ(g.contact.level, 2);
  ASSERT_EQ(g.contact_tangents.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto &a = f.contact_tangents[k], &b = g.contact_tangents[k];
    EXPECT_EQ(a.joint, b.joint);
    EXPECT_EQ(a.link, b.link);
    EXPECT_EQ(a.preload_n, b.preload_n);
    EXPECT_EQ(a.level, b.level);
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.models, b.models);
    EXPECT_EQ(a.active_nodes, b.active_nodes);
    EXPECT_EQ(a.paired_nodes, b.paired_nodes);
    EXPECT_EQ(a.asymmetry, b.asymmetry);
    EXPECT_EQ(a.stiffness, b.stiffness);
    EXPECT_EQ(a.no_tangent, b.no_tangent);
  }
  EXPECT_FALSE(g.contact_tangents[3].has_tangent());
  // The bonded file has no [contact] table.
  casefile::write_joint_stiffness_file(path, sample_file());
  EXPECT_EQ(read(path).find("[contact"), std::string::npos);
}

// [fe] joint_matrices = "joint_stiffness_file" with contact_tangent_solids: the case keeps the
// file's tangents of its link load; a bonded file, or a load state without a tangent, is refused
// naming the case, the file, the table and the reason.
TEST(JointStiffnessFile, ACaseTakesTheContactTangentsOfItsLinkLoadFromTheFile) {
  TempDir dir;
  const std::string case_path = (dir.path / "case.toml").string();
  const std::string text =
      replace(replace(home_case(), "s_joint_stiffness_n_per_m = 2.5e8", "joint_stiffness_file = \"k.toml\""),
              "r_joint_stiffness_n_per_m = 0.8e8", "") +
      "\n[fe]\njoint_springs = \"contact_tangent_solids\"\njoint_matrices = \"joint_stiffness_file\"\n";
  const auto f = sample_contact_file();
  casefile::write_joint_stiffness_file((dir.path / "k.toml").string(), f);
  const auto c = casefile::parse_case(text, case_path);
  ASSERT_EQ(c.joint_contact_tangents.size(), 2u);
  EXPECT_EQ(c.joint_contact_tangents[0].joint, mesh::JointType::spherical);
  EXPECT_EQ(c.joint_contact_tangents[1].joint, mesh::JointType::revolute);
  for (const auto& t : c.joint_contact_tangents) EXPECT_EQ(t.link, mesh::LinkLoad::compression);
  EXPECT_EQ(c.joint_contact_tangents[0].stiffness, f.contact_tangents[0].stiffness);
  EXPECT_EQ(c.joint_contact_tangents[1].stiffness, f.contact_tangents[2].stiffness);
  EXPECT_NE(casefile::describe(c.fe).find("(matrices from the joint stiffness file)"), std::string::npos);
  // The R joint in tension has no tangent in the file.
  std::string e = error_of(text + "joint_contact_link_load = \"tension\"\n", case_path);
  EXPECT_NE(e.find("case.toml: [fe] joint_matrices = \"joint_stiffness_file\""), std::string::npos) << e;
  EXPECT_NE(e.find("[contact_tangents.revolute_tension] has no tangent: the active set changes under every load "
                   "increment"),
            std::string::npos)
      << e;
  // A bonded file has none.
  casefile::write_joint_stiffness_file((dir.path / "k.toml").string(), sample_file());
  e = error_of(text, case_path);
  EXPECT_NE(e.find("k.toml has no [contact_tangents]"), std::string::npos) << e;
}

// A version-4 file without its [matrices.*] tables (the content of a version-3 file).
std::string without_matrices(const std::string& v4) {
  const auto at = v4.find("\n[matrices.spherical]");
  if (at == std::string::npos) return v4;
  const auto end = v4.find("\n[contact", at);
  return v4.substr(0, at) + (end == std::string::npos ? std::string("\n") : v4.substr(end));
}

// The same content as a version-2 file: no R axial curve, no per-level contact keys.
std::string as_version_2(const std::string& v4) {
  const std::string v3 = without_matrices(v4);
  const auto contact_at = v3.find("\n[contact]");
  const std::string head = v3.substr(0, contact_at);
  std::istringstream tail(v3.substr(contact_at, v3.find("\n[contact.revolute_axial]") - contact_at));
  std::string line, out;
  while (std::getline(tail, line)) {
    bool drop = false;
    for (const char* k : {"level_k_n_per_m", "level_dofs", "monotone", "observed_order", "extrapolated", "levels ="})
      drop = drop || line.rfind(k, 0) == 0;
    if (!drop) out += line + "\n";
  }
  return replace(head, "version = 5", "version = 2") + out;
}

TEST(JointStiffnessFile, VersionOneIsReadAndContactContentIsCheckedStrictly) {
  TempDir dir;
  const std::string path = (dir.path / "k.toml").string();
  auto error = [&](const std::string& content) -> std::string {
    std::ofstream(path) << content;
    try {
      (void)casefile::read_joint_stiffness_file(path);
    } catch (const casefile::CaseError& e) {
      return e.what();
    }
    return "";
  };
  casefile::write_joint_stiffness_file(path, sample_file());
  const std::string bonded = read(path);
  // A version-1 file (bonded; the same tables) is still read, with its values.
  std::ofstream(path) << replace(without_matrices(bonded), "version = 5", "version = 1");
  const auto v1 = casefile::read_joint_stiffness_file(path);
  EXPECT_EQ(v1.version, 1);
  EXPECT_EQ(v1.ksp.value_n_per_m, 3.25e8);
  casefile::write_joint_stiffness_file(path, sample_contact_file());
  const std::string contact = read(path);
  // Version 1 knows no contact interface.
  std::string e = error(replace(without_matrices(without_tangents(contact)), "version = 5", "version = 1"));
  EXPECT_NE(e.find("[model] interface"), std::string::npos) << e;
  // A missing curve table, an unknown key, a curve of the wrong length, a Ksp that is not its curve's value.
  e = error(replace(contact, "[contact.revolute_radial_across_clevis]", "[contact.revolute_sideways]"));
  EXPECT_NE(e.find("missing required table [contact.revolute_radial_across_clevis]"), std::string::npos) << e;
  e = error(replace(contact, "bonded_n_per_m = 520000000", "bonded_n_per_m = 520000000\nfoo = 1"));
  EXPECT_NE(e.find("foo"), std::string::npos) << e;
  e = error(replace(contact, "load_n = [250, 625, 1000]", "load_n = [250, 1000]"));
  EXPECT_NE(e.find("load_n"), std::string::npos) << e;
  e = error(replace(contact, "stiffness = \"secant\"", "stiffness = \"tangent\""));
  EXPECT_NE(e.find("value_source"), std::string::npos) << e;
  // A curve's counts are whole numbers >= 0.
  e = error(replace(contact, "active_nodes = [100, 150, 170]", "active_nodes = [100, -150, 170]"));
  EXPECT_NE(e.find("active_nodes: value -150 is not a count"), std::string::npos) << e;
  e = error(replace(contact, "iterations = [6, 2, 1]", "iterations = [6, 2.5, 1]"));
  EXPECT_NE(e.find("iterations: value 2.5 is not a count"), std::string::npos) << e;
  // Version 2 (no R axial contact curve) is still read; there a contact Krp from the R axial
  // direction does not exist. From version 3 it does, and must be that curve's value.
  const std::string v2 = as_version_2(without_tangents(contact));
  EXPECT_EQ(error(v2), "");
  EXPECT_EQ(casefile::read_joint_stiffness_file(path).contact_curves.size(), 4u);
  e = error(replace(v2, "direction = \"radial_along_link\"", "direction = \"axial\""));
  EXPECT_NE(e.find("[krp] direction"), std::string::npos) << e;
  e = error(replace(contact, "direction = \"radial_along_link\"", "direction = \"axial\""));
  EXPECT_NE(e.find("differs from [contact.revolute_axial]"), std::string::npos) << e;
  // [contact] level is the finest contact level: three levels ending at level 1 cannot be.
  e = error(replace(contact, "level = 2  # the finest", "level = 1  # the finest"));
  EXPECT_NE(e.find("[contact] levels"), std::string::npos) << e;
  EXPECT_NE(e.find("starts below level 0 (at -1)"), std::string::npos) << e;
  EXPECT_EQ(error(replace(without_tangents(replace(contact, "version = 5", "version = 4")), "level = 2  # the finest",
                          "level = 5  # the finest")),
            "");
  // A value that is not extrapolated must be the finest contact level's.
  const std::string k2 = "[contact.spherical_axial]";
  const auto at = contact.find(k2);
  std::string tampered = contact;
  const auto lk = tampered.find("level_k_n_per_m = [", at);
  tampered.replace(lk, tampered.find(']', lk) - lk + 1, "level_k_n_per_m = [1, 2, 3]");
  e = error(tampered);
  EXPECT_NE(e.find("must be the finest level's 3 N/m"), std::string::npos) << e;
  // A bonded file's value source in a contact file.
  e = error(replace(contact, "value_source = \"contact_secant\"", "value_source = \"finest\""));
  EXPECT_NE(e.find("[ksp] value_source"), std::string::npos) << e;
  // Version 4 has no contact tangents; from version 5 a contact file must hold all four, each a
  // symmetric tangent at [contact] preload_n on the first contact level, or the reason for none.
  EXPECT_EQ(error(replace(without_tangents(contact), "version = 5", "version = 4")), "");
  EXPECT_TRUE(casefile::read_joint_stiffness_file(path).contact_tangents.empty());
  e = error(without_tangents(contact));
  EXPECT_NE(e.find("missing required table [contact_tangents]"), std::string::npos) << e;
  e = error(replace(contact, "[contact_tangents.spherical_tension]", "[contact_tangents.spherical_sideways]"));
  EXPECT_NE(e.find("missing required table [contact_tangents.spherical_tension]"), std::string::npos) << e;
  const std::string first = "[contact_tangents.spherical_compression]";
  auto in_first = [&](const std::string& from, const std::string& to) {
    std::string t = contact;
    const auto where = t.find(from, t.find(first));
    t.replace(where, from.size(), to);
    return t;
  };
  e = error(in_first("preload_n = 250", "preload_n = 300"));
  EXPECT_NE(e.find("[contact_tangents.spherical_compression] preload_n: value 300 N differs from [contact] "
                   "preload_n = 250 N"),
            std::string::npos)
      << e;
  e = error(in_first("level = 0", "level = 2"));
  EXPECT_NE(e.find("[contact_tangents.spherical_compression] level: value 2 out of range [0, 0]"), std::string::npos)
      << e;
  e = error(in_first("link_load = \"compression\"", "link_load = \"tension\""));
  EXPECT_NE(e.find("link_load"), std::string::npos) << e;
  e = error(in_first("stiffness = [300000000, 150000", "stiffness = [300000000, 150001"));
  EXPECT_NE(e.find("not symmetric"), std::string::npos) << e;
  e = error(in_first("asymmetry = [3e-11]", "asymmetry = [2e-6]"));
  EXPECT_NE(e.find("a compliance that breaks reciprocity"), std::string::npos) << e;
  e = error(in_first("active_nodes = [120]", "active_nodes = [0]"));
  EXPECT_NE(e.find("active_nodes: value 0 is not a positive integer"), std::string::npos) << e;
  e = error(in_first("stiffness = [300000000, 150000", "stiffness = [inf, 150000"));
  EXPECT_NE(e.find("stiffness: entry (0, 0) is inf, not finite"), std::string::npos) << e;
  e = error(in_first("active_nodes = [120]", "active_nodes = [500]"));
  EXPECT_NE(e.find("active_nodes: 500 nodes in contact of 400 paired"), std::string::npos) << e;
  e = error(
      replace(contact, "no_tangent = \"the active set changes under every load increment\"", "no_tangent = \"\""));
  EXPECT_NE(e.find("no_tangent: an empty reason"), std::string::npos) << e;
}

}  // namespace
}  // namespace pkm::joints

namespace pkm::joints {
namespace {
// The shipped joints case spells out every key at its C++ default.
TEST(JointsSection, ShippedJointsCaseIsTheDefaults) {
  const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/joints_default.toml");
  const mesh::SphericalJointOptions s;
  const mesh::RevoluteJointOptions r;
  const auto& a = c.joints.spherical;
  const auto& b = c.joints.revolute;
  for (auto [x, y] : {std::pair{a.ball_diameter_m, s.ball_diameter_m},
                      {a.neck_diameter_m, s.neck_diameter_m},
                      {a.stud_length_m, s.stud_length_m},
                      {a.housing_diameter_m, s.housing_diameter_m},
                      {a.housing_depth_m, s.housing_depth_m},
                      {a.housing_top_m, s.housing_top_m},
                      {a.mesh.element_size_m, s.mesh.element_size_m},
                      {a.mesh.interface_element_size_m, s.mesh.interface_element_size_m},
                      {a.mesh.interface_refinement_distance_m, s.mesh.interface_refinement_distance_m},
                      {b.pin_diameter_m, r.pin_diameter_m},
                      {b.eye_outer_diameter_m, r.eye_outer_diameter_m},
                      {b.eye_thickness_m, r.eye_thickness_m},
                      {b.arm_length_m, r.arm_length_m},
                      {b.lug_outer_diameter_m, r.lug_outer_diameter_m},
                      {b.lug_thickness_m, r.lug_thickness_m},
                      {b.lug_height_m, r.lug_height_m},
                      {b.axial_gap_m, r.axial_gap_m},
                      {b.clevis_angle_rad, r.clevis_angle_rad},
                      {b.clevis_material.youngs_modulus_pa, r.clevis_material.youngs_modulus_pa}}) {
    EXPECT_DOUBLE_EQ(x, y);
  }
  EXPECT_DOUBLE_EQ(c.joints.refinement_ratio, casefile::JointsSpec{}.refinement_ratio);
}
}  // namespace
}  // namespace pkm::joints
