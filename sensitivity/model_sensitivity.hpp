#pragma once
// One model's stiffness at a pose with its derivatives and responses: what the sensitivity
// command, the batch and the reports share.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "analytic/model_options.hpp"
#include "analytic/stiffness_matrix.hpp"
#include "core/error.hpp"
#include "sensitivity/joint_solid_input.hpp"
#include "sensitivity/responses.hpp"

namespace pkm::sensitivity {

/// One input of a joint solid (sensitivity/joint_solid_derivatives.hpp) in an FE leg whose
/// joints are the joint solids' matrices.
struct JointInputSensitivity {
  JointSolidInput input;
  core::Matrix6 dk = core::Matrix6::Zero();  ///< dK/dp in K's convention, per SI unit (NaN: not differentiated)
  std::vector<double> derivative;            ///< of each response, in ModelSensitivity::responses order
  std::vector<double> elasticity;            ///< (p/R) dR/dp, 0 where R = 0
};

struct ModelSensitivity {
  std::string model;                            ///< "paper", "consistent", "fe_beam"
  std::string method;                           ///< how the derivatives were obtained, in words
  analytic::StiffnessMatrix stiffness;          ///< K with its convention
  analytic::ModelOptions convention;            ///< the analytic options that define the convention
  std::array<core::Matrix6, kInputCount> dk{};  ///< dK/dp in K's convention, per SI unit of p
  /// false for an input the model's method does not differentiate (its dk and the responses'
  /// derivatives are NaN there): the solid legs' tube diameters and architecture.
  std::array<bool, kInputCount> differentiated = all_differentiated();
  std::vector<Response> responses;
  /// The joint solids' inputs, for an FE leg with `bonded_solids` joints condensed from the
  /// case's [joints] solids (empty otherwise): S joint's, then R joint's.
  std::vector<JointInputSensitivity> joint_inputs;

  [[nodiscard]] static constexpr std::array<bool, kInputCount> all_differentiated() noexcept {
    std::array<bool, kInputCount> a{};
    for (auto& x : a) x = true;
    return a;
  }
};

/// Puts each joint input's derivatives into the responses' joint_derivative (in
/// joint_solid_input_table() order, which `joint_inputs` follows; NaN where not differentiated),
/// so that a spread of the joint solids' inputs reaches the responses; nothing when
/// `joint_inputs` is empty.
inline void attach_joint_derivatives(std::vector<Response>& responses,
                                     const std::vector<JointInputSensitivity>& joint_inputs) {
  if (joint_inputs.empty()) return;
  const auto table = joint_solid_input_table();
  if (joint_inputs.size() != table.size()) {
    throw core::Error(core::ErrorKind::internal, "attach_joint_derivatives: not the joint solids' inputs in order");
  }
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (joint_inputs[i].input.key != table[i].key) {
      throw core::Error(core::ErrorKind::internal, "attach_joint_derivatives: not the joint solids' inputs in order");
    }
  }
  for (std::size_t r = 0; r < responses.size(); ++r) {
    auto& d = responses[r].joint_derivative;
    d.clear();
    for (const auto& ji : joint_inputs) {
      const bool known = ji.input.differentiated && r < ji.derivative.size();
      d.push_back(known ? ji.derivative[r] : std::numeric_limits<double>::quiet_NaN());
    }
  }
}

}  // namespace pkm::sensitivity
