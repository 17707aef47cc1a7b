// `pkmfem joints` end to end (slow: meshes the default joints): exit 0, the stiffness file,
// the report and the VTK written; Ksp, Krp against the free-neck complementary-energy
// bounds; the Richardson value recomputed from the printed levels; the K10 change is zero
// for an entry Ksp, Krp cannot reach and the case reading the written file gets the same K.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "casefile/joint_stiffness_file.hpp"

#include "pkmfem_run.hpp"
#include "tests/support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;

using pkm::testing::Run;

Run run(const std::string& args, bool merge_stderr = false) {
  return pkm::testing::run_pkmfem(args, merge_stderr);
}
std::string shipped(const std::string& name) {
  return pkm::testing::shipped_case(name);
}

struct TempDir {
  fs::path path = pkm::testing::fresh_temp_folder("joints-cli");
  ~TempDir() {
    if (std::getenv("PKM_KEEP_TEST_DIRS") == nullptr) fs::remove_all(path);
  }
};

TEST(JointsCommand, DefaultMeshWritesTheFileAndTheValuesObeyTheNeckBounds) {
  TempDir dir;
  const auto file = dir.path / "k.toml";
  const auto r = run("joints " + shipped("joints_default.toml") + " --levels 1 --json --out " + file.string() +
                     " --vtk " + (dir.path / "vtk").string());
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["command"], "joints");
  for (const char* f : {"k.toml", "k.md", "vtk/spherical_joint.vtu", "vtk/revolute_joint.vtu",
                        "vtk/spherical_joint_superelement.vtu", "vtk/revolute_joint_superelement.vtu"}) {
    EXPECT_TRUE(fs::exists(dir.path / f)) << f;
  }
  // Complementary energy of the free neck alone (radius 3 mm from z_e = 4 mm to L = 12 mm,
  // steel), with the P-wave modulus M (lateral strains suppressed: an upper bound):
  // k_axial < M A / (L - z_e), k_radial < 3 M I / (L^3 - z_e^3).
  const double E = 210e9, nu = 0.3, M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double rn = 3e-3, L = 12e-3, ze = 4e-3;
  const double A = std::numbers::pi * rn * rn, I = std::numbers::pi * rn * rn * rn * rn / 4;
  const double ksp = j["result"]["ksp"]["value_n_per_m"].get<double>();
  EXPECT_EQ(j["result"]["ksp"]["direction"], "axial");
  EXPECT_GT(ksp, 0.0);
  EXPECT_LT(ksp, M * A / (L - ze));
  const auto& s_dirs = j["result"]["joints"][0]["directions"];
  EXPECT_EQ(s_dirs[0]["direction"], "radial");
  EXPECT_LT(s_dirs[0]["value_n_per_m"].get<double>(), 3 * M * I / (L * L * L - ze * ze * ze));
  // The R joint has no such simple bound (the bores' bearing compliance is not a free
  // member): positive, and the ratio to the paper's value is the printed one.
  const double krp = j["result"]["krp"]["value_n_per_m"].get<double>();
  EXPECT_GT(krp, 0.0);
  EXPECT_DOUBLE_EQ(j["result"]["krp"]["ratio_to_paper"].get<double>(), krp / 0.8e8);
  EXPECT_DOUBLE_EQ(j["result"]["ksp"]["ratio_to_paper"].get<double>(), ksp / 2.5e8);
  // K10: Ksp and Krp enter the limbs' springs only; entry (6, 6) (rotation about z: the
  // servo and the links' bending) does not change, K(1,1) does.
  const auto& rel = j["result"]["k10"]["relative_change"];
  EXPECT_NEAR(rel[5][5].get<double>(), 0.0, 1e-12);
  EXPECT_GT(std::abs(rel[0][0].get<double>()), 1e-3);

  // The case that reads the written file: analytic K with the file == with the numbers inline.
  std::ifstream in(shipped("config1_home.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string c = text.str();
  c.replace(c.find("s_joint_stiffness_n_per_m = 2.5e8"), 33, "joint_stiffness_file = \"k.toml\"");
  c.replace(c.find("r_joint_stiffness_n_per_m = 0.8e8"), 33, "");
  std::ofstream(dir.path / "case.toml") << c;
  const auto a = run("analytic " + (dir.path / "case.toml").string() + " --json");
  ASSERT_EQ(a.exit_code, 0);
  const auto ja = nlohmann::json::parse(a.out);
  const auto& k_extracted = j["result"]["k10"]["extracted"];
  const auto& k_file = ja["result"]["stiffness"];
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 6; ++k) {
      const double x = k_extracted[i][k].get<double>(), y = k_file[i][k].get<double>();
      EXPECT_NEAR(x, y, 1e-12 * std::abs(x) + 1e-300) << i << k;
    }
  }
}

// The value rule of joints.md section 4, recomputed independently from three printed levels
// k1, k2, k3 (coarse to fine) at refinement ratio r: Richardson's value when the differences
// keep their sign and the observed order p > 0, else the finest.
struct RichardsonRule {
  bool monotone = false;
  bool extrapolated = false;
  double value = 0.0;
};
RichardsonRule richardson_rule(double f1, double f2, double f3, double r) {
  RichardsonRule out;
  out.monotone = (f1 - f2) * (f2 - f3) > 0;
  const double p = std::log((f1 - f2) / (f2 - f3)) / std::log(r);
  out.extrapolated = out.monotone && p > 0;
  out.value = out.extrapolated ? f3 + (f3 - f2) / (std::pow(r, p) - 1) : f3;
  return out;
}

TEST(JointsCommand, ThreeCoarseLevelsGiveTheRichardsonValueOfThePrintedLevels) {
  TempDir dir;
  const auto r = run("joints " + shipped("joints_default.toml") +
                     " --json --set joints.mesh.element_size_mm=3.0 --set joints.mesh.interface_element_size_mm=1.5"
                     " --set joints.refinement_ratio=1.5 --out " +
                     (dir.path / "k.toml").string());
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"]["levels"], 3);
  // The provenance names the overrides applied on top of the case file.
  std::ifstream written(dir.path / "k.toml");
  std::stringstream text;
  text << written.rdbuf();
  EXPECT_NE(
      text.str().find("case_overrides = \"joints.mesh.element_size_mm=3.0 joints.mesh.interface_element_size_mm=1.5 "
                      "joints.refinement_ratio=1.5\""),
      std::string::npos)
      << text.str();
  for (const auto& joint : j["result"]["joints"]) {
    ASSERT_EQ(joint["levels"].size(), 3u);
    EXPECT_NEAR(joint["levels"][2]["element_size_m"].get<double>(), 3e-3 / 2.25, 1e-15);
    for (const auto& d : joint["directions"]) {
      const auto& k = d["k_n_per_m"];
      const RichardsonRule rule = richardson_rule(k[0], k[1], k[2], 1.5);
      EXPECT_EQ(d["monotone"].get<bool>(), rule.monotone) << d;
      EXPECT_EQ(d["extrapolated"].get<bool>(), rule.extrapolated) << d;
      EXPECT_NEAR(d["value_n_per_m"].get<double>(), rule.value, 1e-9 * std::abs(rule.value)) << d;
    }
  }
}

// The shipped contact case on a coarse mesh with a clearance and the tangent measure: exit 0,
// the file says interface "contact", each curve's bonded value (same BCs) bounds its contact
// measure, and Ksp, Krp are the tangent at the stated load recomputed from the printed curve's
// loads and deflections, (F_n - F_n-1) / (d_n - d_n-1) with F less the stabilising spring's
// printed share k d (k = 210 N/m); the contact VTK files are written.
TEST(JointsCommand, CoarseContactCaseWritesTheMeasureOfItsPrintedCurve) {
  TempDir dir;
  const auto r = run("joints " + shipped("joints_contact.toml") +
                     " --levels 1 --json --set joints.mesh.element_size_mm=3.0 --set "
                     "joints.mesh.interface_element_size_mm=1.2 --set joints.contact.clearance_um=1 --set "
                     "joints.contact.stiffness=\\\"tangent\\\" --set joints.contact.preload_n=1000 --set "
                     "joints.contact.load_n=3000 --out " +
                     (dir.path / "k.toml").string() + " --vtk " + (dir.path / "vtk").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto& res = j["result"];
  EXPECT_EQ(res["interface"], "contact");
  std::ifstream written(dir.path / "k.toml");
  std::stringstream text;
  text << written.rdbuf();
  EXPECT_NE(text.str().find("interface = \"contact\""), std::string::npos);
  EXPECT_NE(text.str().find("value_source = \"contact_tangent\""), std::string::npos);
  const auto& contact = res["contact"];
  EXPECT_EQ(contact["stiffness"], "tangent");
  EXPECT_DOUBLE_EQ(contact["clearance_m"].get<double>(), 1e-6);
  auto tangent_of = [&](const std::string& joint, const std::string& direction) {
    for (const auto& jt : contact["joints"]) {
      if (jt["joint"] != joint) continue;
      for (const auto& c : jt["curves"]) {
        if (c["direction"] != direction) continue;
        const auto& st = c["steps"];
        const std::size_t n = st.size();
        EXPECT_EQ(n, 3u);
        EXPECT_DOUBLE_EQ(st[0]["load_n"].get<double>(), 1000.0);
        EXPECT_DOUBLE_EQ(st[n - 1]["load_n"].get<double>(), 3000.0);
        // The joint's own load: F less the stabilising spring's share k delta, k = 1e-6 E 1 mm
        // = 210 N/m for the shipped steel parts (joints/joint_contact.hpp).
        auto joint_load = [&](std::size_t i) {
          EXPECT_NEAR(st[i]["spring_force_n"].get<double>(), 210.0 * st[i]["deflection_m"].get<double>(), 1e-9);
          return st[i]["load_n"].get<double>() - st[i]["spring_force_n"].get<double>();
        };
        const double df = joint_load(n - 1) - joint_load(n - 2);
        const double dd = st[n - 1]["deflection_m"].get<double>() - st[n - 2]["deflection_m"].get<double>();
        return df / dd;
      }
    }
    ADD_FAILURE() << joint << " " << direction << " not in the JSON";
    return 0.0;
  };
  for (const auto& jt : contact["joints"]) {
    for (const auto& c : jt["curves"]) {
      if (c["bonded_is_bound"].get<bool>()) {  // not for the R thrust face (another load path)
        EXPECT_GE(c["bonded_n_per_m"].get<double>(), c["value_n_per_m"].get<double>()) << c;
        EXPECT_TRUE(c["bonded_ge_contact"].get<bool>());
      } else {
        EXPECT_EQ(jt["joint"], "revolute");
        EXPECT_EQ(c["direction"], "axial");
      }
      // With a clearance the first step's secant is below the last tangent (travel first).
      EXPECT_LT(c["steps"][0]["secant_n_per_m"].get<double>(), c["value_n_per_m"].get<double>()) << c;
      EXPECT_TRUE(fs::exists(
          dir.path / "vtk" /
          (jt["joint"].get<std::string>() + "_joint_contact_" + c["direction"].get<std::string>() + ".vtu")));
    }
  }
  const double ksp = tangent_of("spherical", "axial"), krp = tangent_of("revolute", "radial_along_link");
  EXPECT_NEAR(res["ksp"]["value_n_per_m"].get<double>(), ksp, 1e-9 * ksp);
  EXPECT_NEAR(res["krp"]["value_n_per_m"].get<double>(), krp, 1e-9 * krp);
  EXPECT_EQ(res["ksp"]["value_source"], "contact_tangent");
}

// Contact over three coarse mesh levels (4 / 2 mm, ratio 1.5): every curve's printed measure per level
// gives the value in the JSON and the file by the bonded levels' Richardson rule (recomputed
// here from the printed numbers), and Ksp, Krp are those values.
TEST(JointsCommand, ThreeContactLevelsGiveTheRichardsonValueOfThePrintedMeasures) {
  TempDir dir;
  const auto r = run("joints " + shipped("joints_contact.toml") +
                     " --levels 1 --json --set joints.mesh.element_size_mm=4.0 --set "
                     "joints.mesh.interface_element_size_mm=2.0 --set joints.refinement_ratio=1.5 --set "
                     "joints.contact.levels=3 --out " +
                     (dir.path / "k.toml").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto& contact = j["result"]["contact"];
  EXPECT_EQ(contact["levels"], 3);
  const auto file = pkm::casefile::read_joint_stiffness_file((dir.path / "k.toml").string());
  EXPECT_EQ(file.contact.levels, 3);
  EXPECT_EQ(file.contact.level, 2);
  int curves = 0;
  for (const auto& jt : contact["joints"]) {
    EXPECT_EQ(jt["level"], 2);  // the finest contact level's curves
    for (const auto& c : jt["curves"]) {
      ++curves;
      const auto& k = c["levels_value_n_per_m"];
      ASSERT_EQ(k.size(), 3u) << c;
      const double f1 = k[0], f2 = k[1], f3 = k[2];
      EXPECT_LT(c["levels_dofs"][0].get<double>(), c["levels_dofs"][2].get<double>());
      // The finest level's measure is the one of the printed curve at the stated load.
      const auto& last = c["steps"][c["steps"].size() - 1];
      EXPECT_NEAR(f3,
                  (last["load_n"].get<double>() - 210.0 * last["deflection_m"].get<double>()) /
                      last["deflection_m"].get<double>(),
                  1e-9 * f3);
      const RichardsonRule rule = richardson_rule(f1, f2, f3, 1.5);
      const bool used = rule.extrapolated;
      const double expected = rule.value;
      EXPECT_EQ(c["monotone"].get<bool>(), rule.monotone) << c;
      EXPECT_EQ(c["extrapolated"].get<bool>(), used) << c;
      EXPECT_NEAR(c["value_n_per_m"].get<double>(), expected, 1e-9 * std::abs(expected)) << c;
      for (const auto& rec : file.contact_curves) {
        if (pkm::mesh::key(rec.direction) == jt["joint"].get<std::string>() + "_" + c["direction"].get<std::string>()) {
          EXPECT_NEAR(rec.value_n_per_m, expected, 1e-9 * std::abs(expected));
        }
      }
      std::printf("%s %s: %.5e %.5e %.5e -> %.5e (%s)\n", jt["joint"].get<std::string>().c_str(),
                  c["direction"].get<std::string>().c_str(), f1, f2, f3, expected, used ? "Richardson" : "finest");
    }
  }
  EXPECT_EQ(curves, 5);
  EXPECT_EQ(file.ksp.value_n_per_m, file.contact_curves[1].value_n_per_m);  // spherical axial
  EXPECT_EQ(file.krp.value_n_per_m, file.contact_curves[2].value_n_per_m);  // revolute radial along the link
}

// A socket that ends below the ball's equator cannot hold the ball against a radial push
// (every contact force on the lower cap pushes the ball up): a contact error naming the
// joint, the direction, the loads and the clearance (kind numerical), exit 1, no stiffness file.
TEST(JointsCommand, ContactThatCannotCarryTheLoadIsAnErrorNotAStiffness) {
  TempDir dir;
  const auto r = run("joints " + shipped("joints_contact.toml") +
                         " --levels 1 --set joints.mesh.element_size_mm=3.0 --set "
                         "joints.mesh.interface_element_size_mm=1.5 --set joints.spherical.housing_top_mm=-1 --out " +
                         (dir.path / "k.toml").string(),
                     true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  for (const char* s : {"numerical error", "spherical joint", "direction radial", "clearance 0 um", "250..1000 N"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  EXPECT_FALSE(fs::exists(dir.path / "k.toml"));
}

}  // namespace
