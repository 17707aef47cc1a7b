// The reduced solid leg's adjoint derivatives (links as superelements, E and nu on the fields
// recovered from their boundaries) against central finite differences of the leg rebuilt at
// each perturbed input, its superelements condensed anew for E and nu; Euler's theorem; and the
// inputs it does not differentiate, which the report and the JSON mark.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "../analytic/random_poses.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/superelement_store.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"
#include "sensitivity_fd.hpp"

namespace pkm::sensitivity {
namespace {

// The homes with a coarse link mesh (4 mm tet10): the superelements are condensed in memory.
casefile::CaseFile coarse_home(geometry::Configuration conf) {
  const std::string home = conf == geometry::Configuration::I ? "config1_home.toml" : "config3_home.toml";
  return casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + home, {"fe.element_size_mm=4"});
}

const pipeline::SensitivityModels kReduced{false, false, false, PoseHold::coordinates, true};

std::vector<Response> reduced_responses(const casefile::CaseFile& c, const geometry::LegState& s) {
  const auto state = geometry::inverse_kinematics(c.mechanism, s.coordinates);
  return pipeline::case_sensitivity(c, state, kReduced).at(0).responses;
}

TEST(FeSolidReducedSensitivity, AdjointDerivativesEqualCentralDifferencesOfTheRebuiltLeg) {
  // The bar of the FE beam leg: 1e-6 of the derivative plus the difference's rounding
  // u cond(K) ||K|| / h. E, nu, Ksp, Krp, the drive; A and Iz (not used: exactly zero both ways).
  pipeline::use_superelement_folder("");
  testing::FdTolerance tol;
  tol.eps = 1.1e-16;
  tol.scale_with_condition = true;
  tol.compared = solid_leg_differentiates;
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = coarse_home(conf);
    std::vector<geometry::LegState> states{casefile::resolve_state(c)};
    states.push_back(analytic::testing::random_states(conf, 1, 23).at(0));
    const InputValues v = pipeline::case_inputs(c);
    testing::Worst worst;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto exact = reduced_responses(c, states[i]);
      worst.merge(testing::expect_matches_central_differences(
          exact, v,
          [&](const InputValues& x) { return reduced_responses(pipeline::case_with_inputs(c, x), states[i]); },
          fmt::format("fe_solid_reduced, configuration {}, pose {}", geometry::to_string(conf), i), tol));
    }
    std::cout << fmt::format(
        "[ figures  ] fe_solid_reduced, configuration {}: largest |adjoint - central| / |adjoint| = {:.2e} where the "
        "difference resolves the derivative to 1e-7 (home and one random pose)\n",
        geometry::to_string(conf), worst.physical);
  }
}

TEST(FeSolidReducedSensitivity, StiffnessIsHomogeneousOfDegreeOneInTheModuliAndTheRestIsMarked) {
  // The link solids are linear in E at fixed nu and the springs in Ksp, Krp and the drive:
  // the four elasticities of every entry and eigenvalue sum to 1. The tube's diameters and the
  // architecture move the mesh: not differentiated, NaN in the responses and flagged.
  pipeline::use_superelement_folder("");
  const auto c = coarse_home(geometry::Configuration::I);
  const auto m = pipeline::case_sensitivity(c, casefile::resolve_state(c), kReduced).at(0);
  EXPECT_EQ(m.model, "fe_solid_reduced");
  int checked = 0;
  for (const auto& r : m.responses) {
    for (int k = 0; k < kInputCount; ++k) {
      const auto input = static_cast<Input>(k);
      EXPECT_EQ(m.differentiated[static_cast<std::size_t>(k)], solid_leg_differentiates(input));
      if (!solid_leg_differentiates(input)) {
        EXPECT_TRUE(std::isnan(r.derivative[static_cast<std::size_t>(k)])) << r.name << " / " << info(input).symbol;
      }
    }
    if (!r.differentiable || r.name == "det" || r.name == "trace_compliance" || r.name == "ksi") continue;
    // Euler: sum_p p dR/dp = R, to 1e-8 of R plus the rounding of an FE K's entries and
    // eigenvalues, u cond(K) ||K|| (sensitivity_fd.hpp), which dominates for a small coupling.
    double sum = 0.0;
    for (Input i :
         {Input::s_joint_stiffness, Input::r_joint_stiffness, Input::servo_torsional_stiffness, Input::youngs_modulus})
      sum += r.elasticity[slot(i)] * r.value;
    EXPECT_NEAR(sum, r.value, 1e-8 * std::abs(r.value) + testing::rounding(m.responses, r, 1.1e-16, true)) << r.name;
    EXPECT_EQ(r.derivative[slot(Input::link_area)], 0.0) << r.name;  // printed A: not used by an FE leg
    ++checked;
  }
  EXPECT_GT(checked, 15);
  EXPECT_FALSE(solid_leg_differentiates(Input::link_outer_diameter));
  EXPECT_FALSE(solid_leg_differentiates(Input::platform_side));
  EXPECT_TRUE(solid_leg_differentiates(Input::poisson_ratio));
}

}  // namespace
}  // namespace pkm::sensitivity
