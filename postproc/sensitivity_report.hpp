#pragma once
// The sensitivity of the stiffness to its inputs as JSON, and as one document rendered as
// text, Markdown and HTML (postproc/document.hpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "postproc/document.hpp"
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

/// The uncertain inputs and how the bands read (first order, Monte Carlo); with the bands.
[[nodiscard]] std::string uncertainty_conventions_text(const sensitivity::UncertaintySpec& spec);

[[nodiscard]] nlohmann::json sensitivity_json(const SensitivityReport& r);
/// The report as one document: the conventions, the inputs, per model its elasticity table
/// (with the dominant inputs) and a tornado chart (HTML) of each diagonal entry, eigenvalue
/// and index, then the uncertainty bands. Its HTML rendering is self-contained (inline SVG).
[[nodiscard]] Document sensitivity_document(const SensitivityReport& r);

}  // namespace pkm::postproc
