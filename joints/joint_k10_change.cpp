#include "joints/joint_k10_change.hpp"

#include <cmath>
#include <limits>

#include "analytic/component_stiffness.hpp"
#include "analytic/indices.hpp"
#include "analytic/stiffness_model.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::joints {

namespace {
Eigen::Matrix<double, 6, 6> k10(const casefile::CaseFile& c, double ksp, double krp) {
  analytic::PhysicalParameters p = c.physical;
  p.s_joint_stiffness_n_per_m = ksp;
  p.r_joint_stiffness_n_per_m = krp;
  const auto options = analytic::default_options(analytic::ModelKind::paper);
  const auto constants = analytic::resolve_constants(p, options, c.mechanism.platform_side_m);
  const auto state =
      geometry::inverse_kinematics(c.mechanism, geometry::home_pose(c.mechanism, geometry::Configuration::I));
  return analytic::stiffness_matrix(constants, state);
}
}  // namespace

K10Change k10_change(const casefile::CaseFile& c, double ksp_n_per_m, double krp_n_per_m) {
  K10Change r;
  r.ksp_n_per_m = ksp_n_per_m;
  r.krp_n_per_m = krp_n_per_m;
  r.paper = k10(c, kPaperKsp, kPaperKrp);
  r.extracted = k10(c, ksp_n_per_m, krp_n_per_m);
  const double scale = r.paper.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double p = r.paper(i, j);
      r.relative_change(i, j) =
          std::abs(p) > 1e-9 * scale ? r.extracted(i, j) / p - 1.0 : std::numeric_limits<double>::quiet_NaN();
    }
  }
  r.eigenvalues_paper = analytic::stiffness_indices(r.paper).eigenvalues;
  r.eigenvalues_extracted = analytic::stiffness_indices(r.extracted).eigenvalues;
  return r;
}

}  // namespace pkm::joints
