// The limits of Eqs. 12-14: each kind of violation is found and reported with the limb,
// the limit and the values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"
#include "geometry/errors.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"

namespace pkm::geometry {
namespace {

constexpr double kDeg = core::kPi / 180.0;

std::string message_of(const LegParameters& p, const LegState& st) {
  try {
    require_within_limits(p, st);
  } catch (const PoseError& e) {
    return e.what();
  }
  return "";
}

TEST(JointLimits, StrokeBeyondTheInitialSegmentIsRejectedNamingLimbAndValue) {
  const auto p = tian2019_parameters();
  // Lowering the platform pushes both PrRS sliders out: D1 = a/2 + sqrt(l1^2 - zc^2).
  const double zc = 0.150;
  const auto st = inverse_kinematics(p, PoseCoordinates{Configuration::I, {0.0, 0.0, zc}});
  const double expected_stroke_mm = (0.140 + std::sqrt(0.280 * 0.280 - zc * zc) - 0.265) * 1e3;
  ASSERT_GT(expected_stroke_mm, 100.0);
  const auto v = first_violation(p, st);
  EXPECT_EQ(v.limit, Limit::stroke_high);
  EXPECT_EQ(v.index, 0);
  EXPECT_NEAR(v.value * 1e3, expected_stroke_mm, 1e-9);
  const std::string m = message_of(p, st);
  EXPECT_NE(m.find("limb 1"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 100] mm"), std::string::npos) << m;
}

TEST(JointLimits, NegativeStrokeIsRejected) {
  const auto p = tian2019_parameters();
  const auto st = inverse_kinematics(p, PoseCoordinates{Configuration::I, {0.0, 0.0, 0.26}});
  const auto v = first_violation(p, st);
  EXPECT_EQ(v.limit, Limit::stroke_low);
  EXPECT_LT(v.value, 0.0);
}

TEST(JointLimits, SJointAngleIsTheAngleBetweenLinkAndPlatformNormal) {
  auto p = tian2019_parameters();
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::I));
  const auto ja = joint_angles(st);
  // Limb 1 at home: link from (265, 0, 0) to (140, 0, zc) mm; normal z1 = Z.
  const double zc = st.coordinates.q[2];
  EXPECT_NEAR(ja.s_joint_rad[0], std::atan2(0.125, zc), 1e-13);
  // Narrow the allowed range so that home violates it, and check the report.
  p.s_joint_min_rad = 30.0 * kDeg;
  const auto v = first_violation(p, st);
  EXPECT_EQ(v.limit, Limit::s_joint_angle);
  const std::string m = message_of(p, st);
  EXPECT_NE(m.find("S-joint angle"), std::string::npos) << m;
  EXPECT_NE(m.find("30 deg"), std::string::npos) << m;
}

TEST(JointLimits, RJointAngleIsTheAngleBetweenLinkAndActuatorAxis) {
  auto p = tian2019_parameters();
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::I));
  const auto ja = joint_angles(st);
  const double zc = st.coordinates.q[2];
  EXPECT_NEAR(ja.r_joint_rad[0], core::kPi / 2 + std::atan2(0.125, zc), 1e-13);
  p.r_joint_max_rad = 100.0 * kDeg;
  const auto v = first_violation(p, st);
  EXPECT_EQ(v.limit, Limit::r_joint_angle);
  EXPECT_EQ(v.index, 0);
}

TEST(JointLimits, InterferenceUsesTheLinkDiameter) {
  auto p = tian2019_parameters();
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::I));
  const auto ja = joint_angles(st);
  // At home the closest approach of links 1 and 3 is at their S ends, |S1 S3| = a.
  EXPECT_NEAR(ja.link_distance_m[1], p.platform_side_m, 1e-12);
  p.link_diameter_m = 0.300;  // a link as thick as the platform must interfere
  const auto v = first_violation(p, st);
  EXPECT_EQ(v.limit, Limit::interference);
  const std::string m = message_of(p, st);
  EXPECT_NE(m.find("links 1 and 2"), std::string::npos) << m;
  EXPECT_NE(m.find("300 mm"), std::string::npos) << m;
}

TEST(JointLimits, ConfigurationIHomeSitsOnItsStrokeBoundsAndPasses) {
  const auto p = tian2019_parameters();
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::I));
  EXPECT_EQ(first_violation(p, st).limit, Limit::none);
  EXPECT_NO_THROW(require_within_limits(p, st));
}

TEST(JointLimits, ThePrintedK30HomeViolatesTheRJointRangeOfLimb3) {
  // The pose that reproduces K30 (PrRS sliders at 390 mm, PR(P)S slider at 460 mm) lays link
  // 3 almost along -Y: its angle to the actuator axis +Y is 170.0 deg, beyond Table 1's
  // delta_max = 165 deg. A finding about the paper, reported by `pkmfem pose` and `compare`.
  auto p = tian2019_parameters();
  p.zero_stroke_position_prrs_m = 0.270;
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::III));
  const auto& k3 = st.limbs[2].link_axis;
  const double delta3 = std::acos(k3.dot(Eigen::Vector3d::UnitY()));
  EXPECT_GT(delta3, p.r_joint_max_rad);
  const auto v = first_violation(p, st);
  EXPECT_EQ(v.limit, Limit::r_joint_angle);
  EXPECT_EQ(v.index, 2);
  EXPECT_NEAR(v.value, delta3, 1e-12);
  EXPECT_THROW(require_within_limits(p, st), PoseError);
}

TEST(LegParameters, InconsistentParametersAreRejectedByName) {
  auto p = tian2019_parameters();
  p.segment_end_m = 0.100;  // 100 + 20 + 100 > 150
  try {
    validate(p);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("Sd1 + Sd2 + Sd3"), std::string::npos) << e.what();
  }
  p = tian2019_parameters();
  p.link_length_prrs_m = -1.0;
  EXPECT_THROW(validate(p), ParameterError);
}

}  // namespace
}  // namespace pkm::geometry
