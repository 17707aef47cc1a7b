// The FE beam leg's adjoint derivatives against central finite differences of the FE leg
// (rebuilt, remeshed by Gmsh and solved at each perturbed input, the architecture included) at
// both homes and 20 random poses per configuration, and against direct differentiation
// (K dU = -dK U solved for each unit load) for the physical inputs.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "../analytic/random_poses.hpp"
#include "casefile/case_file.hpp"
#include "direct_differentiation.hpp"
#include "fem/beam3d.hpp"
#include "fem/spring6.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"
#include "sensitivity/fe_beam_derivatives.hpp"
#include "sensitivity_fd.hpp"

namespace pkm::sensitivity {
namespace {

casefile::CaseFile home_case(geometry::Configuration conf) {
  const std::string home = conf == geometry::Configuration::I ? "config1_home.toml" : "config3_home.toml";
  return casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + home);
}

// The responses of the case, the pose q of `s` solved again from c.mechanism (so a central
// difference in the architecture rebuilds and remeshes the leg as it would be).
std::vector<Response> fe_responses(const casefile::CaseFile& c, const geometry::LegState& s) {
  const auto state = geometry::inverse_kinematics(c.mechanism, s.coordinates);
  return pipeline::case_sensitivity(c, state, {false, false, true}).at(0).responses;
}

// The central differences' tolerance for the FE leg: K's rounding u cond(K) ||K||.
testing::FdTolerance fe_tolerance() {
  testing::FdTolerance tol;
  tol.eps = 1.1e-16;
  tol.scale_with_condition = true;
  return tol;
}

TEST(FeBeamSensitivity, AdjointDerivativesEqualCentralDifferencesAtTheHomesAndRandomPoses) {
  // The FE leg's condensed K is C^-1 of the solved compliance, so its rounding grows with
  // cond(K) (sensitivity_fd.hpp). At random pose 2 of configuration I (cond 1.5e6) the
  // adjoint-vs-central discrepancy in dK11/dKsp is 8.5e-5, 7.6e-6 and 8.7e-7 at h = 1e-2, 3e-3
  // and 1e-3 of p (truncation, as for the analytic model) and then grows again with sign flips,
  // -7.3e-6, +3.1e-6 and -2.5e-5 at 1e-4, 3e-5 and 1e-5 (rounding): ~5e-11 ||K|| there, under the
  // bound u cond(K) ||K|| = 1.6e-10 ||K|| the allowance takes (u the unit roundoff). The adjoint
  // itself equals direct differentiation to 3e-12 (AdjointEqualsDirectDifferentiation).
  const testing::FdTolerance tol = fe_tolerance();
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = home_case(conf);
    std::vector<geometry::LegState> states{casefile::resolve_state(c)};
    for (const auto& s : analytic::testing::random_states(conf, 20, 11)) states.push_back(s);
    ASSERT_EQ(states.size(), 21u);
    const InputValues v = pipeline::case_inputs(c);
    testing::Worst worst;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto& s = states[i];
      const auto exact = fe_responses(c, s);
      worst.merge(testing::expect_matches_central_differences(
          exact, v, [&](const InputValues& x) { return fe_responses(pipeline::case_with_inputs(c, x), s); },
          fmt::format("fe_beam, configuration {}, pose {}", geometry::to_string(conf), i), tol));
    }
    std::cout << fmt::format(
        "[ figures  ] fe_beam, configuration {}: largest |adjoint - central| / |adjoint| = {:.2e} (physical "
        "inputs), {:.2e} (architecture, extrapolated); where the difference resolves the derivative to 1e-7, 21 "
        "poses\n",
        geometry::to_string(conf), worst.physical, worst.geometric);
  }
}

TEST(FeBeamSensitivity, TheArchitectureAboutTheTipAndTheCentreEqualsCentralDifferences) {
  // The reference point moves with the architecture about the end-link tip (b too) and the
  // platform centre; a given a has no homogenisation derivative, a physical K none at all.
  const testing::FdTolerance tol = fe_tolerance();
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    for (int variant = 0; variant < 2; ++variant) {
      auto c = home_case(conf);
      if (variant == 0) {
        c.analytic.reference_point = analytic::ReferencePoint::end_link_tip;
        c.analytic.characteristic_length_m = 0.2;
      } else {
        c.analytic.reference_point = analytic::ReferencePoint::platform_centre;
        c.analytic.homogenisation = analytic::Homogenisation::none;
      }
      std::vector<geometry::LegState> states{casefile::resolve_state(c)};
      for (const auto& s : analytic::testing::random_states(conf, 2, 5)) states.push_back(s);
      const InputValues v = pipeline::case_inputs(c);
      for (std::size_t i = 0; i < states.size(); ++i) {
        const auto exact = fe_responses(c, states[i]);
        if (variant == 0) {
          bool b_moves = false;
          for (const auto& r : exact)
            b_moves = b_moves || r.derivative[static_cast<std::size_t>(index(Input::end_link))] != 0.0;
          EXPECT_TRUE(b_moves) << "about the tip, b must move K";
        }
        (void)testing::expect_matches_central_differences(
            exact, v, [&](const InputValues& x) { return fe_responses(pipeline::case_with_inputs(c, x), states[i]); },
            fmt::format("fe_beam, configuration {}, {}, pose {}", geometry::to_string(conf),
                        variant == 0 ? "about the tip, a = 0.2 m" : "about o1, physical", i),
            tol);
      }
    }
  }
}

TEST(FeBeamSensitivity, AtFixedStrokesTheArchitecturesDerivativesEqualCentralDifferences) {
  const testing::FdTolerance tol = fe_tolerance();
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = home_case(conf);
    std::vector<geometry::LegState> states{casefile::resolve_state(c)};
    for (const auto& s : analytic::testing::random_states(conf, 2, 5)) states.push_back(s);
    const InputValues v = pipeline::case_inputs(c);
    // The pose at the strokes of s for the architecture of x (forward kinematics from s's q).
    const auto at_strokes = [](const casefile::CaseFile& x, const geometry::LegState& s) {
      geometry::ForwardKinematicsOptions tight;
      tight.tolerance_m = 1e-14;
      const auto state =
          geometry::forward_kinematics(x.mechanism, s.coordinates.configuration, s.strokes_m(), s.coordinates, tight)
              .state;
      pipeline::SensitivityModels fe_only{false, false, true, PoseHold::strokes};
      return pipeline::case_sensitivity(x, state, fe_only).at(0).responses;
    };
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto exact = at_strokes(c, states[i]);
      (void)testing::expect_matches_central_differences(
          exact, v, [&](const InputValues& x) { return at_strokes(pipeline::case_with_inputs(c, x), states[i]); },
          fmt::format("fe_beam, at fixed strokes, configuration {}, pose {}", geometry::to_string(conf), i), tol);
    }
  }
}

// -dK U for the unit-load displacements U, for an input on which the elements depend linearly
// (dK_e = K_e / q for the beams (q = E, at fixed nu) or for the springs of one part (q = Ksp)).
Eigen::MatrixXd pseudo_loads(const mesh::LegFeModel& leg, const Eigen::MatrixXd& u, Input input, double q) {
  const fem::Model& m = leg.model;
  const fem::DofMap dofs(m);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(u.rows(), u.cols());
  auto scatter = [&](const auto& d, const auto& k) {
    Eigen::MatrixXd ue(d.size(), u.cols());
    for (std::size_t i = 0; i < d.size(); ++i) ue.row(static_cast<Eigen::Index>(i)) = u.row(d[i]);
    const Eigen::MatrixXd fe = -(k * ue) / q;
    for (std::size_t i = 0; i < d.size(); ++i) f.row(d[i]) += fe.row(static_cast<Eigen::Index>(i));
  };
  if (input == Input::youngs_modulus) {
    for (const auto& b : m.beams()) {
      std::array<std::int64_t, 12> d{};
      for (int c = 0; c < 6; ++c) {
        d[static_cast<std::size_t>(c)] = dofs.dof(b.a, c);
        d[static_cast<std::size_t>(6 + c)] = dofs.dof(b.b, c);
      }
      scatter(d, fem::beam_global_stiffness(m.node(b.a).position, m.node(b.b).position, b.orientation, b.material,
                                            b.section, b.theory));
    }
  } else {
    for (std::size_t s = 0; s < m.springs().size(); ++s) {
      const auto& name = leg.part_names[static_cast<std::size_t>(leg.spring_part[s])];
      if (name.find("_s_joint") == std::string::npos) continue;
      const auto& sp = m.springs()[s];
      std::array<std::int64_t, 12> d{};
      for (int c = 0; c < 6; ++c) {
        d[static_cast<std::size_t>(c)] = dofs.dof(sp.a, c);
        d[static_cast<std::size_t>(6 + c)] = dofs.dof(sp.b, c);
      }
      scatter(d, fem::spring_pair_stiffness(sp.local_stiffness, sp.frame));
    }
  }
  return f;
}

TEST(FeBeamSensitivity, AdjointEqualsDirectDifferentiation) {
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = home_case(conf);
    const auto ev = testing::fe_leg_at_case_pose(c, casefile::FeDiscretisation::beam);
    const InputValues v = pipeline::case_inputs(c);
    const auto adj = fe_beam_stiffness_derivatives(ev->leg, ev->unit_loads, ev->condensation, v);
    for (Input input : {Input::youngs_modulus, Input::s_joint_stiffness}) {
      const Eigen::MatrixXd f = pseudo_loads(ev->leg, ev->unit_loads.displacements, input, value(v, input));
      const core::Matrix6 direct = testing::direct_stiffness_derivative(*ev, f);  // K_r dU_r = T^T (-dK U)
      const core::Matrix6& a = adj.dk[static_cast<std::size_t>(index(input))];
      const double err = (direct - a).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
      std::cout << fmt::format(
          "[ figures  ] configuration {}, d/d{}: max |direct - adjoint| / max |adjoint| = {:.2e}\n",
          geometry::to_string(conf), info(input).symbol, err);
      EXPECT_LT(err, 1e-9);
    }
  }
}

TEST(FeBeamSensitivity, InputsTheFeLegDoesNotUseHaveExactlyZeroDerivatives) {
  // The printed A and Iz; at fixed q the two D0 (the stroke reading only); the other
  // configuration's PR(P)S link; b, which moves only the end-link tip, with K about O.
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = home_case(conf);
    ASSERT_EQ(c.analytic.reference_point, analytic::ReferencePoint::origin);
    const Input other_link =
        conf == geometry::Configuration::I ? Input::link_length_prps_iii : Input::link_length_prps_i;
    for (const auto& r : fe_responses(c, casefile::resolve_state(c))) {
      for (Input i : {Input::link_area, Input::link_bending_inertia, Input::zero_stroke_prrs, Input::zero_stroke_prps,
                      other_link, Input::end_link}) {
        EXPECT_EQ(r.derivative[static_cast<std::size_t>(index(i))], 0.0) << r.name << " / " << info(i).symbol;
      }
    }
  }
}

TEST(FeBeamSensitivity, WithTheJointSolidsTheDerivativesEqualCentralDifferencesAndKspKrpDoNotEnter) {
  // The joints as the [joints] solids condensed on coarse meshes (3 mm, 1.5 mm at the
  // interfaces), kept in memory: their matrices turn with the joint frames as the architecture
  // moves the leg, and depend on none of the case's inputs (Ksp and Krp: exactly zero; the joint
  // solids' own inputs: joint_solid_sensitivity_test.cpp).
  pipeline::use_superelement_folder("");
  const testing::FdTolerance tol = fe_tolerance();
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const std::string home = conf == geometry::Configuration::I ? "config1_home.toml" : "config3_home.toml";
    const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + home,
                                       {"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                        "joints.mesh.interface_element_size_mm=1.5"});
    std::vector<geometry::LegState> states{casefile::resolve_state(c)};
    for (const auto& s : analytic::testing::random_states(conf, 3, 17)) states.push_back(s);
    const InputValues v = pipeline::case_inputs(c);
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto exact = fe_responses(c, states[i]);
      const auto springs = fe_responses(home_case(conf), states[i]);
      ASSERT_EQ(exact.size(), springs.size());
      // The joint solids are in the leg: K11 is not the spring leg's.
      EXPECT_GT(std::abs(exact[0].value / springs[0].value - 1.0), 1e-3) << exact[0].name;
      for (const auto& r : exact) {
        for (Input in : {Input::s_joint_stiffness, Input::r_joint_stiffness})
          EXPECT_EQ(r.derivative[static_cast<std::size_t>(index(in))], 0.0) << r.name << " / " << info(in).symbol;
      }
      (void)testing::expect_matches_central_differences(
          exact, v, [&](const InputValues& x) { return fe_responses(pipeline::case_with_inputs(c, x), states[i]); },
          fmt::format("fe_beam with bonded joint solids, configuration {}, pose {}", geometry::to_string(conf), i),
          tol);
    }
  }
}

TEST(FeBeamSensitivity, StiffnessIsHomogeneousOfDegreeOneInTheModuli) {
  // Beams linear in E at fixed nu, springs linear in Ksp, Krp and the drive 2 Ksm/(mu_c ds p):
  // K(t Ksp, t Krp, t Ksm, t E) = t K, so those four elasticities of every entry sum to 1.
  const auto c = home_case(geometry::Configuration::III);
  for (const auto& r : fe_responses(c, casefile::resolve_state(c))) {
    if (!r.differentiable || r.name == "det" || r.name == "trace_compliance" || r.name == "ksi") continue;
    double sum = 0.0;
    for (Input i : {Input::s_joint_stiffness, Input::r_joint_stiffness, Input::servo_torsional_stiffness,
                    Input::youngs_modulus}) {
      sum += r.elasticity[static_cast<std::size_t>(index(i))];
    }
    EXPECT_NEAR(sum, 1.0, 1e-8) << r.name;
  }
}

}  // namespace
}  // namespace pkm::sensitivity
