#include "pipeline/joint_solids.hpp"

#include "mesh/joint_superelement.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {

JointSolids case_joint_solids(const casefile::CaseFile& c) {
  mesh::JointBody s;
  s.type = mesh::JointType::spherical;
  s.spherical = casefile::spherical_at_level(c.joints, 0);
  mesh::JointBody r;
  r.type = mesh::JointType::revolute;
  r.revolute = casefile::revolute_at_level(c.joints, 0);
  JointSolids j;
  j.s_joint = superelement_cache().joint(s);
  j.r_joint = superelement_cache().joint(r);
  j.s_matrix = mesh::joint_stiffness_matrix(*j.s_joint, mesh::JointType::spherical);
  j.r_matrix = mesh::joint_stiffness_matrix(*j.r_joint, mesh::JointType::revolute);
  return j;
}

void set_joint_solids(const casefile::CaseFile& c, mesh::LegFeProperties& props) {
  const JointSolids j = case_joint_solids(c);
  props.s_joint_matrix = j.s_matrix;
  props.r_joint_matrix = j.r_matrix;
}

}  // namespace pkm::pipeline
