#include "pipeline/joint_solids.hpp"

#include <fmt/format.h>

#include "casefile/case_error.hpp"
#include "mesh/joint_superelement.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {

namespace {

// The 6x6 of a [matrices.<joint>] record (checked when the file was read: 36 finite entries,
// symmetric, the freedoms' rows and columns zero).
core::Matrix6 record_matrix(const casefile::CaseFile& c, mesh::JointType joint) {
  for (const auto& m : c.joint_matrices) {
    if (m.joint != joint) continue;
    core::Matrix6 k;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) k(i, j) = m.stiffness[static_cast<std::size_t>(6 * i + j)];
    return k;
  }
  throw casefile::CaseError(fmt::format("{}: the joint stiffness file {} has no [matrices.{}]", c.path,
                                        c.joint_stiffness_file, mesh::name(joint)));
}

}  // namespace

JointSolids case_joint_solids(const casefile::CaseFile& c) {
  JointSolids j;
  if (c.fe.joint_matrices == casefile::JointMatrixSource::joint_stiffness_file) {
    j.s_matrix = record_matrix(c, mesh::JointType::spherical);
    j.r_matrix = record_matrix(c, mesh::JointType::revolute);
    j.s_compliance = mesh::joint_compliance(j.s_matrix, mesh::JointType::spherical);
    j.r_compliance = mesh::joint_compliance(j.r_matrix, mesh::JointType::revolute);
    return j;
  }
  mesh::JointBody s;
  s.type = mesh::JointType::spherical;
  s.spherical = casefile::spherical_at_level(c.joints, 0);
  mesh::JointBody r;
  r.type = mesh::JointType::revolute;
  r.revolute = casefile::revolute_at_level(c.joints, 0);
  j.s_joint = superelement_cache().joint(s);
  j.r_joint = superelement_cache().joint(r);
  j.s_matrix = mesh::joint_stiffness_matrix(*j.s_joint, mesh::JointType::spherical);
  j.r_matrix = mesh::joint_stiffness_matrix(*j.r_joint, mesh::JointType::revolute);
  j.s_compliance = mesh::joint_compliance(j.s_matrix, mesh::JointType::spherical);
  j.r_compliance = mesh::joint_compliance(j.r_matrix, mesh::JointType::revolute);
  return j;
}

analytic::ModelConstants consistent_with_joint_solids(const casefile::CaseFile& c, const JointSolids& joints) {
  if (c.analytic.units != analytic::UnitReading::si) {
    throw casefile::CaseError(
        fmt::format("{}: the consistent model with the joint solids needs [analytic] units = "
                    "\"si\", got \"{}\"",
                    c.path, analytic::to_string(c.analytic.units)));
  }
  analytic::PhysicalParameters physical = c.physical;
  physical.s_joint_stiffness_n_per_m = joints.s_along_link_n_per_m();
  physical.r_joint_stiffness_n_per_m = joints.r_along_link_n_per_m();
  analytic::ModelConstants k =
      analytic::resolve_constants(physical, analytic::consistent_counterpart(c.analytic), c.mechanism.platform_side_m);
  constexpr int ux = 0, uy = 1, rx = 3;
  k.constraint_joints.translation_m_per_n = joints.s_compliance(ux, ux) + joints.r_compliance(uy, uy);
  k.constraint_joints.tilt_rad_per_n_m = joints.r_compliance(rx, rx);
  k.constraint_joints.coupling_per_n = joints.r_compliance(uy, rx);
  return k;
}

void set_joint_solids(const casefile::CaseFile& c, mesh::LegFeProperties& props) {
  const JointSolids j = case_joint_solids(c);
  props.s_joint_matrix = j.s_matrix;
  props.r_joint_matrix = j.r_matrix;
}

}  // namespace pkm::pipeline
