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
  std::vector<Response> responses;
};

}  // namespace pkm::sensitivity
