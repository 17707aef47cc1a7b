#include "pipeline/fe_joint_sensitivity.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "joints/contact_tangent_derivatives.hpp"
#include "mesh/joint_models.hpp"
#include "pipeline/joint_solids.hpp"
#include "sensitivity/joint_solid_derivatives.hpp"

namespace pkm::pipeline {

namespace {

// The derivatives of the two joint matrices with respect to the joint solids' inputs, and the
// inputs (joint_solid_inputs of the bodies the matrices come from), S joint's then R joint's.
struct JointMatrixDerivatives {
  std::vector<sensitivity::JointSolidInput> s_inputs, r_inputs;
  std::shared_ptr<const std::vector<core::Matrix6>> s_dk, r_dk;
};

// The bonded joint solids': the adjoint on the leg's own superelements (kept with them).
JointMatrixDerivatives bonded_derivatives(const casefile::CaseFile& c) {
  const JointSolids joints = case_joint_solids(c);  // the leg's own superelements, from the process's store
  JointMatrixDerivatives d;
  const mesh::JointBody s = case_joint_body(c, mesh::JointType::spherical, 0);
  const mesh::JointBody r = case_joint_body(c, mesh::JointType::revolute, 0);
  d.s_inputs = sensitivity::joint_solid_inputs(s);
  d.r_inputs = sensitivity::joint_solid_inputs(r);
  d.s_dk = sensitivity::joint_matrix_derivatives(joints.s_joint, s);
  d.r_dk = sensitivity::joint_matrix_derivatives(joints.r_joint, r);
  return d;
}

// The contact tangents': formed once per process for each setup (the tangents computed again on
// their meshes with the derivatives, a few contact solves per joint), and checked against the
// leg's tangents, which may come from the superelement folder.
JointMatrixDerivatives contact_tangent_derivatives(const casefile::CaseFile& c) {
  static std::mutex lock;
  static std::map<std::string, JointMatrixDerivatives> formed;
  const ContactTangentSetup setup = contact_tangent_setup(c);
  const std::scoped_lock hold(lock);
  if (const auto it = formed.find(setup.key); it != formed.end()) return it->second;
  const JointSolids leg = case_contact_tangent_solids(c);
  JointMatrixDerivatives d;
  for (const mesh::JointType type : {mesh::JointType::spherical, mesh::JointType::revolute}) {
    const bool s = type == mesh::JointType::spherical;
    const mesh::JointBody& body = s ? setup.s : setup.r;
    const mesh::JointMesh joint =
        s ? mesh::mesh_spherical_joint(body.spherical) : mesh::mesh_revolute_joint(body.revolute);
    const joints::ContactTangentOptions with_derivatives = joints::with_input_derivatives(body, joint, setup.options);
    joints::ContactTangentInputDerivatives x = joints::contact_tangent_input_derivatives(
        body, joint, case_contact_tangent(c, setup, joint, type, with_derivatives));
    const core::Matrix6& used = s ? leg.s_matrix : leg.r_matrix;
    // The same inputs give the same tangent to the solves' rounding (~1e-9 of its entries, which
    // another process's thread count may change): a difference far above it is another setup.
    if ((x.tangent.stiffness - used).norm() > 1e-6 * used.norm()) {
      throw core::Error(
          core::ErrorKind::internal,
          fmt::format("{}: the {}'s contact tangent formed with its derivatives differs from the leg's by "
                      "{:.3g} of its norm (a stored tangent of other inputs?)",
                      c.path, mesh::to_string(type), (x.tangent.stiffness - used).norm() / used.norm()));
    }
    auto dk = std::make_shared<const std::vector<core::Matrix6>>(std::move(x.dk));
    (s ? d.s_inputs : d.r_inputs) = std::move(x.inputs);
    (s ? d.s_dk : d.r_dk) = std::move(dk);
  }
  return formed.emplace(setup.key, std::move(d)).first->second;
}

}  // namespace

bool differentiates_joint_solids(const casefile::CaseFile& c, const casefile::FeSpec& fe) noexcept {
  return (fe.joint_springs == mesh::JointRepresentation::bonded_solids ||
          fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids) &&
         c.fe.joint_matrices != casefile::JointMatrixSource::joint_stiffness_file;
}

std::vector<sensitivity::JointInputSensitivity> fe_joint_input_sensitivities(
    const casefile::CaseFile& c, const casefile::FeSpec& fe, const FeEvaluation& ev,
    const analytic::StiffnessMatrix& stiffness, const std::vector<sensitivity::Response>& responses) {
  std::vector<sensitivity::JointInputSensitivity> out;
  if (!differentiates_joint_solids(c, fe)) return out;
  const JointMatrixDerivatives d = fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids
                                       ? contact_tangent_derivatives(c)
                                       : bonded_derivatives(c);
  for (const mesh::JointType type : {mesh::JointType::spherical, mesh::JointType::revolute}) {
    const bool spherical = type == mesh::JointType::spherical;
    const auto& inputs = spherical ? d.s_inputs : d.r_inputs;
    const auto& dkj = spherical ? d.s_dk : d.r_dk;
    const auto dk = sensitivity::leg_joint_solid_derivatives(ev.leg, ev.unit_loads, ev.condensation, type, *dkj);
    std::vector<core::Matrix6> homogenised;
    for (const core::Matrix6& x : dk)
      homogenised.push_back(analytic::homogenise(x, stiffness.homogenisation, stiffness.characteristic_length_m));
    const auto derivatives = sensitivity::response_derivatives(stiffness, homogenised);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      sensitivity::JointInputSensitivity s;
      s.input = inputs[i];
      s.dk = homogenised[i];
      s.derivative = derivatives[i];
      for (std::size_t r = 0; r < responses.size() && r < s.derivative.size(); ++r) {
        const double value = responses[r].value;
        s.elasticity.push_back(value != 0.0 ? s.derivative[r] * s.input.value_si / value : 0.0);
      }
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace pkm::pipeline
