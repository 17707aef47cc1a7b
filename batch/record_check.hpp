#pragma once
// The full check of a batch record read back from a results store (format: docs/batch.md,
// "Records"): schema, types, sizes, finiteness and the consistency of its status with its
// models and errors. A store counts a pose as done only when its record passes, so a damaged
// record can never stand for a finished pose.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pkm::batch {

/// What the check needs of the store: the record's expected key, the store's case hash and
/// its model list (study order).
struct RecordExpectation {
  std::string key;
  std::string case_hash;
  std::vector<std::string> models;
  std::vector<std::string> sensitivity_models;  ///< models whose results must carry "sensitivity"
};

/// The first defect of `record`, as a phrase naming the field and the value ("models.fe_beam.k
/// row 3 has 5 entries, not 6"); empty when the record is sound. Checks: format and version;
/// key and case hash; configuration "I" or "III"; q three finite numbers; status "ok",
/// "partial" or "failed"; errors an array of objects with string model, type and message (and,
/// when present, kind the name of an error kind);
/// models an object of the store's models only, each with k 6x6 finite numbers and indices
/// (eigenvalues six finite numbers, finite determinant and ksi); comparisons an object with,
/// for every FE x analytic pair of models present, relative_difference 6x6 finite numbers and
/// finite max_relative_difference and disagreeing_entries; timings, when present, an object of
/// numbers. Status consistency: "ok" has every store model and no error; "partial" has at least
/// one model and one error; "failed" has no model and at least one error; in every status each
/// store model is either in models or named by an error.
[[nodiscard]] std::string record_defect(const nlohmann::json& record, const RecordExpectation& expected);

}  // namespace pkm::batch
