#include "sensitivity/analytic_geometric_derivative.hpp"

#include "geometry/inverse_kinematics_tangent.hpp"

namespace pkm::sensitivity {

namespace {

// d/dp of the homogenisation scale h of Eq. 37.
double homogenisation_scale_derivative(const analytic::ModelConstants& c, double h, double d_side) {
  const bool side_is_a = !(c.options.characteristic_length_m > 0.0);
  if (!side_is_a || d_side == 0.0) return 0.0;
  const double relative = d_side / c.characteristic_length_m;
  switch (c.options.homogenisation) {
    case analytic::Homogenisation::divide:
      return -h * relative;
    case analytic::Homogenisation::multiply:
      return h * relative;
    case analytic::Homogenisation::none:
      return 0.0;
  }
  return 0.0;
}

// d/dp of the drive term s C of the paper's Eq. 43a for d(k.s1) = d_projection.
double paper_drive_compliance_derivative(const analytic::ModelConstants& c, double projection, double d_projection) {
  switch (c.options.drive_compliance_sign) {
    case analytic::DriveComplianceSign::signed_projection:
      return c.drive_compliance_m_per_n * d_projection;
    case analytic::DriveComplianceSign::absolute_projection:
      return (projection < 0.0 ? -1.0 : 1.0) * c.drive_compliance_m_per_n * d_projection;
    case analytic::DriveComplianceSign::omitted:
      return 0.0;
  }
  return 0.0;
}

core::Vector6 homogenised(const core::Vector6& w, double h) {
  core::Vector6 v = w;
  v.tail<3>() *= h;
  return v;
}

}  // namespace

core::Matrix6 analytic_geometric_derivative(const analytic::ModelConstants& c, const analytic::StiffnessResult& result,
                                            const geometry::LegState& state, const geometry::LegParameters& dp,
                                            PoseHold hold) {
  const std::array<double, 3> dq =
      hold == PoseHold::strokes ? geometry::fixed_stroke_pose_change(state, dp) : std::array<double, 3>{};
  const geometry::LegStateTangent t = geometry::inverse_kinematics_tangent(state, dp, dq);
  const double ls = c.length_scale;
  const double h = analytic::homogenisation_scale(c.options.homogenisation, ls * c.characteristic_length_m);
  const double dh = homogenisation_scale_derivative(c, h, dp.platform_side_m);
  bool moves = dh != 0.0;  // a change that moves no joint frame (D0 at fixed q; the other configuration's link) is 0
  for (const auto& df : t.limbs) moves = moves || !df.s_joint_centre.isZero(0.0) || df.link_length_m != 0.0;
  if (c.options.reference_point == analytic::ReferencePoint::end_link_tip) moves = moves || !t.end_link_tip.isZero(0.0);
  if (!moves) return core::Matrix6::Zero();
  const Eigen::Vector3d p = result.stiffness.reference_point_m;
  Eigen::Vector3d dp_point = Eigen::Vector3d::Zero();
  switch (c.options.reference_point) {
    case analytic::ReferencePoint::origin:
      break;
    case analytic::ReferencePoint::platform_centre:
      dp_point = t.platform_centre;
      break;
    case analytic::ReferencePoint::end_link_tip:
      dp_point = t.end_link_tip;
      break;
  }
  const bool paper = c.options.model == analytic::ModelKind::paper;
  core::Matrix6 dk = core::Matrix6::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    const geometry::LimbFrame& f = state.limbs[i];
    const geometry::LimbFrameTangent& df = t.limbs[i];
    const analytic::LimbStiffness& limb = result.limbs[i];
    const Eigen::Vector3d r = ls * (f.s_joint_centre - p);
    const Eigen::Vector3d dr = ls * (df.s_joint_centre - dp_point);
    const core::Vector6 wa = analytic::unit_wrench(f.link_axis, r);
    const core::Vector6 wc = analytic::unit_wrench(f.r_joint_axis, r);
    core::Vector6 dwa, dwc;
    dwa << df.link_axis, dr.cross(f.link_axis) + r.cross(df.link_axis);
    dwc << Eigen::Vector3d::Zero(), dr.cross(f.r_joint_axis);
    const core::Vector6 va = homogenised(wa, h), vc = homogenised(wc, h);
    core::Vector6 dva = homogenised(dwa, h), dvc = homogenised(dwc, h);
    dva.tail<3>() += dh * wa.tail<3>();
    dvc.tail<3>() += dh * wc.tail<3>();

    // The springs: ka (with the row scale) and Kc.
    const double l = f.link_length_m, dl = df.link_length_m;
    const double proj = limb.actuator_projection, d_proj = df.link_axis.dot(f.actuator_axis);
    const double cl = limb.link_axial_compliance_m_per_n, d_cl = cl * dl / l;
    const double ka = limb.actuation_stiffness_n_per_m;
    const double rs = limb.actuation_row_scale;
    double d_ka = 0.0, d_rs2 = 0.0;
    if (paper) {
      const double ca = limb.drive_compliance_m_per_n;
      const double d_ca = paper_drive_compliance_derivative(c, proj, d_proj);
      if (c.options.actuation_combination == analytic::ActuationCombination::parallel) {
        d_ka = (ca == 0.0 ? 0.0 : -d_ca / (ca * ca)) - d_cl / (cl * cl);
      } else {
        d_ka = -ka * ka * (d_ca + d_cl);
      }
      if (c.options.actuation_row_scaling == analytic::ActuationRowScaling::inverse_projection) {
        d_rs2 = -2.0 * d_proj / (proj * proj * proj);
      }
    } else {
      d_ka = -ka * ka * (2.0 * proj * d_proj * c.drive_compliance_m_per_n + d_cl);
    }
    const double ca_total = ka * rs * rs, d_ca_total = d_ka * rs * rs + ka * d_rs2;
    const double kc = limb.constraint_stiffness_n_per_m, d_kc = -3.0 * kc * dl / l;

    dk.noalias() += d_ca_total * va * va.transpose() + ca_total * (dva * va.transpose() + va * dva.transpose());
    dk.noalias() += d_kc * vc * vc.transpose() + kc * (dvc * vc.transpose() + vc * dvc.transpose());
  }
  return dk;
}

}  // namespace pkm::sensitivity
