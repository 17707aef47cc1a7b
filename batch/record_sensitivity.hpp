#pragma once
// The "sensitivity" block of a model's record in a study with [study] sensitivity = true
// (docs/batch.md, "Records"): the inputs (case keys), their values (SI), the derivatives (per SI
// unit) of the diagonal entries, the eigenvalues, trace(K^-1) and the KSI, and with the
// case's [sensitivity] uncertain inputs the first-order standard deviations about the spread's
// centres and the responses there, with the spread in words.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sensitivity/responses.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::batch {

/// `at_centre`: the responses with their derivatives at the spread's centres (given when the
/// spread has inputs), from which the first-order sd and the value at the centres are taken.
[[nodiscard]] nlohmann::json sensitivity_block(const std::vector<sensitivity::Response>& responses,
                                               const sensitivity::InputValues& inputs,
                                               const std::optional<sensitivity::UncertaintySpec>& spread,
                                               const std::vector<sensitivity::Response>& at_centre);

/// The first defect of a sensitivity block as a phrase naming the field and the value; empty
/// when sound: inputs the known keys in order, input_values and every derivative array one
/// finite number per input (a derivative array may be all null: no derivative), first_order_sd
/// (optional) finite numbers >= 0, first_order_centre (optional) finite numbers.
[[nodiscard]] std::string sensitivity_block_defect(const nlohmann::json& s, const std::string& where);

}  // namespace pkm::batch
