#pragma once
// The "sensitivity" block of a model's record in a study with [study] sensitivity = true
// (docs/batch.md, "Records"): the inputs (case keys, in sensitivity::input_table() order), their
// values (SI), the derivatives (per SI unit) of the diagonal entries, the eigenvalues,
// trace(K^-1) and the KSI, and with the case's [sensitivity] uncertain inputs the first-order
// standard deviations about the spread's centres and the responses there, with the spread in
// words; for an FE leg whose joints are bonded joint solids condensed from the case's [joints],
// the same derivatives with respect to the joint solids' own inputs.
#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sensitivity/model_sensitivity.hpp"
#include "sensitivity/responses.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::batch {

/// One response's Monte Carlo statistics at a pose.
struct MonteCarloStatistics {
  double mean = 0.0, sd = 0.0, p025 = 0.0, p975 = 0.0;
};

/// The Monte Carlo of a model at a pose ([study] monte_carlo_samples): the samples drawn, the
/// samples at which the model failed (skipped), the seed ([sensitivity] seed: the same draws at
/// every pose) and
/// per principal response its statistics over the samples that gave it.
struct MonteCarloRecord {
  std::int64_t samples = 0;
  std::int64_t failed_samples = 0;
  std::uint64_t seed = 0;
  std::map<std::string, MonteCarloStatistics> responses;
};

/// The derivatives with respect to the joint solids' inputs (their parts' E and nu, their
/// dimensions; sensitivity::joint_solid_input_keys() order) of an FE leg with bonded joint solids.
struct JointInputsRecord {
  std::vector<std::string> symbols;  ///< "R t_eye", one per key
  std::vector<double> values;        ///< SI ("Pa", "1", "m"), one per key
  /// Per principal response, as SensitivityRecord::derivatives: dR/dp per joint input (NaN, null
  /// in the JSON, for a dimension without a design velocity), none where the response has no
  /// derivative.
  std::map<std::string, std::optional<std::vector<double>>> derivatives;
};

struct SensitivityRecord {
  std::vector<double> input_values;  ///< SI, one per sensitivity::input_table() entry
  /// Per response name ("K11", "lambda1", "trace_compliance", "ksi"): dR/dp per input (NaN, null
  /// in the JSON, for an input the model's method does not differentiate), or none where the
  /// response has no derivative (a repeated eigenvalue).
  std::map<std::string, std::optional<std::vector<double>>> derivatives;
  /// With a spread: per response, the first-order sd and the response at the spread's centres.
  std::optional<std::map<std::string, double>> first_order_sd, first_order_centre;
  std::optional<std::string> spread;  ///< the spread in words
  std::optional<MonteCarloRecord> monte_carlo;
  std::optional<JointInputsRecord> joint_inputs;  ///< with bonded joint solids (pipeline/fe_joint_sensitivity.hpp)
};

/// The Monte Carlo block of the bands `bands` (sensitivity::add_monte_carlo), of the principal
/// responses that have samples.
[[nodiscard]] MonteCarloRecord monte_carlo_record(const std::vector<sensitivity::ResponseBand>& bands,
                                                  std::int64_t samples, std::int64_t failed, std::uint64_t seed);

/// `at_centre`: the responses with their derivatives at the spread's centres (given when the
/// spread has inputs), from which the first-order sd and the value at the centres are taken.
/// `differentiated`: the inputs the model's method differentiates; the others' derivatives are
/// recorded as NaN (null). A derivative of a differentiated input that is not finite is the
/// model's numerical failure at this pose: throws core::Error (numerical) naming the response
/// and the input, which the batch records against the model.
[[nodiscard]] SensitivityRecord sensitivity_record(const std::vector<sensitivity::Response>& responses,
                                                   const sensitivity::InputValues& inputs,
                                                   const std::optional<sensitivity::UncertaintySpec>& spread,
                                                   const std::vector<sensitivity::Response>& at_centre,
                                                   const std::array<bool, sensitivity::kInputCount>& differentiated =
                                                       sensitivity::ModelSensitivity::all_differentiated());

/// The joint-input block of the model whose responses are `responses` (the principal ones are
/// kept) and whose joint inputs are `joint_inputs` (pipeline::fe_joint_input_sensitivities, in
/// joint_solid_input_keys() order). A derivative of a differentiated input that is not finite
/// throws core::Error (numerical), as sensitivity_record does.
[[nodiscard]] JointInputsRecord joint_inputs_record(
    const std::vector<sensitivity::Response>& responses,
    const std::vector<sensitivity::JointInputSensitivity>& joint_inputs);

[[nodiscard]] nlohmann::json to_json(const SensitivityRecord& r);

/// Reads the block at `where` (a path in the record, for messages). Throws core::Error of kind io
/// naming the field and its value unless: inputs are the known keys in order, input_values and
/// every derivative array one finite number or null per input (all null: no derivative; some
/// null: inputs not differentiated), first_order_sd (optional) finite numbers >= 0, first_order_centre (optional)
/// finite numbers, spread (optional) text, monte_carlo (optional): samples an integer > 0,
/// failed_samples an integer in [0, samples], seed a 16-digit hex text, and per response finite
/// mean, sd >= 0, p025 <= p975; joint_inputs (optional): inputs the joint_solid_input_keys() in
/// order, symbols text and input_values finite numbers one per input, derivatives as above
/// with one finite number or null per joint input, for the same responses as "derivatives".
[[nodiscard]] SensitivityRecord sensitivity_record_from_json(const nlohmann::json& s, const std::string& where);

}  // namespace pkm::batch
