#include "analytic/jacobians.hpp"

#include <fmt/format.h>
#include <cmath>

#include "analytic/errors.hpp"
#include "analytic/stiffness_matrix.hpp"

namespace pkm::analytic {

Eigen::Vector3d reference_point_position(const geometry::LegState& s, ReferencePoint r) noexcept {
  switch (r) {
    case ReferencePoint::origin:
      return Eigen::Vector3d::Zero();
    case ReferencePoint::platform_centre:
      return s.platform_centre;
    case ReferencePoint::end_link_tip:
      return s.end_link_tip;
  }
  return Eigen::Vector3d::Zero();
}

Matrix36d constraint_jacobian(const geometry::LegState& s, const Eigen::Vector3d& p) noexcept {
  Matrix36d jc;
  for (int i = 0; i < 3; ++i) {
    const auto& f = s.limbs[static_cast<std::size_t>(i)];
    jc.row(i) = unit_wrench(f.r_joint_axis, f.s_joint_centre - p).transpose();
  }
  return jc;
}

Matrix36d actuation_jacobian(const geometry::LegState& s, const Eigen::Vector3d& p, ActuationRowScaling scaling) {
  Matrix36d ja;
  for (int i = 0; i < 3; ++i) {
    const auto& f = s.limbs[static_cast<std::size_t>(i)];
    ja.row(i) = unit_wrench(f.link_axis, f.s_joint_centre - p).transpose();
    if (scaling == ActuationRowScaling::inverse_projection) {
      const double proj = f.link_axis.dot(f.actuator_axis);
      if (!(std::abs(proj) > 1e-12)) {
        throw StiffnessError(fmt::format("limb {}: k.s1 = {:.3g}: the link is perpendicular to its actuator "
                                         "(actuation singularity); Eq. 36's row scaling 1/(k.s1) is undefined",
                                         i + 1, proj),
                             i + 1);
      }
      ja.row(i) /= proj;
    }
  }
  return ja;
}

Matrix6 overall_jacobian(const Matrix36d& ja, const Matrix36d& jc, Homogenisation h, double a) noexcept {
  Matrix6 j;
  j.topRows<3>() = ja;
  j.bottomRows<3>() = jc;
  j.rightCols<3>() *= homogenisation_scale(h, a);
  return j;
}

}  // namespace pkm::analytic
