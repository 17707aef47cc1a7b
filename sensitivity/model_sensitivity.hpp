#pragma once
// One model's stiffness at a pose with its derivatives and responses: what the sensitivity
// command, the batch and the reports share.
#include <array>
#include <string>
#include <vector>

#include "analytic/model_options.hpp"
#include "analytic/stiffness_matrix.hpp"
#include "sensitivity/responses.hpp"

namespace pkm::sensitivity {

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

  [[nodiscard]] static constexpr std::array<bool, kInputCount> all_differentiated() noexcept {
    std::array<bool, kInputCount> a{};
    for (auto& x : a) x = true;
    return a;
  }
};

}  // namespace pkm::sensitivity
