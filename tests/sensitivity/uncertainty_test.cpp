// First-order bands against seeded Monte Carlo: equal for a small spread (to the Monte Carlo's
// own sampling error), different for a large one (the joint springs enter K nonlinearly); and
// the [sensitivity] section's errors, which name the key and the values.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "sensitivity/joint_solid_input.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::sensitivity {
namespace {

std::string case_text(const std::string& name) {
  std::ifstream in(std::string(PKM_SOURCE_DIR) + "/cases/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

casefile::CaseFile with_uncertainty(const std::string& section) {
  return casefile::parse_case(case_text("config1_home.toml") + "\n" + section, "config1_home+uncertainty");
}

const ResponseBand& band(const std::vector<ModelUncertainty>& u, const std::string& response) {
  for (const auto& b : u.at(0).bands) {
    if (b.name == response) return b;
  }
  throw std::runtime_error("no band " + response);
}

TEST(Uncertainty, FirstOrderEqualsMonteCarloForASmallSpread) {
  // +-0.2 % on Ksp and Krp, uniform: the responses are linear to ~1e-6 over that range, so the
  // first-order sd must equal the Monte Carlo sd to its sampling error, ~1/sqrt(2N) = 0.5 %
  // at N = 20000 (checked at 3 of those), and the means agree to 3 sd/sqrt(N).
  const auto c = with_uncertainty(
      "[sensitivity]\nmonte_carlo_samples = 20000\nseed = 7\n[sensitivity.uncertain]\n"
      "Ksp = { interval = [2.495e8, 2.505e8] }\nKrp = { interval = [0.7984e8, 0.8016e8] }\n");
  const auto state = casefile::resolve_state(c);
  const auto u = pipeline::case_uncertainty(c, state, {true, false, false}, *c.uncertainty);
  const double n = 20000.0;
  int checked = 0;
  for (const auto& b : u.at(0).bands) {
    if (!(b.first_order_sd > 1e-9 * std::abs(b.centre))) continue;  // a response these inputs do not move
    ++checked;
    EXPECT_NEAR(b.mc_sd / b.first_order_sd, 1.0, 3.0 / std::sqrt(2.0 * n)) << b.name;
    EXPECT_NEAR(b.mc_mean, b.centre, 3.0 * b.first_order_sd / std::sqrt(n)) << b.name;
  }
  EXPECT_GT(checked, 8);
}

TEST(Uncertainty, AManufacturingToleranceOnTheArchitectureFirstOrderEqualsMonteCarlo) {
  // +-0.02 mm on the link lengths l1 and l and on the platform side a, uniform (a machining
  // tolerance): each Monte Carlo sample solves the pose again with its own architecture, and
  // over that range the responses are linear to ~1e-6, so the first-order sd (from the
  // derivatives of the differentiated kinematics) equals the Monte Carlo sd to its sampling error.
  const auto c = with_uncertainty(
      "[sensitivity]\nmonte_carlo_samples = 20000\nseed = 11\n[sensitivity.uncertain]\n"
      "l1 = { interval = [279.98, 280.02] }\nl = { interval = [259.98, 260.02] }\n"
      "a = { interval = [279.98, 280.02] }\n");
  const auto state = casefile::resolve_state(c);
  const auto u = pipeline::case_uncertainty(c, state, {false, true, false}, *c.uncertainty);
  const double n = 20000.0;
  int checked = 0;
  for (const auto& b : u.at(0).bands) {
    if (!(b.first_order_sd > 1e-9 * std::abs(b.centre))) continue;
    ++checked;
    EXPECT_NEAR(b.mc_sd / b.first_order_sd, 1.0, 3.0 / std::sqrt(2.0 * n)) << b.name;
    EXPECT_NEAR(b.mc_mean, b.centre, 3.0 * b.first_order_sd / std::sqrt(n)) << b.name;
  }
  EXPECT_GT(checked, 8);
}

TEST(Uncertainty, FirstOrderMissesTheMonteCarloForALargeSpread) {
  // Ksp from the paper's 2.5e8 to the bonded extraction's 5.171e8 and Krp from 0.8e8 to
  // 4.769e8: ka = 1/(C' + 1/Ksp + 1/Krp) is concave in each, so the Monte Carlo mean of the
  // stiffest directions lies below K at the centres by many standard errors (Jensen), which the
  // first order (a linear response, mean = R(centre)) cannot show.
  const auto c = with_uncertainty(
      "[sensitivity]\nmonte_carlo_samples = 4000\nseed = 7\n[sensitivity.uncertain]\n"
      "Ksp = { interval = [2.5e8, 5.171e8] }\nKrp = { interval = [0.8e8, 4.769e8] }\n");
  const auto state = casefile::resolve_state(c);
  const auto u = pipeline::case_uncertainty(c, state, {true, false, false}, *c.uncertainty);
  const auto& b = band(u, "lambda6");
  const double standard_error = b.mc_sd / std::sqrt(4000.0);
  std::cout << fmt::format(
      "[ figures  ] lambda6: R(centre) {:.6g}, MC mean {:.6g} ({:.1f} standard errors below), "
      "first-order sd {:.4g} vs MC sd {:.4g}\n",
      b.centre, b.mc_mean, (b.centre - b.mc_mean) / standard_error, b.first_order_sd, b.mc_sd);
  EXPECT_GT(b.centre - b.mc_mean, 10.0 * standard_error);
}

void expect_case_error(const std::string& section, const std::vector<std::string>& named) {
  try {
    (void)with_uncertainty(section);
    ADD_FAILURE() << "accepted:\n" << section;
  } catch (const casefile::CaseError& e) {
    const std::string what = e.what();
    for (const auto& n : named) EXPECT_NE(what.find(n), std::string::npos) << "\"" << n << "\" not in: " << what;
  }
}

TEST(Uncertainty, BadInputsAreErrorsThatNameTheKeyAndTheValues) {
  expect_case_error("[sensitivity.uncertain]\nKsq = { interval = [1e8, 2e8] }\n",
                    {"config1_home+uncertainty", "[sensitivity.uncertain] Ksq", "unknown input", "Ksp"});
  expect_case_error("[sensitivity.uncertain]\nKsp = { interval = [3e8, 2e8] }\n", {"Ksp", "lower 3e+08 > upper 2e+08"});
  expect_case_error("[sensitivity.uncertain]\nKsp = { interval = [nan, 2e8] }\n",
                    {"[sensitivity.uncertain] Ksp", "interval [nan, 2e+08]: both numbers must be finite"});
  expect_case_error("[sensitivity.uncertain]\nE = { normal = [2e11, inf] }\n",
                    {"[sensitivity.uncertain] E", "normal [2e+11, inf]: both numbers must be finite"});
  expect_case_error("[sensitivity.uncertain]\nKrp = { normal = [0.8e8, 0.3e8] }\n",
                    {"Krp", "normal", "mean 8e+07, sd 3e+07", "1e-9"});
  expect_case_error("[sensitivity.uncertain]\n\"physical.link_inner_diameter_mm\" = { interval = [-1, 7] }\n",
                    {"physical.link_inner_diameter_mm", "[-1, 7]", ">= 0"});
  expect_case_error("[sensitivity.uncertain]\nE = { interval = [1e11, 2e11], normal = [2e11, 1e9] }\n",
                    {"[sensitivity.uncertain] E", "exactly one of"});
  expect_case_error(
      "[sensitivity.uncertain]\nE = { interval = [1e11, 2e11] }\n\"physical.youngs_modulus_pa\" = { "
      "interval = [1e11, 2e11] }\n",
      {"uncertain twice"});
  expect_case_error("[sensitivity]\nmonte_carlo_samples = -3\n", {"monte_carlo_samples", "-3"});
  expect_case_error("[sensitivity]\nsolid_monte_carlo_samples = -2\n", {"solid_monte_carlo_samples", "-2"});
  // The joint solids' inputs: their domains, their units (mm in the case), twice by key and symbol.
  expect_case_error("[sensitivity.uncertain]\nKsq = { interval = [1e8, 2e8] }\n",
                    {"joints.revolute.eye_thickness_mm", "the FE legs whose joints are the joint solids"});
  expect_case_error("[sensitivity.uncertain]\n\"joints.revolute.pin_diameter_mm\" = { interval = [-0.1, 5] }\n",
                    {"joints.revolute.pin_diameter_mm", "[-0.0001, 0.005]", "R d_pin", "> 0"});
  expect_case_error("[sensitivity.uncertain]\n\"joints.spherical.stud_poisson_ratio\" = { interval = [0.3, 0.6] }\n",
                    {"joints.spherical.stud_poisson_ratio", "S nu_stud", "in (-1, 0.5)"});
  expect_case_error(
      "[sensitivity.uncertain]\n\"joints.revolute.eye_youngs_modulus_pa\" = { normal = [2.1e11, 5e10] }\n",
      {"joints.revolute.eye_youngs_modulus_pa", "mean 2.1e+11, sd 5e+10", "1e-9"});
  expect_case_error(
      "[sensitivity.uncertain]\n\"joints.revolute.eye_thickness_mm\" = { interval = [7.9, 8.1] }\n\"R t_eye\" = { "
      "interval = [7.9, 8.1] }\n",
      {"joints.revolute.eye_thickness_mm is uncertain twice"});
  // A spread that leaves the joint's valid geometry (the pin wider than the eye's 12 mm at the
  // interval's upper end; the housing's top above the neck's exit at mean + 6 sd).
  expect_case_error(
      "[sensitivity.uncertain]\n\"joints.revolute.pin_diameter_mm\" = { interval = [4, 13] }\n",
      {"[sensitivity.uncertain] joints.revolute.pin_diameter_mm", "= 13 mm (in the spread)", "not valid"});
  expect_case_error("[sensitivity.uncertain]\n\"S top_hsg\" = { normal = [2.5, 0.3] }\n",
                    {"joints.spherical.housing_top_mm = 4.3 mm (in the spread)", "not valid"});
}

TEST(Uncertainty, EverySampleDrawsEveryInputInOrderAndFewerSamplesAreTheFirstOfMore) {
  // A joint solid's input between two case inputs: each sample draws all three, the joint's
  // value (its table index, in SI) apart from the case inputs, each within its interval; 12
  // samples are the first 12 of 60 (the joint-solid legs draw the first of the others' samples).
  const auto c = with_uncertainty(
      "[sensitivity]\nseed = 11\n[sensitivity.uncertain]\nKsp = { interval = [2e8, 3e8] }\n"
      "\"R t_eye\" = { interval = [7.9, 8.1] }\nKrp = { normal = [0.8e8, 1e6] }\n");
  auto spec = *c.uncertainty;
  const auto centre = pipeline::case_inputs(c);
  spec.monte_carlo_samples = 60;
  const auto many = draw_samples(spec, centre);
  spec.monte_carlo_samples = 12;
  const auto few = draw_samples(spec, centre);
  ASSERT_EQ(many.size(), 60u);
  ASSERT_EQ(few.size(), 12u);
  const std::size_t eye = *find_joint_solid_input("R t_eye");
  double krp_mean = 0.0;
  for (std::size_t i = 0; i < many.size(); ++i) {
    const auto& s = many[i];
    ASSERT_EQ(s.joint_values.size(), 1u);
    EXPECT_EQ(s.joint_values[0].first, eye);
    EXPECT_GE(s.joint_values[0].second, 7.9e-3);
    EXPECT_LE(s.joint_values[0].second, 8.1e-3);
    EXPECT_GE(s.inputs.physical.s_joint_stiffness_n_per_m, 2e8);
    EXPECT_LE(s.inputs.physical.s_joint_stiffness_n_per_m, 3e8);
    EXPECT_EQ(s.inputs.physical.youngs_modulus_pa, centre.physical.youngs_modulus_pa);  // not uncertain
    krp_mean += s.inputs.physical.r_joint_stiffness_n_per_m / 60.0;
    if (i < few.size()) {
      EXPECT_EQ(few[i].joint_values, s.joint_values) << i;
      EXPECT_EQ(few[i].inputs.physical.s_joint_stiffness_n_per_m, s.inputs.physical.s_joint_stiffness_n_per_m) << i;
      EXPECT_EQ(few[i].inputs.physical.r_joint_stiffness_n_per_m, s.inputs.physical.r_joint_stiffness_n_per_m) << i;
    }
  }
  EXPECT_NEAR(krp_mean, 0.8e8, 4.0 * 1e6 / std::sqrt(60.0));
  EXPECT_NE(many[0].joint_values, many[1].joint_values);
}

TEST(Uncertainty, AJointSolidsInputIsReadInSiAndEntersTheBandsThroughTheJointDerivatives) {
  // The housing's top may lie below the ball's centre: any finite offset is in its domain.
  const auto c = with_uncertainty(
      "[sensitivity.uncertain]\n\"R t_eye\" = { interval = [7.9, 8.3] }\n\"joints.spherical.housing_top_mm\" = { "
      "normal = [-1, 0.5] }\nKsp = { normal = [2.5e8, 1e7] }\n");
  ASSERT_TRUE(c.uncertainty);
  const auto& in = c.uncertainty->inputs;
  ASSERT_EQ(in.size(), 3u);
  EXPECT_TRUE(in[0].is_joint());
  EXPECT_EQ(in[0].key(), "joints.revolute.eye_thickness_mm");
  EXPECT_EQ(in[0].si_unit(), "m");
  EXPECT_DOUBLE_EQ(in[0].centre(), 8.1e-3);
  EXPECT_DOUBLE_EQ(in[1].centre(), -1e-3);
  EXPECT_FALSE(in[2].is_joint());
  // A response with joint derivatives, one without (a model the joint solids do not enter) and
  // one whose derivative in the housing's top is not differentiated.
  Response with, without, unknown;
  with.name = "with", without.name = "without", unknown.name = "unknown";
  with.derivative[slot(Input::s_joint_stiffness)] = without.derivative[slot(Input::s_joint_stiffness)] = 2e-2;
  unknown.derivative[slot(Input::s_joint_stiffness)] = 2e-2;
  const auto t_eye = *find_joint_solid_input("R t_eye"), top = *find_joint_solid_input("S top_hsg");
  with.joint_derivative.assign(joint_solid_input_table().size(), 0.0);
  with.joint_derivative[t_eye] = 3e6;
  with.joint_derivative[top] = -1e6;
  unknown.joint_derivative = with.joint_derivative;
  unknown.joint_derivative[top] = std::nan("");
  const auto bands = first_order_bands({with, without, unknown}, *c.uncertainty);
  const double sd_t = 0.4e-3 / std::sqrt(12.0), sd_top = 0.5e-3, sd_ksp = 1e7;
  EXPECT_NEAR(bands[0].first_order_sd,
              std::sqrt(std::pow(3e6 * sd_t, 2) + std::pow(1e6 * sd_top, 2) + std::pow(2e-2 * sd_ksp, 2)),
              1e-12 * bands[0].first_order_sd);
  EXPECT_NEAR(bands[0].linear_high - bands[0].linear_low, 2.0 * (3e6 * 0.2e-3 + 1e6 * 1.5e-3 + 2e-2 * 3e7),
              1e-12 * (bands[0].linear_high - bands[0].linear_low));
  EXPECT_NEAR(bands[1].first_order_sd, 2e-2 * sd_ksp, 1e-12 * bands[1].first_order_sd);
  EXPECT_TRUE(std::isnan(bands[2].first_order_sd));
  // Whether the spread moves a model: Ksp does; t_eye alone moves only the one with joint
  // derivatives.
  EXPECT_TRUE(spread_moves({without}, *c.uncertainty));
  UncertaintySpec joint_only = *c.uncertainty;
  joint_only.inputs.resize(1);
  EXPECT_FALSE(spread_moves({without}, joint_only));
  EXPECT_TRUE(spread_moves({with}, joint_only));
}

}  // namespace
}  // namespace pkm::sensitivity
