#include "pipeline/fe_joint_sensitivity.hpp"

#include <utility>

#include "pipeline/joint_solids.hpp"
#include "sensitivity/joint_solid_derivatives.hpp"

namespace pkm::pipeline {

bool differentiates_joint_solids(const casefile::CaseFile& c, const casefile::FeSpec& fe) noexcept {
  return fe.joint_springs == mesh::JointRepresentation::bonded_solids &&
         c.fe.joint_matrices != casefile::JointMatrixSource::joint_stiffness_file;
}

std::vector<sensitivity::JointInputSensitivity> fe_joint_input_sensitivities(
    const casefile::CaseFile& c, const casefile::FeSpec& fe, const FeEvaluation& ev,
    const analytic::StiffnessMatrix& stiffness, const std::vector<sensitivity::Response>& responses) {
  std::vector<sensitivity::JointInputSensitivity> out;
  if (!differentiates_joint_solids(c, fe)) return out;
  const JointSolids joints = case_joint_solids(c);  // the leg's own superelements, from the process's store
  for (const auto& [type, joint] :
       {std::pair{mesh::JointType::spherical, joints.s_joint}, std::pair{mesh::JointType::revolute, joints.r_joint}}) {
    const mesh::JointBody body = case_joint_body(c, type, 0);
    const auto inputs = sensitivity::joint_solid_inputs(body);
    const auto dkj = sensitivity::joint_matrix_derivatives(joint, body);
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
