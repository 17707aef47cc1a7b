#include "apps/joint_value_json.hpp"

namespace pkm::apps {

nlohmann::json joint_value_json(const casefile::JointStiffnessValue& v, double paper_n_per_m) {
  return nlohmann::json{{"value_n_per_m", v.value_n_per_m},
                        {"joint", mesh::name(mesh::joint_of(v.direction))},
                        {"direction", mesh::name(v.direction)},
                        {"value_source", casefile::name(v.value_source)},
                        {"meaning", v.meaning},
                        {"paper_n_per_m", paper_n_per_m},
                        {"ratio_to_paper", v.value_n_per_m / paper_n_per_m}};
}

}  // namespace pkm::apps
