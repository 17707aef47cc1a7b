// The differentiated inverse kinematics against central differences of the inverse kinematics
// itself (every field it returns, both configurations, every architecture parameter and every
// pose coordinate), and the fixed-stroke pose change against the forward kinematics.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <tuple>

#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/inverse_kinematics_tangent.hpp"

namespace pkm::geometry {
namespace {

// A pose of each configuration away from the homes, with every |k.s1| > 0.2.
PoseCoordinates pose_of(Configuration c) {
  return c == Configuration::I ? PoseCoordinates{c, {0.12, -0.08, 0.21}} : PoseCoordinates{c, {0.5, 0.1, -0.05}};
}

// The seven architecture parameters the tangent reads, in the order of field().
constexpr std::array<const char*, 7> kNames{"a", "l1", "l", "L", "b", "D0_PrRS", "D0_PRPS"};

double& field(LegParameters& p, int k) {
  switch (k) {
    case 0:
      return p.platform_side_m;
    case 1:
      return p.link_length_prrs_m;
    case 2:
      return p.link_length_prps_config1_m;
    case 3:
      return p.link_length_prps_config3_m;
    case 4:
      return p.end_link_m;
    case 5:
      return p.zero_stroke_position_prrs_m;
    default:
      return p.zero_stroke_position_prps_m;
  }
}

// Max difference between the tangent and the central difference of two states, field by field,
// relative to the tangent's largest component (1 where it is zero).
void expect_tangent(const LegState& lo, const LegState& hi, double h, const LegStateTangent& t,
                    const std::string& where) {
  double scale = 1.0;
  auto fd = [h](double a, double b) { return (b - a) / (2.0 * h); };
  auto check3 = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& d, const char* what) {
    const Eigen::Vector3d f = (b - a) / (2.0 * h);
    EXPECT_LE((f - d).cwiseAbs().maxCoeff(), 1e-7 * std::max(scale, d.cwiseAbs().maxCoeff()))
        << where << ": " << what << " tangent (" << d.transpose() << ") central (" << f.transpose() << ")";
  };
  check3(lo.platform_centre, hi.platform_centre, t.platform_centre, "o1");
  check3(lo.end_link_tip, hi.end_link_tip, t.end_link_tip, "tip");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = lo.limbs[i];
    const auto& b = hi.limbs[i];
    const auto& d = t.limbs[i];
    const std::string limb = " limb " + std::to_string(i + 1);
    check3(a.s_joint_centre, b.s_joint_centre, d.s_joint_centre, ("S" + limb).c_str());
    check3(a.r_joint_centre, b.r_joint_centre, d.r_joint_centre, ("B" + limb).c_str());
    check3(a.link_axis, b.link_axis, d.link_axis, ("k" + limb).c_str());
    for (const auto& [x, y, dx, what] : {std::tuple{a.slider_position_m, b.slider_position_m, d.slider_position_m, "D"},
                                         std::tuple{a.stroke_m, b.stroke_m, d.stroke_m, "stroke"},
                                         std::tuple{a.link_length_m, b.link_length_m, d.link_length_m, "l"}}) {
      EXPECT_NEAR(fd(x, y), dx, 1e-7 * std::max(1.0, std::abs(dx))) << where << ": " << what << limb;
    }
  }
}

TEST(InverseKinematicsTangent, EveryFieldEqualsCentralDifferencesOfTheInverseKinematics) {
  for (auto conf : {Configuration::I, Configuration::III}) {
    const LegParameters p = tian2019_parameters();
    const PoseCoordinates q = pose_of(conf);
    const LegState s = inverse_kinematics(p, q);
    for (int k = 0; k < 7; ++k) {  // architecture, h = 1e-6 m
      const double h = 1e-6;
      LegParameters lo = p, hi = p, dp = no_architecture_change();
      field(lo, k) -= h;
      field(hi, k) += h;
      field(dp, k) = 1.0;
      expect_tangent(inverse_kinematics(lo, q), inverse_kinematics(hi, q), h, inverse_kinematics_tangent(s, dp),
                     std::string(to_string(conf)) + ", d/d" + kNames[static_cast<std::size_t>(k)]);
    }
    for (std::size_t j = 0; j < 3; ++j) {  // pose coordinates, h = 1e-6 (rad or m)
      const double h = 1e-6;
      PoseCoordinates lo = q, hi = q;
      lo.q[j] -= h;
      hi.q[j] += h;
      std::array<double, 3> dq{0.0, 0.0, 0.0};
      dq[j] = 1.0;
      expect_tangent(inverse_kinematics(p, lo), inverse_kinematics(p, hi), h,
                     inverse_kinematics_tangent(s, no_architecture_change(), dq),
                     std::string(to_string(conf)) + ", d/dq" + std::to_string(j + 1));
    }
  }
}

TEST(InverseKinematicsTangent, TheFixedStrokePoseChangeIsTheForwardKinematicsDerivative) {
  for (auto conf : {Configuration::I, Configuration::III}) {
    const LegParameters p = tian2019_parameters();
    const LegState s = inverse_kinematics(p, pose_of(conf));
    for (int k = 0; k < 7; ++k) {
      const double h = 1e-6;
      LegParameters lo = p, hi = p, dp = no_architecture_change();
      field(lo, k) -= h;
      field(hi, k) += h;
      field(dp, k) = 1.0;
      ForwardKinematicsOptions tight;
      tight.tolerance_m = 1e-14;
      const auto q_lo = forward_kinematics(lo, conf, s.strokes_m(), s.coordinates, tight).state.coordinates;
      const auto q_hi = forward_kinematics(hi, conf, s.strokes_m(), s.coordinates, tight).state.coordinates;
      const auto dq = fixed_stroke_pose_change(s, dp);
      for (std::size_t j = 0; j < 3; ++j) {
        const double fd = (q_hi.q[j] - q_lo.q[j]) / (2.0 * h);
        // The forward kinematics converges to 1e-14 m on D: ~1e-8 of these derivatives.
        EXPECT_NEAR(dq[j], fd, 1e-6 * std::max(1.0, std::abs(fd)))
            << to_string(conf) << ": dq" << j + 1 << "/d" << kNames[static_cast<std::size_t>(k)];
      }
    }
  }
}

}  // namespace
}  // namespace pkm::geometry
