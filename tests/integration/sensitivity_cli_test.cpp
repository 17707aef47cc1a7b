// `pkmfem sensitivity` end to end on the shipped default case: the JSON names every input and
// model, its derivatives equal the Euler identity of the moduli, --out writes the three files,
// the uncertainty section is reported, and bad input exits 1 or 2 naming what is wrong.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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

TEST(SensitivityCli, JsonHasEveryModelInputAndResponseAndTheBands) {
  const auto r = run("sensitivity " + shipped("default.toml") + " --json --set sensitivity.monte_carlo_samples=50");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out)["result"];
  ASSERT_EQ(j["models"].size(), 3u);
  EXPECT_EQ(j["inputs"].size(), 19u);  // 12 physical, 7 of the architecture
  for (const auto& m : j["models"]) {
    bool has_lambda1 = false;
    for (const auto& resp : m["responses"]) {
      if (resp["name"] == "lambda1") has_lambda1 = true;
      // Every model differentiates the architecture: K11's derivative in l1 is a number.
      if (resp["name"] == "K11") {
        EXPECT_TRUE(resp["derivative"]["mechanism.link_length_prrs_mm"].is_number()) << m["model"];
      }
      // K is homogeneous of degree 1 in Ksp, Krp, Ksm and E (docs/sensitivity.md).
      if (resp["name"].get<std::string>().rfind("lambda", 0) == 0 && resp["differentiable"].get<bool>()) {
        const auto& e = resp["elasticity"];
        const double sum = e["physical.s_joint_stiffness_n_per_m"].get<double>() +
                           e["physical.r_joint_stiffness_n_per_m"].get<double>() +
                           e["physical.servo_torsional_stiffness_n_m_per_rad"].get<double>() +
                           e["physical.youngs_modulus_pa"].get<double>();
        EXPECT_NEAR(sum, 1.0, 1e-8) << m["model"] << " " << resp["name"];
      }
    }
    EXPECT_TRUE(has_lambda1) << m["model"];
  }
  ASSERT_TRUE(j.contains("uncertainty"));
  EXPECT_EQ(j["uncertainty"]["monte_carlo_samples"], 50);
  EXPECT_EQ(j["uncertainty"]["models"].size(), 3u);
  for (const auto& m : j["uncertainty"]["models"]) {
    for (const auto& b : m["bands"]) EXPECT_EQ(b["samples"], 50) << m["model"] << " " << b["name"];
  }
}

TEST(SensitivityCli, OutWritesJsonMarkdownAndHtmlWithTornadoCharts) {
  const auto dir = pkm::testing::fresh_temp_path("sensitivity");
  const auto r =
      run("sensitivity " + shipped("config3_home.toml") + " --models paper fe_beam --out " + dir.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("held fixed: the pose coordinates q"), std::string::npos);
  EXPECT_NE(r.out.find("Model fe_beam"), std::string::npos);
  for (const char* f : {"sensitivity.json", "sensitivity.md", "sensitivity.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  std::ifstream in(dir / "sensitivity.html");
  std::stringstream text;
  text << in.rdbuf();
  const std::string html = text.str();
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("aria-label=\"elasticities of lambda1\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCli, TheReducedSolidLegGivesEveryInputWithEitherFaceCoupling) {
  // The default 1.5 mm tet10 links condensed into a fresh store. The two FE legs are independent
  // discretisations of the same leg: E, Krp, D, d and the architecture move K11 alike (within
  // 0.005 in elasticity; docs/measurements/2026-12-sensitivity.md), and l1's spread gives both
  // a first-order band; no Monte Carlo for this model (l1 changes its link bodies). With
  // distributing faces D and d are differentiated too, and D's spread alone gives the first-order band
  // |dK11/dD| sd(D) (the derivative per SI unit); the distributing faces spread the joint loads without stiffening the
  // tube's ends, and K11's elasticity in D is still the beam leg's within the same 0.005.
  const auto store = pkm::testing::fresh_temp_path("sensitivity-se");
  const auto k11_of = [&](const std::string& extra, nlohmann::json& bands) {
    const auto r = run("sensitivity " + shipped("default.toml") +
                           " --json --models fe_beam fe_solid_reduced --superelement-cache " + store.string() +
                           " --set sensitivity.monte_carlo_samples=20" + extra,
                       false);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out)["result"];
    EXPECT_EQ(j["models"].size(), 2u);
    EXPECT_EQ(j["models"][1]["model"], "fe_solid_reduced");
    std::map<std::string, nlohmann::json> k11;
    for (const auto& m : j["models"]) {
      for (const auto& resp : m["responses"])
        if (resp["name"] == "K11") k11[m["model"].get<std::string>()] = resp;
    }
    bands = j["uncertainty"]["models"];
    return k11;
  };
  nlohmann::json bands;
  const auto k11 = k11_of(" --set 'sensitivity.uncertain.l1={normal=[280, 0.01]}'", bands);
  const auto& solid = k11.at("fe_solid_reduced");
  EXPECT_TRUE(solid["derivative"]["fe.poisson_ratio"].is_number());
  for (const char* key :
       {"physical.youngs_modulus_pa", "physical.r_joint_stiffness_n_per_m", "physical.link_outer_diameter_mm",
        "physical.link_inner_diameter_mm", "mechanism.platform_side_mm", "mechanism.link_length_prrs_mm",
        "mechanism.link_length_prps_config1_mm", "mechanism.end_link_mm"}) {
    EXPECT_NEAR(solid["elasticity"][key].get<double>(), k11.at("fe_beam")["elasticity"][key].get<double>(), 0.005)
        << key;
  }
  ASSERT_EQ(bands[1]["model"], "fe_solid_reduced");
  for (const auto& b : bands[1]["bands"]) {
    EXPECT_EQ(b["samples"], 0) << b["name"];
    if (b["name"] == "K11") {
      EXPECT_TRUE(b["first_order_sd"].is_number()) << b.dump();
      const auto& beam = bands[0]["bands"];
      for (const auto& bb : beam) {
        if (bb["name"] == "K11") {
          EXPECT_NEAR(b["first_order_sd"].get<double>(), bb["first_order_sd"].get<double>(),
                      0.01 * bb["first_order_sd"].get<double>());
        }
      }
    }
  }
  const auto k11_distributing =
      k11_of(" --set 'fe.face_coupling=\"distributing\"' --set 'sensitivity.uncertain={D={normal=[10, 0.01]}}'", bands);
  const auto& distributing = k11_distributing.at("fe_solid_reduced");
  const auto& d_k11_d_outer = distributing["derivative"]["physical.link_outer_diameter_mm"];
  ASSERT_TRUE(d_k11_d_outer.is_number()) << distributing.dump();
  EXPECT_TRUE(distributing["derivative"]["physical.link_inner_diameter_mm"].is_number());
  std::cout << "[ figures  ] K11's elasticity in D: distributing faces "
            << distributing["elasticity"]["physical.link_outer_diameter_mm"].get<double>() << ", beam leg "
            << k11_distributing.at("fe_beam")["elasticity"]["physical.link_outer_diameter_mm"].get<double>() << "\n";
  EXPECT_NEAR(distributing["elasticity"]["physical.link_outer_diameter_mm"].get<double>(),
              k11_distributing.at("fe_beam")["elasticity"]["physical.link_outer_diameter_mm"].get<double>(), 0.005);
  int banded = 0;
  for (const auto& b : bands[1]["bands"]) {
    if (b["name"] == "K11") {
      ASSERT_TRUE(b["first_order_sd"].is_number()) << b.dump();
      EXPECT_NEAR(b["first_order_sd"].get<double>(), std::abs(d_k11_d_outer.get<double>()) * 1e-5,  // per m; sd 0.01 mm
                  1e-9 * b["first_order_sd"].get<double>());
      ++banded;
    }
  }
  EXPECT_EQ(banded, 1);
  std::filesystem::remove_all(store);
}

TEST(SensitivityCli, WithBondedJointSolidsTheJointSolidsOwnInputsAreListedAndRanked) {
  // The FE leg with the joints as bonded joint solids (coarse joint meshes, memory only): the
  // 24 inputs of the two joint solids in the JSON, every one differentiated (the housing along
  // the stud), and their table and the weakest eigenvalue's tornado in sensitivity.md.
  const auto out = pkm::testing::fresh_temp_path("sensitivity-joints");
  const auto r = run("sensitivity " + shipped("default.toml") +
                     " --json --models fe_beam --superelement-cache none --out " + out.string() +
                     " --set 'fe.joint_springs=\"bonded_solids\"' --set joints.mesh.element_size_mm=3"
                     " --set joints.mesh.interface_element_size_mm=1.5");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out)["result"];
  const auto& inputs = j["models"][0]["joint_inputs"];
  ASSERT_EQ(inputs.size(), 24u);
  int nulls = 0;
  std::map<std::string, double> lambda1;
  for (const auto& in : inputs) {
    const bool known = in["differentiated"].get<bool>();
    EXPECT_EQ(in["elasticity"]["lambda1"].is_null(), !known) << in["key"];
    if (!known) ++nulls;
    if (known) lambda1[in["key"].get<std::string>()] = in["elasticity"]["lambda1"].get<double>();
  }
  EXPECT_EQ(nulls, 0);
  EXPECT_TRUE(inputs[4]["key"] == "joints.spherical.ball_diameter_mm") << inputs[4].dump();
  // A longer eye arm and a wider gap soften the weakest direction, a thicker pin stiffens it.
  EXPECT_LT(lambda1.at("joints.revolute.arm_length_mm"), 0.0);
  EXPECT_LT(lambda1.at("joints.revolute.axial_gap_mm"), 0.0);
  EXPECT_GT(lambda1.at("joints.revolute.pin_diameter_mm"), 0.0);
  std::ifstream md(out / "sensitivity.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("Joint-solid inputs (fe_beam)"), std::string::npos);
  EXPECT_NE(text.str().find("joints.revolute.eye_thickness_mm"), std::string::npos);
  std::filesystem::remove_all(out);
}

TEST(SensitivityCli, WithContactTangentJointsEveryJointSolidInputIsDifferentiated) {
  // The FE leg with the joints' contact tangents (coarse joints at level 0, memory only): the
  // 24 joint-solid inputs in the JSON, the ten parts' E and nu and the fourteen dimensions all
  // differentiated; a stiffer part stiffens every diagonal entry; each dimension moves some
  // entry; the method and the report say how, and that the pairing and the penalty are held.
  const auto out = pkm::testing::fresh_temp_path("sensitivity-contact-joints");
  const auto r = run("sensitivity " + shipped("default.toml") +
                     " --json --models fe_beam --superelement-cache none --out " + out.string() +
                     " --set 'fe.joint_springs=\"contact_tangent_solids\"' --set joints.mesh.element_size_mm=3"
                     " --set joints.mesh.interface_element_size_mm=1.5 --set joints.contact.level=0"
                     " --set sensitivity.monte_carlo_samples=0");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out)["result"];
  const auto& model = j["models"][0];
  const std::string method = model["method"].get<std::string>();
  EXPECT_NE(method.find("the penalty eps and the stabilising springs held"), std::string::npos) << method;
  EXPECT_NE(method.find("the penalty's with the pairing held"), std::string::npos) << method;
  const auto& inputs = model["joint_inputs"];
  ASSERT_EQ(inputs.size(), 24u);
  int materials = 0, dimensions = 0;
  for (const auto& in : inputs) {
    const std::string key = in["key"].get<std::string>();
    const bool material = key.ends_with("_youngs_modulus_pa") || key.ends_with("_poisson_ratio");
    EXPECT_TRUE(in["differentiated"].get<bool>()) << key;
    if (!material) {
      double largest = 0.0;
      for (const char* entry : {"K11", "K22", "K33", "K44", "K55", "K66"}) {
        ASSERT_TRUE(in["elasticity"][entry].is_number()) << key << " " << entry;
        largest = std::max(largest, std::abs(in["elasticity"][entry].get<double>()));
      }
      EXPECT_GT(largest, 1e-4) << key << " moves no diagonal entry";
      ++dimensions;
      continue;
    }
    ++materials;
    if (!key.ends_with("_youngs_modulus_pa")) continue;
    for (const char* entry : {"K11", "K22", "K33", "K44", "K55", "K66"})
      EXPECT_GT(in["elasticity"][entry].get<double>(), 0.0) << key << " " << entry;
  }
  EXPECT_EQ(materials, 10);
  EXPECT_EQ(dimensions, 14);
  std::ifstream md(out / "sensitivity.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("Joint-solid inputs (fe_beam)"), std::string::npos);
  EXPECT_NE(text.str().find("the penalty's with the pairing held"), std::string::npos);
  std::filesystem::remove_all(out);
}

TEST(SensitivityCli, BadInputExitsOneOrTwoNamingIt) {
  auto r = run("sensitivity " + shipped("default.toml") + " --models fe_solid", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("fe_solid"), std::string::npos) << r.out;
  r = run("sensitivity " + shipped("default.toml") +
              " --set 'sensitivity.uncertain.Ksp={interval=[3e8,2e8]}' --models paper",
          true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("lower 3e+08 > upper 2e+08"), std::string::npos) << r.out;
  r = run("sensitivity " + shipped("default.toml") + " --set 'sensitivity.uncertain.Kxx={interval=[1,2]}'", true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("unknown input \"Kxx\""), std::string::npos) << r.out;
  r = run("sensitivity " + shipped("default.toml") + " --hold platform", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--hold"), std::string::npos) << r.out;
}

TEST(SensitivityCli, HoldStrokesMovesThePoseSoD0MovesK) {
  // At fixed q, D0 moves nothing; at fixed strokes it moves the pose and K33 with it.
  for (const char* hold : {"q", "strokes"}) {
    const auto r = run("sensitivity " + shipped("config3_home.toml") + " --json --models paper consistent --hold " +
                       hold + " --set sensitivity.monte_carlo_samples=0");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out)["result"];
    EXPECT_EQ(j["hold"], hold);
    EXPECT_NE(j["conventions"].get<std::string>().find(std::string(hold) == "q" ? "the pose coordinates q"
                                                                                : "the three actuator strokes"),
              std::string::npos);
    for (const auto& m : j["models"]) {
      for (const auto& resp : m["responses"]) {
        if (resp["name"] != "K33") continue;
        const double e = resp["elasticity"]["mechanism.zero_stroke_position_prrs_mm"].get<double>();
        if (std::string(hold) == "q") {
          EXPECT_EQ(e, 0.0) << m["model"];
        } else {
          EXPECT_GT(std::abs(e), 1.0) << m["model"];
        }
      }
    }
  }
}

}  // namespace
