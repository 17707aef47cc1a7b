// Ja (Eq. 36) and Jc (Eq. 33) against finite differences of the kinematics: (1) the slider
// and out-of-plane displacements that a small rigid platform motion needs, computed from the
// inverse-kinematics formula; (2) the twist that a small stroke change produces, solved by
// the geometry's forward kinematics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

#include "analytic/jacobians.hpp"
#include "geometry/forward_kinematics.hpp"
#include "random_poses.hpp"

namespace pkm::analytic {
namespace {

// Slider position that puts Bi at distance l from S on the actuator line (the '+' branch).
double slider_position(const geometry::LimbFrame& f, const Eigen::Vector3d& s) {
  const double along = f.actuator_axis.dot(s);
  const double perp2 = (s - along * f.actuator_axis).squaredNorm();
  return along + std::sqrt(f.link_length_m * f.link_length_m - perp2);
}

Eigen::Vector3d moved(const Eigen::Vector3d& s, const Eigen::Vector3d& p, const Vector6& t, double eps) {
  const Eigen::Vector3d w = t.tail<3>();
  const Eigen::Matrix3d r =
      w.norm() > 0 ? Eigen::AngleAxisd(eps * w.norm(), w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
  return p + eps * t.head<3>() + r * (s - p);
}

class JacobianFd : public ::testing::TestWithParam<geometry::Configuration> {};

TEST_P(JacobianFd, RowsAreTheDerivativesOfSliderAndOutOfPlaneDisplacement) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const auto& st : testing::random_states(GetParam(), 200)) {
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(Eigen::Vector3d::Zero()), st.platform_centre, st.end_link_tip}) {
      const Matrix36d ja = actuation_jacobian(st, p, ActuationRowScaling::inverse_projection);
      const Matrix36d jc = constraint_jacobian(st, p);
      Vector6 t;
      for (int k = 0; k < 6; ++k) t(k) = n(rng);
      const double eps = 1e-6;
      for (int i = 0; i < 3; ++i) {
        const auto& f = st.limbs[static_cast<std::size_t>(i)];
        const Eigen::Vector3d sp = moved(f.s_joint_centre, p, t, eps), sm = moved(f.s_joint_centre, p, t, -eps);
        const double dd = (slider_position(f, sp) - slider_position(f, sm)) / (2 * eps);
        const double dc = f.r_joint_axis.dot(sp - sm) / (2 * eps);
        EXPECT_NEAR(ja.row(i).dot(t), dd, 1e-6 * (1 + std::abs(dd))) << "limb " << i + 1;
        EXPECT_NEAR(jc.row(i).dot(t), dc, 1e-6 * (1 + std::abs(dc))) << "limb " << i + 1;
      }
    }
  }
}

// The twist about O that takes state a to state b (exact log of the rotation).
Vector6 twist_between(const geometry::LegState& a, const geometry::LegState& b) {
  const Eigen::Matrix3d dr = b.rotation * a.rotation.transpose();
  const Eigen::AngleAxisd aa(dr);
  Vector6 t;
  t.head<3>() = b.platform_centre - dr * a.platform_centre;  // the platform point at O
  t.tail<3>() = aa.angle() * aa.axis();
  return t;
}

TEST_P(JacobianFd, StrokeChangeByForwardKinematicsGivesUnitActuationAndNoConstraintDisplacement) {
  const auto p = geometry::tian2019_parameters();
  const auto states = testing::random_states(GetParam(), 60, 5);
  ASSERT_GT(states.size(), 30u);
  int checked = 0;
  for (const auto& st : states) {
    const Matrix36d ja = actuation_jacobian(st, Eigen::Vector3d::Zero(), ActuationRowScaling::inverse_projection);
    const Matrix36d jc = constraint_jacobian(st, Eigen::Vector3d::Zero());
    // Finite differences of forward kinematics are only accurate away from singularities:
    // keep the poses whose overall Jacobian (homogenised by a) is well conditioned.
    const Eigen::JacobiSVD<Matrix6> svd(overall_jacobian(ja, jc, Homogenisation::divide, p.platform_side_m));
    if (svd.singularValues()(0) > 50.0 * svd.singularValues()(5)) continue;
    ++checked;
    for (int i = 0; i < 3; ++i) {
      // Central differences at eps and eps/2, Richardson-extrapolated (error O(eps^4)).
      auto fd = [&](double eps) {
        auto sp = st.strokes_m(), sm = st.strokes_m();
        sp[static_cast<std::size_t>(i)] += eps;
        sm[static_cast<std::size_t>(i)] -= eps;
        const auto a = geometry::forward_kinematics(p, GetParam(), sp, st.coordinates).state;
        const auto b = geometry::forward_kinematics(p, GetParam(), sm, st.coordinates).state;
        return Vector6((twist_between(st, a) - twist_between(st, b)) / (2 * eps));
      };
      const Vector6 t = (4.0 * fd(1e-5) - fd(2e-5)) / 3.0;
      const Eigen::Vector3d act = ja * t, con = jc * t;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(act(k), k == i ? 1.0 : 0.0, 1e-5) << "stroke " << i + 1 << " row " << k + 1;
        EXPECT_NEAR(con(k), 0.0, 1e-5) << "stroke " << i + 1 << " constraint " << k + 1;
      }
    }
  }
  EXPECT_GE(checked, 10);
}

INSTANTIATE_TEST_SUITE_P(BothConfigurations, JacobianFd,
                         ::testing::Values(geometry::Configuration::I, geometry::Configuration::III));

}  // namespace
}  // namespace pkm::analytic
