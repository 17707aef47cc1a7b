// Inverse and forward kinematics against their defining equations (Eqs. 6-9), the paper's
// closed forms (Eqs. 10, 11), and each other.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/units.hpp"
#include "geometry/errors.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"
#include "geometry/workspace.hpp"
#include "paper_closed_forms.hpp"

#include <Eigen/SVD>

namespace pkm::geometry {
namespace {

using core::kPi;
constexpr double kDeg = kPi / 180.0;

// Random poses that inverse kinematics can solve, from a box around the workspace.
std::vector<PoseCoordinates> random_reachable_poses(const LegParameters& p, Configuration c, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  const auto box = default_workspace_box(p, c);
  std::vector<PoseCoordinates> out;
  while (static_cast<int>(out.size()) < count) {
    PoseCoordinates q{c, {}};
    for (std::size_t k = 0; k < 3; ++k) q.q[k] = std::uniform_real_distribution<double>(box[k][0], box[k][1])(rng);
    if (try_inverse_kinematics(p, q)) out.push_back(q);
  }
  return out;
}

// Ratio of smallest to largest singular value of dD/dq: near 0 at a fold of the actuation
// map, where two assembly modes merge and forward kinematics is ill-posed.
double actuation_conditioning(const LegParameters& p, const PoseCoordinates& q) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(slider_position_jacobian(p, q));
  return svd.singularValues()[2] / svd.singularValues()[0];
}
constexpr double kWellConditioned = 1e-2;

// Random poses that also satisfy every limit.
std::vector<PoseCoordinates> random_feasible_poses(const LegParameters& p, Configuration c, int count, unsigned seed) {
  WorkspaceOptions o;
  o.configuration = c;
  o.samples = 400000;
  o.seed = seed;
  o.box = default_workspace_box(p, c);
  const auto r = sample_workspace(p, o);
  std::vector<PoseCoordinates> out;
  for (std::size_t i = 0; i < r.points.size() && static_cast<int>(out.size()) < count; ++i) {
    out.push_back(PoseCoordinates{c, r.points[i].q});
  }
  return out;
}

class KinematicsTest : public ::testing::TestWithParam<Configuration> {
 protected:
  LegParameters p = tian2019_parameters();
};

TEST_P(KinematicsTest, LinkLengthsAndLimbPlaneConstraintsHoldOnThousandsOfPoses) {
  for (const auto& q : random_reachable_poses(p, GetParam(), 5000, 7)) {
    const LegState st = inverse_kinematics(p, q);
    for (int i = 0; i < 3; ++i) {
      const auto& f = st.limbs[static_cast<std::size_t>(i)];
      const Eigen::Vector3d bs = f.s_joint_centre - f.r_joint_centre;
      EXPECT_NEAR(bs.norm(), link_length_m(p, GetParam(), i), 1e-12) << "limb " << i + 1;  // Eq. 9
      EXPECT_NEAR(f.r_joint_axis.dot(bs), 0.0, 1e-12) << "limb " << i + 1;                 // Eq. 8
      // Bi on the actuator axis through O, at Di along it.
      EXPECT_NEAR((f.r_joint_centre - f.slider_position_m * f.actuator_axis).norm(), 0.0, 1e-12);
      EXPECT_NEAR(f.link_axis.norm(), 1.0, 1e-14);
      EXPECT_NEAR((f.link_axis * f.link_length_m - bs).norm(), 0.0, 1e-12);
    }
    // Rigid platform: the S-joint centres form the equilateral triangle of side a.
    for (const auto& pr : link_pairs) {
      EXPECT_NEAR((st.limbs[static_cast<std::size_t>(pr[0])].s_joint_centre -
                   st.limbs[static_cast<std::size_t>(pr[1])].s_joint_centre)
                      .norm(),
                  p.platform_side_m, 1e-12);
    }
    EXPECT_NEAR((st.rotation.transpose() * st.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  }
}

TEST_P(KinematicsTest, VectorIkMatchesThePapersClosedForms) {
  const double a = p.platform_side_m, l1 = p.link_length_prrs_m;
  for (const auto& q : random_reachable_poses(p, GetParam(), 2000, 11)) {
    const LegState st = inverse_kinematics(p, q);
    const auto d = GetParam() == Configuration::I
                       ? test::eq10_slider_positions(a, l1, p.link_length_prps_config1_m, q.q[0], q.q[1], q.q[2])
                       : test::eq11_slider_positions(a, l1, p.link_length_prps_config3_m, q.q[0], q.q[1], q.q[2]);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(st.limbs[i].slider_position_m, d[i], 1e-12) << "limb " << i + 1;
  }
}

TEST_P(KinematicsTest, ForwardKinematicsInvertsInverseKinematicsFromANearbyGuess) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  int checked = 0;
  for (const auto& q : random_feasible_poses(p, GetParam(), 300, 5)) {
    if (actuation_conditioning(p, q) < kWellConditioned) continue;
    const LegState st = inverse_kinematics(p, q);
    // A guess within 0.002 rad and 0.5 mm of the pose: Newton must come back to it, not to
    // another assembly mode with the same strokes (near a fold of the actuation map two
    // modes can be a few hundredths of a radian apart).
    PoseCoordinates guess = q;
    guess.q[0] += 0.002 * jitter(rng);
    guess.q[1] += 0.002 * jitter(rng);
    guess.q[2] += 0.0005 * jitter(rng);
    const auto fk = forward_kinematics(p, GetParam(), st.strokes_m(), guess);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(fk.state.coordinates.q[k], q.q[k], 1e-9) << "coordinate " << k;
    EXPECT_LE(fk.residual_m, 1e-13);
    ++checked;
  }
  EXPECT_GE(checked, 100);
}

TEST_P(KinematicsTest, ForwardKinematicsFromHomeIsExactOrSaysWhyNot) {
  // Continuation from home follows the assembly mode connected to home along the straight
  // stroke path. A pose of another mode (beyond a fold) is reported, never returned wrong.
  int solved = 0, reported = 0;
  for (const auto& q : random_feasible_poses(p, GetParam(), 200, 9)) {
    if (actuation_conditioning(p, q) < kWellConditioned) continue;
    const auto strokes = inverse_kinematics(p, q).strokes_m();
    try {
      const auto fk = forward_kinematics_from_home(p, GetParam(), strokes);
      const auto again = inverse_kinematics(p, fk.state.coordinates).strokes_m();
      for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(again[i], strokes[i], 1e-12);
      ++solved;
    } catch (const PoseError& e) {
      EXPECT_NE(std::string(e.what()).find("singularity"), std::string::npos) << e.what();
      ++reported;
    }
  }
  EXPECT_GE(solved, 9 * (solved + reported) / 10) << reported << " poses not reached from home";
  EXPECT_GE(solved + reported, 100);
}

TEST(ForwardKinematics, TheSameStrokesHaveSeveralAssemblyModes) {
  // Two poses of configuration I, far apart, with identical strokes (found by this test
  // suite's round trips): the 3-PRS forward problem is not unique, so the guess matters.
  const auto p = tian2019_parameters();
  const auto a = inverse_kinematics(
      p, PoseCoordinates{Configuration::I, {0.32127948143060436, -0.43828138846168807, 0.19299215263925429}});
  const auto b = forward_kinematics(p, Configuration::I, a.strokes_m(), home_pose(p, Configuration::I));
  EXPECT_GT(std::abs(b.state.coordinates.q[1] - a.coordinates.q[1]), 0.1);
  const auto again = inverse_kinematics(p, b.state.coordinates).strokes_m();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(again[i], a.strokes_m()[i], 1e-12);
}

INSTANTIATE_TEST_SUITE_P(BothConfigurations, KinematicsTest, ::testing::Values(Configuration::I, Configuration::III),
                         [](const auto& param_info) { return std::string("Config") + to_string(param_info.param); });

TEST(HomePose, ConfigurationIHasZeroPrrsStrokesAndAParallelPlatform) {
  const auto p = tian2019_parameters();
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::I));
  // zc = sqrt(l1^2 - (D0 - a/2)^2) = sqrt(280^2 - 125^2) mm with D0 = 265 mm.
  EXPECT_NEAR(st.coordinates.q[2], std::sqrt(280.0 * 280.0 - 125.0 * 125.0) * 1e-3, 1e-15);
  EXPECT_NEAR(st.limbs[0].stroke_m, 0.0, 1e-12);
  EXPECT_NEAR(st.limbs[1].stroke_m, 0.0, 1e-12);
  EXPECT_NEAR((st.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_EQ(first_violation(p, st).limit, Limit::none);
}

TEST(HomePose, ConfigurationIIIHasTheStatedStrokes) {
  auto p = tian2019_parameters();
  p.zero_stroke_position_prrs_m = 0.270;  // the K30 reading (cases/config3_home.toml)
  const auto st = inverse_kinematics(p, home_pose(p, Configuration::III));
  EXPECT_NEAR(st.limbs[0].stroke_m, 0.120, 1e-12);
  EXPECT_NEAR(st.limbs[1].stroke_m, 0.120, 1e-12);
  EXPECT_NEAR(st.limbs[2].stroke_m, 0.150, 1e-12);
  EXPECT_NEAR(st.coordinates.q[1], 0.0, 1e-12);  // symmetric strokes: no rotation about Z
  // Limbs 1 and 2 lie in the plane z = 0 in configuration III.
  EXPECT_NEAR(st.limbs[0].s_joint_centre.z(), 0.0, 1e-14);
  EXPECT_NEAR(st.limbs[1].s_joint_centre.z(), 0.0, 1e-14);
  // The pose that `pkmfem analytic fit --target K30 --vary pose` finds by fitting the printed
  // matrix, with the pose free (docs/analytic.md): alpha' = 0.25766 rad, yc = -47.934 mm.
  EXPECT_NEAR(st.coordinates.q[0], 0.25766, 1e-4);
  EXPECT_NEAR(st.coordinates.q[2], -0.047934, 1e-5);
}

TEST(ParasiticMotion, ConfigurationIHasTheClosedFormXcYc) {
  const auto p = tian2019_parameters();
  const double a = p.platform_side_m, alpha = 4 * kDeg, beta = -7 * kDeg;
  const auto st = inverse_kinematics(p, PoseCoordinates{Configuration::I, {alpha, beta, 0.24}});
  EXPECT_NEAR(st.platform_centre.x(), -std::sqrt(3.0) / 3 * a * std::sin(alpha) * std::sin(beta), 1e-15);
  EXPECT_NEAR(st.platform_centre.y(), std::sqrt(3.0) / 6 * a * std::cos(alpha), 1e-15);
}

TEST(InverseKinematics, UnreachablePoseNamesTheLimbAndTheShortfall) {
  const auto p = tian2019_parameters();
  try {
    (void)inverse_kinematics(p, PoseCoordinates{Configuration::I, {0.0, 0.0, 0.300}});
    FAIL() << "a platform 300 mm up cannot be reached by 280 mm links";
  } catch (const PoseError& e) {
    EXPECT_EQ(e.limb(), 1);
    EXPECT_NE(std::string(e.what()).find("limb 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("20 mm"), std::string::npos) << e.what();  // 300 - 280
  }
}

TEST(ForwardKinematics, StrokesOutsideTheReachableSetGiveAClearError) {
  const auto p = tian2019_parameters();
  // Strokes far beyond the links' reach: sliders 1000 mm out.
  EXPECT_THROW((void)forward_kinematics(p, Configuration::I, {0.8, 0.8, 0.8}, home_pose(p, Configuration::I)),
               PoseError);
}

}  // namespace
}  // namespace pkm::geometry
