// The analytic models' exact derivatives against central finite differences at both homes and
// 20 random poses per configuration, for every reading of the paper's model and every input,
// the architecture included; inputs a model does not use have derivatives that are exactly zero.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../analytic/random_poses.hpp"
#include "analytic/component_stiffness.hpp"
#include "casefile/case_file.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "sensitivity/analytic_derivatives.hpp"
#include "sensitivity_fd.hpp"

namespace pkm::sensitivity {
namespace {

// The responses at the inputs v, the pose q of `s` solved again from v.mechanism (so a central
// difference in a, l1, l, L, b or D0 moves the joint frames as the leg would).
std::vector<Response> responses_at(const analytic::ModelOptions& o, const InputValues& v, const geometry::LegState& s) {
  const auto state = geometry::inverse_kinematics(v.mechanism, s.coordinates);
  const auto c = analytic::resolve_constants(v.physical, o, v.mechanism.platform_side_m);
  const auto d = analytic_stiffness_derivatives(c, v.physical, state);
  return stiffness_responses(d.result.stiffness, d.dk, v);
}

struct Reading {
  std::string name;
  analytic::ModelOptions options;
};

std::vector<Reading> readings() {
  std::vector<Reading> out;
  out.push_back({"paper", analytic::default_options(analytic::ModelKind::paper)});
  out.push_back({"consistent", analytic::default_options(analytic::ModelKind::consistent)});
  auto o = analytic::default_options(analytic::ModelKind::paper);
  o.actuation_combination = analytic::ActuationCombination::parallel;
  out.push_back({"paper, parallel Eq. 43a", o});
  o = analytic::default_options(analytic::ModelKind::paper);
  o.drive_compliance_sign = analytic::DriveComplianceSign::absolute_projection;
  o.section = analytic::LinkSection::table2_rounded;
  o.reference_point = analytic::ReferencePoint::end_link_tip;
  out.push_back({"paper, |k.s1|, rounded section, about the end-link tip", o});
  o = analytic::default_options(analytic::ModelKind::consistent);
  o.homogenisation = analytic::Homogenisation::none;
  o.reference_point = analytic::ReferencePoint::platform_centre;
  out.push_back({"consistent, physical, about the platform centre", o});
  o = analytic::default_options(analytic::ModelKind::paper);
  o.units = analytic::UnitReading::millimetre_lengths;
  o.homogenisation = analytic::Homogenisation::multiply;
  o.actuation_row_scaling = analytic::ActuationRowScaling::none;
  out.push_back({"paper, millimetre lengths, multiplied, unscaled rows", o});
  o = analytic::default_options(analytic::ModelKind::consistent);
  o.characteristic_length_m = 0.2;
  o.reference_point = analytic::ReferencePoint::end_link_tip;
  out.push_back({"consistent, a = 0.2 m given, about the end-link tip", o});
  return out;
}

// The home of the configuration (with its case's architecture) and 20 random poses (Table 1's).
struct PoseAndInputs {
  geometry::LegState state;
  InputValues inputs;
};

std::vector<PoseAndInputs> poses(geometry::Configuration conf) {
  const std::string home = conf == geometry::Configuration::I ? "config1_home.toml" : "config3_home.toml";
  const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + home);
  InputValues at_home;
  at_home.mechanism = c.mechanism;
  std::vector<PoseAndInputs> out{{casefile::resolve_state(c), at_home}};
  for (const auto& s : analytic::testing::random_states(conf, 20, 11)) out.push_back({s, InputValues{}});
  return out;
}

TEST(AnalyticSensitivity, EveryDerivativeEqualsCentralDifferencesAtTheHomesAndRandomPoses) {
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto states = poses(conf);
    ASSERT_EQ(states.size(), 21u);
    for (const auto& reading : readings()) {
      testing::Worst worst;
      for (std::size_t i = 0; i < states.size(); ++i) {
        const auto& [s, v] = states[i];
        const auto exact = responses_at(reading.options, v, s);
        const auto where = fmt::format("{}, configuration {}, pose {}", reading.name, geometry::to_string(conf), i);
        worst.merge(testing::expect_matches_central_differences(
            exact, v, [&](const InputValues& x) { return responses_at(reading.options, x, s); }, where));
      }
      std::cout << fmt::format(
          "[ figures  ] {}, configuration {}: largest |exact - central| / |exact| = {:.2e} (physical inputs), "
          "{:.2e} (architecture, extrapolated); where the difference resolves the derivative to 1e-7, 21 poses\n",
          reading.name, geometry::to_string(conf), worst.physical, worst.geometric);
    }
  }
}

// The responses at the inputs v with the strokes of `s` held: the pose solved by the forward
// kinematics from s's q with v.mechanism (converged to 1e-14 m on D).
std::vector<Response> responses_at_strokes(const analytic::ModelOptions& o, const InputValues& v,
                                           const geometry::LegState& s) {
  geometry::ForwardKinematicsOptions tight;
  tight.tolerance_m = 1e-14;
  const auto state =
      geometry::forward_kinematics(v.mechanism, s.coordinates.configuration, s.strokes_m(), s.coordinates, tight).state;
  const auto c = analytic::resolve_constants(v.physical, o, v.mechanism.platform_side_m);
  const auto d = analytic_stiffness_derivatives(c, v.physical, state, PoseHold::strokes);
  return stiffness_responses(d.result.stiffness, d.dk, v);
}

TEST(AnalyticSensitivity, AtFixedStrokesEveryDerivativeEqualsCentralDifferencesOfTheForwardKinematics) {
  // Holding the strokes, the architecture moves the pose: dq = -J^-1 ds/dp. D0 now moves K.
  // Step h = 2.5e-5 p: at random pose 7 of configuration I the pose moves fast with l1 and D0
  // (the forward kinematics is near a fold), and the extrapolation's O(h^4) truncation is
  // 4.8e-6 of dK13/dl1 at h = 1e-4 p and 1.2e-3 at 4e-4 p.
  testing::FdTolerance tol;
  tol.relative_step = 2.5e-5;
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto states = poses(conf);
    for (const auto& reading : {readings()[0], readings()[1], readings()[3]}) {
      testing::Worst worst;
      double d0_moves = 0.0;
      for (std::size_t i = 0; i < states.size(); ++i) {
        const auto& [s, v] = states[i];
        const auto exact = responses_at_strokes(reading.options, v, s);
        for (const auto& r : exact) {
          if (r.differentiable)
            d0_moves += std::abs(r.derivative[static_cast<std::size_t>(index(Input::zero_stroke_prrs))]);
        }
        worst.merge(testing::expect_matches_central_differences(
            exact, v, [&](const InputValues& x) { return responses_at_strokes(reading.options, x, s); },
            fmt::format("{}, at fixed strokes, configuration {}, pose {}", reading.name, geometry::to_string(conf), i),
            tol));
      }
      EXPECT_GT(d0_moves, 0.0) << "at fixed strokes D0 moves the pose and K";
      std::cout << fmt::format(
          "[ figures  ] {}, at fixed strokes, configuration {}: largest |exact - central| / |exact| = {:.2e} "
          "(architecture, extrapolated, 21 poses)\n",
          reading.name, geometry::to_string(conf), worst.geometric);
    }
  }
}

TEST(AnalyticSensitivity, InputsAModelDoesNotUseHaveExactlyZeroDerivatives) {
  const InputValues v;
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto s = analytic::testing::random_states(conf, 1, 3).at(0);
    for (const auto& reading : readings()) {
      const auto exact = responses_at(reading.options, v, s);
      // At fixed q, D0 moves only the stroke reading; each configuration uses one PR(P)S link
      // length; b moves only the end-link tip.
      std::vector<Input> unused{
          Input::poisson_ratio, Input::zero_stroke_prrs, Input::zero_stroke_prps,
          conf == geometry::Configuration::I ? Input::link_length_prps_iii : Input::link_length_prps_i};
      if (reading.options.reference_point != analytic::ReferencePoint::end_link_tip) unused.push_back(Input::end_link);
      if (reading.options.section == analytic::LinkSection::exact_tube) {
        unused.insert(unused.end(), {Input::link_area, Input::link_bending_inertia});
      } else {
        unused.insert(unused.end(), {Input::link_outer_diameter, Input::link_inner_diameter});
      }
      for (const auto& r : exact) {
        if (!r.differentiable) continue;
        for (Input i : unused) {
          EXPECT_EQ(r.derivative[static_cast<std::size_t>(index(i))], 0.0)
              << reading.name << ": " << r.name << " / " << info(i).symbol;
        }
      }
      // And every input it does use moves K (no derivative lost): the diagonal of K.
      for (int k = 0; k < kInputCount; ++k) {
        const auto i = static_cast<Input>(k);
        if (std::find(unused.begin(), unused.end(), i) != unused.end()) continue;
        const bool omitted_drive = reading.options.drive_compliance_sign == analytic::DriveComplianceSign::omitted;
        double sum = 0.0;
        for (const auto& r : exact) {
          if (r.differentiable) sum += std::abs(r.derivative[static_cast<std::size_t>(k)]);
        }
        if (!omitted_drive) {
          EXPECT_GT(sum, 0.0) << reading.name << ": " << info(i).symbol;
        }
      }
    }
  }
}

TEST(AnalyticSensitivity, StiffnessIsHomogeneousOfDegreeOneInTheModuliSoTheirElasticitiesSumToTheDegree) {
  // Scaling Ksp, Krp, Ksm and E by t scales every compliance (1/Ksp, 1/Krp, C = mu_c ds p / (2 Ksm),
  // l/(AE)) by 1/t and Kc = 3 E Iz / l^3 by t: K(t p) = t K(p). Euler's theorem then gives
  // sum_p p dK/dp = K, i.e. the four elasticities of every entry and eigenvalue sum to 1.
  const InputValues v;
  for (const auto& reading : readings()) {
    for (const auto& s : analytic::testing::random_states(geometry::Configuration::III, 4, 9)) {
      const auto all = responses_at(reading.options, v, s);
      for (const auto& r : all) {
        if (!r.differentiable) continue;
        // det K is of degree 6, trace(K^-1) of degree -1, the KSI of degree 0.
        const double degree = r.name == "det" ? 6.0 : r.name == "trace_compliance" ? -1.0 : r.name == "ksi" ? 0.0 : 1.0;
        double sum = 0.0;
        for (Input i : {Input::s_joint_stiffness, Input::r_joint_stiffness, Input::servo_torsional_stiffness,
                        Input::youngs_modulus}) {
          sum += r.elasticity[static_cast<std::size_t>(index(i))];
        }
        // The elasticities carry the rounding of their derivative relative to R (sensitivity_fd.hpp).
        const double allowed = 1e-10 + 16.0 * testing::rounding(all, r, testing::FdTolerance{}.eps) / std::abs(r.value);
        EXPECT_NEAR(sum, degree, allowed) << reading.name << ": " << r.name;
      }
    }
  }
}

}  // namespace
}  // namespace pkm::sensitivity
