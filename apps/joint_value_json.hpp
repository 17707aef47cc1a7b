#pragma once
// A value of the joint stiffness file (Ksp or Krp) as JSON, beside the paper's: the one mapping
// that `pkmfem joints --json` and `pkmfem report` write.
#include <nlohmann/json.hpp>

#include "casefile/joint_stiffness_file.hpp"

namespace pkm::apps {

/// {value_n_per_m, joint, direction, value_source, meaning, paper_n_per_m, ratio_to_paper}.
[[nodiscard]] nlohmann::json joint_value_json(const casefile::JointStiffnessValue& v, double paper_n_per_m);

}  // namespace pkm::apps
