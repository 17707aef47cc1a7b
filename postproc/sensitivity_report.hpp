#pragma once
// The sensitivity of the stiffness to its inputs as text, JSON, Markdown and HTML (with a
// tornado chart of the elasticities of each eigenvalue, diagonal entry and index).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensitivity/inputs.hpp"
#include "sensitivity/model_sensitivity.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::postproc {

struct SensitivityReport {
  std::string case_name;
  std::string case_path;
  std::string pose;  ///< the pose in words (configuration and q, with units)
  sensitivity::InputValues inputs;
  std::vector<sensitivity::ModelSensitivity> models;
  /// With the case's [sensitivity]: the uncertain inputs and each model's bands.
  sensitivity::UncertaintySpec uncertainty;
  std::vector<sensitivity::ModelUncertainty> bands;
  sensitivity::PoseHold hold = sensitivity::PoseHold::coordinates;  ///< what the architecture's derivatives hold
};

/// What is held fixed and how the figures read; printed in every output.
[[nodiscard]] std::string sensitivity_conventions_text(sensitivity::PoseHold hold);

[[nodiscard]] std::string sensitivity_text(const SensitivityReport& r);
[[nodiscard]] nlohmann::json sensitivity_json(const SensitivityReport& r);
[[nodiscard]] std::string sensitivity_markdown(const SensitivityReport& r);
/// A self-contained page (inline SVG, no external resource).
[[nodiscard]] std::string sensitivity_html(const SensitivityReport& r);

}  // namespace pkm::postproc
