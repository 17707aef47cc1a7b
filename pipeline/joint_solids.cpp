#include "pipeline/joint_solids.hpp"

#include <fmt/format.h>

#include <functional>
#include <string>
#include <utility>

#include "casefile/case_error.hpp"
#include "fem/error.hpp"
#include "mesh/joint_superelement.hpp"
#include "pipeline/joint_matrix_cache.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {

namespace {

// The 6x6 of a [matrices.<joint>] record (checked when the file was read: 36 finite entries,
// symmetric, the freedoms' rows and columns zero).
core::Matrix6 record_matrix(const casefile::CaseFile& c, mesh::JointType joint) {
  for (const auto& m : c.joint_matrices)
    if (m.joint == joint) return casefile::joint_matrix(m.stiffness);
  throw casefile::CaseError(fmt::format("{}: the joint stiffness file {} has no [matrices.{}]", c.path,
                                        c.joint_stiffness_file, mesh::name(joint)));
}

// The 6x6 of the case's [contact_tangents.<joint>_<link load>] (the case keeps only its link
// load's, each with a tangent: casefile checks it, and the matrix as [matrices] are checked).
core::Matrix6 tangent_record_matrix(const casefile::CaseFile& c, mesh::JointType joint) {
  for (const auto& t : c.joint_contact_tangents)
    if (t.joint == joint && t.has_tangent()) return casefile::joint_matrix(t.stiffness);
  throw casefile::CaseError(fmt::format("{}: the joint stiffness file {} has no contact tangent of the {}", c.path,
                                        c.joint_stiffness_file, mesh::to_string(joint)));
}

// Raised whenever joints/contact_tangent.cpp or the contact models change what a tangent is, so
// that a stored tangent of another pkmfem is not reused.
constexpr int kContactTangentRevision = 3;
// Raised whenever the bonded joints' condensation or their 6 x 6 (mesh/joint_superelement.hpp)
// change, so that a stored sample's matrices of another pkmfem are not reused.
constexpr int kBondedJointMatrixRevision = 1;

// The joints given their matrices (joint frames), with the compliances the analytic variant
// reads.
JointSolids with_compliances(const core::Matrix6& s_matrix, const core::Matrix6& r_matrix) {
  JointSolids j;
  j.s_matrix = s_matrix;
  j.r_matrix = r_matrix;
  j.s_compliance = mesh::joint_compliance(j.s_matrix, mesh::JointType::spherical);
  j.r_compliance = mesh::joint_compliance(j.r_matrix, mesh::JointType::revolute);
  return j;
}

// The setup's S and R contact tangents, from the cache or computed by `tangent_of` (one joint's
// tangent on its mesh).
JointMatrixPair cached_contact_tangent_pair(
    const ContactTangentSetup& t,
    const std::function<joints::JointContactTangent(const mesh::JointMesh&, mesh::JointType)>& tangent_of) {
  return cached_joint_matrices(JointMatrixKind::contact_tangents, t.key, [&] {
    return JointMatrixPair{tangent_of(mesh::mesh_spherical_joint(t.s.spherical), mesh::JointType::spherical).stiffness,
                           tangent_of(mesh::mesh_revolute_joint(t.r.revolute), mesh::JointType::revolute).stiffness};
  });
}

}  // namespace

mesh::JointBody case_joint_body(const casefile::CaseFile& c, mesh::JointType type, int level) {
  mesh::JointBody b;
  b.type = type;
  if (type == mesh::JointType::spherical)
    b.spherical = casefile::spherical_at_level(c.joints, level);
  else
    b.revolute = casefile::revolute_at_level(c.joints, level);
  return b;
}

JointSolids case_joint_solids(const casefile::CaseFile& c) {
  if (c.fe.joint_matrices == casefile::JointMatrixSource::joint_stiffness_file)
    return with_compliances(record_matrix(c, mesh::JointType::spherical), record_matrix(c, mesh::JointType::revolute));
  auto s_joint = superelement_cache().joint(case_joint_body(c, mesh::JointType::spherical, 0));
  auto r_joint = superelement_cache().joint(case_joint_body(c, mesh::JointType::revolute, 0));
  JointSolids j = with_compliances(mesh::joint_stiffness_matrix(*s_joint, mesh::JointType::spherical),
                                   mesh::joint_stiffness_matrix(*r_joint, mesh::JointType::revolute));
  j.s_joint = std::move(s_joint);
  j.r_joint = std::move(r_joint);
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

ContactTangentSetup contact_tangent_setup(const casefile::CaseFile& c) {
  ContactTangentSetup t;
  const int level = c.joints.contact.level;
  t.s = case_joint_body(c, mesh::JointType::spherical, level);
  t.r = case_joint_body(c, mesh::JointType::revolute, level);
  joints::ContactTangentOptions& o = t.options;
  o.preload_n = c.joints.contact.preload_n;
  o.link = c.fe.joint_contact_link_load;
  o.contact.clearance_m = c.joints.contact.clearance_m;
  o.contact.penalty_factor = c.joints.contact.penalty_factor;
  t.key = fmt::format(
      "contact tangent revision {}; {} | {} | preload {:.17g} N, link in {}, clearance {:.17g} m, penalty factor "
      "{:.17g}, tolerance {:.17g} m, "
      "{} iterations",
      kContactTangentRevision, mesh::identity(t.s), mesh::identity(t.r), o.preload_n, mesh::name(o.link),
      o.contact.clearance_m, o.contact.penalty_factor, o.contact.penetration_tolerance_m, o.contact.max_iterations);
  return t;
}

joints::JointContactTangent case_contact_tangent(const casefile::CaseFile& c, const ContactTangentSetup& setup,
                                                 const mesh::JointMesh& joint, mesh::JointType type,
                                                 const joints::ContactTangentOptions& options) {
  try {
    return joints::joint_contact_tangent(joint, type, options);
  } catch (const fem::FemError& e) {  // the contact solver's, the tangent's: the inputs named
    const joints::ContactTangentOptions& o = setup.options;
    throw casefile::CaseError(fmt::format(
        "{}: [fe] joint_springs = \"contact_tangent_solids\": the {}'s contact tangent with [joints.contact] "
        "preload_n = {:g} N, clearance_um = {:g}, penalty_factor = {:g}, level = {} and [fe] "
        "joint_contact_link_load = \"{}\": {}",
        c.path, mesh::to_string(type), o.preload_n, o.contact.clearance_m * 1e6, o.contact.penalty_factor,
        c.joints.contact.level, mesh::name(o.link), e.what()));
  }
}

JointSolids case_contact_tangent_solids(const casefile::CaseFile& c) {
  if (c.fe.joint_matrices == casefile::JointMatrixSource::joint_stiffness_file)
    return with_compliances(tangent_record_matrix(c, mesh::JointType::spherical),
                            tangent_record_matrix(c, mesh::JointType::revolute));
  const ContactTangentSetup t = contact_tangent_setup(c);
  const JointMatrixPair m = cached_contact_tangent_pair(t, [&](const mesh::JointMesh& joint, mesh::JointType type) {
    return case_contact_tangent(c, t, joint, type, t.options);
  });
  return with_compliances(m.first, m.second);
}

JointSolids case_joint_solids(const casefile::CaseFile& c, mesh::JointRepresentation representation) {
  return representation == mesh::JointRepresentation::contact_tangent_solids ? case_contact_tangent_solids(c)
                                                                             : case_joint_solids(c);
}

JointMatrixPair sampled_joint_matrices(const casefile::CaseFile& c, mesh::JointRepresentation representation) {
  if (representation == mesh::JointRepresentation::contact_tangent_solids) {
    // As case_contact_tangent_solids, but a contact that gives no tangent throws the contact's
    // own error (a numerical one: the sample's, not the case's keys).
    const ContactTangentSetup t = contact_tangent_setup(c);
    return cached_contact_tangent_pair(t, [&](const mesh::JointMesh& joint, mesh::JointType type) {
      return joints::joint_contact_tangent(joint, type, t.options);
    });
  }
  const mesh::JointBody s = case_joint_body(c, mesh::JointType::spherical, 0);
  const mesh::JointBody r = case_joint_body(c, mesh::JointType::revolute, 0);
  const std::string key = fmt::format("bonded joint matrices revision {}; {} | {}", kBondedJointMatrixRevision,
                                      mesh::identity(s), mesh::identity(r));
  return cached_joint_matrices(JointMatrixKind::bonded_joints, key, [&] {
    return JointMatrixPair{mesh::joint_stiffness_matrix(mesh::condense_joint_body(s), mesh::JointType::spherical),
                           mesh::joint_stiffness_matrix(mesh::condense_joint_body(r), mesh::JointType::revolute)};
  });
}

casefile::CaseFile case_with_joint_matrices(casefile::CaseFile c, mesh::JointRepresentation representation,
                                            const JointMatrixPair& m) {
  c.fe.joint_matrices = casefile::JointMatrixSource::joint_stiffness_file;
  const bool tangents = representation == mesh::JointRepresentation::contact_tangent_solids;
  c.joint_matrices.clear();
  c.joint_contact_tangents.clear();
  for (const auto& [type, k] :
       {std::pair{mesh::JointType::spherical, &m.first}, std::pair{mesh::JointType::revolute, &m.second}}) {
    const std::vector<double> entries = casefile::joint_matrix_entries(*k);
    if (tangents) {
      casefile::JointContactTangentRecord t;
      t.joint = type;
      t.link = c.fe.joint_contact_link_load;
      t.stiffness = entries;
      c.joint_contact_tangents.push_back(std::move(t));
    } else {
      casefile::JointMatrixRecord b;
      b.joint = type;
      b.stiffness = entries;
      c.joint_matrices.push_back(std::move(b));
    }
  }
  return c;
}

void set_joint_solids(const casefile::CaseFile& c, mesh::JointRepresentation representation,
                      mesh::LegFeProperties& props) {
  const JointSolids j = case_joint_solids(c, representation);
  props.s_joint_matrix = j.s_matrix;
  props.r_joint_matrix = j.r_matrix;
}

}  // namespace pkm::pipeline
