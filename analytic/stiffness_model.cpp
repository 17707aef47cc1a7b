#include "analytic/stiffness_model.hpp"

#include <cmath>
#include <string>

#include "analytic/errors.hpp"

namespace pkm::analytic {

namespace {

// The springs of limb i: unit wrenches (physical, about P, lengths scaled) and stiffnesses.
struct LimbSprings {
  Vector6 wa, wc;
  double ka, kc, row_scale, projection, drive_compliance, link_compliance;
};

LimbSprings limb_springs(const ModelConstants& c, const geometry::LimbFrame& f, const Eigen::Vector3d& p, int limb) {
  LimbSprings out{};
  const Eigen::Vector3d r = c.length_scale * (f.s_joint_centre - p);
  out.wa = unit_wrench(f.link_axis, r);
  out.wc = unit_wrench(f.r_joint_axis, r);
  out.projection = f.link_axis.dot(f.actuator_axis);
  out.link_compliance = link_axial_compliance(c, f.link_length_m);
  out.kc = constraint_stiffness(c, f.link_length_m);
  if (c.options.model == ModelKind::paper) {
    out.drive_compliance = paper_drive_compliance(c, out.projection);
    out.ka = paper_actuation_stiffness(c, f.link_length_m, out.projection, limb);
    out.row_scale = 1.0;
    if (c.options.actuation_row_scaling == ActuationRowScaling::inverse_projection) {
      if (!(std::abs(out.projection) > 1e-12)) {
        throw StiffnessError("limb " + std::to_string(limb) +
                                 ": k.s1 = 0 (actuation singularity); Eq. 36's 1/(k.s1) "
                                 "is undefined",
                             limb);
      }
      out.row_scale = 1.0 / out.projection;
    }
  } else {
    out.drive_compliance = out.projection * out.projection * c.drive_compliance_m_per_n;
    out.ka = consistent_actuation_stiffness(c, f.link_length_m, out.projection);
    out.row_scale = 1.0;
  }
  return out;
}

}  // namespace

Matrix6 stiffness_matrix(const ModelConstants& c, const geometry::LegState& s) {
  const Eigen::Vector3d p = reference_point_position(s, c.options.reference_point);
  const double h = homogenisation_scale(c.options.homogenisation, c.length_scale * c.characteristic_length_m);
  Matrix6 k = Matrix6::Zero();
  for (int i = 0; i < 3; ++i) {
    LimbSprings sp = limb_springs(c, s.limbs[static_cast<std::size_t>(i)], p, i + 1);
    sp.wa.tail<3>() *= h;
    sp.wc.tail<3>() *= h;
    k.noalias() += (sp.ka * sp.row_scale * sp.row_scale) * sp.wa * sp.wa.transpose();
    k.noalias() += sp.kc * sp.wc * sp.wc.transpose();
  }
  return k;
}

StiffnessResult evaluate_stiffness(const ModelConstants& c, const geometry::LegState& s) {
  StiffnessResult out;
  const Eigen::Vector3d p = reference_point_position(s, c.options.reference_point);
  const double a = c.length_scale * c.characteristic_length_m;
  const double h = homogenisation_scale(c.options.homogenisation, a);
  out.stiffness.reference = c.options.reference_point;
  out.stiffness.reference_point_m = p;
  out.stiffness.homogenisation = c.options.homogenisation;
  out.stiffness.characteristic_length_m = a;
  out.stiffness.units = c.options.units;
  for (int i = 0; i < 3; ++i) {
    const auto& f = s.limbs[static_cast<std::size_t>(i)];
    LimbSprings sp = limb_springs(c, f, p, i + 1);
    out.actuation_jacobian.row(i) = (sp.row_scale * sp.wa).transpose();
    out.constraint_jacobian.row(i) = sp.wc.transpose();
    sp.wa.tail<3>() *= h;
    sp.wc.tail<3>() *= h;
    LimbStiffness& l = out.limbs[static_cast<std::size_t>(i)];
    l.link_length_m = f.link_length_m;
    l.actuator_projection = sp.projection;
    l.drive_compliance_m_per_n = sp.drive_compliance;
    l.link_axial_compliance_m_per_n = sp.link_compliance;
    l.joint_compliance_m_per_n = c.joint_compliance_m_per_n;
    l.actuation_stiffness_n_per_m = sp.ka;
    l.constraint_stiffness_n_per_m = sp.kc;
    l.actuation_row_scale = sp.row_scale;
    l.actuation_part = (sp.ka * sp.row_scale * sp.row_scale) * sp.wa * sp.wa.transpose();
    l.constraint_part = sp.kc * sp.wc * sp.wc.transpose();
    out.stiffness.k += l.actuation_part + l.constraint_part;
  }
  return out;
}

}  // namespace pkm::analytic
