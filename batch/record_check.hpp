#pragma once
// The full check of a batch record read back from a results store (format: docs/batch.md,
// "Records"): schema, types, sizes, finiteness and the consistency of its status with its
// models and errors. A store counts a pose as done only when its record passes, so a damaged
// record can never stand for a finished pose.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/pose_record.hpp"

namespace pkm::batch {

/// What the check needs of the store: the record's expected key, the store's case hash and
/// its model list (study order).
struct RecordExpectation {
  std::string key;
  std::string case_hash;
  std::vector<std::string> models;
  std::vector<std::string> sensitivity_models;  ///< models whose results must carry "sensitivity"
  std::vector<std::string> joint_input_models;  ///< of those, the ones whose "sensitivity" has "joint_inputs"
};

/// The first defect of `record`, as a phrase naming the field and the value ("models.fe_beam.k
/// row 3 is not 6 entries"); empty when the record is sound. Checks: format and version; every
/// field as batch::pose_record_from_json reads it (presence, type, range, names); key and case
/// hash; models of the store only, each with the sensitivity block when the store asks for it
/// (with its joint-input block exactly when the store lists the model for it)
/// and the extrapolated model with its richardson block (both read and checked as
/// record_sensitivity and record_extrapolation say); for every FE x analytic pair of models present, its comparison.
/// Status consistency: "ok" has every store model and no error; "partial" has at least one
/// model and one error; "failed" has no model and at least one error; in every status each
/// store model is either in models or named by an error. Each model's indices against its K (the
/// diagonal K's, positive_definite exactly when the smallest eigenvalue is positive, and a
/// finite trace(K^-1) only then); each comparison against its key (fe:analytic) and its counts
/// (all_agree exactly when none disagrees, a maximum >= 0).
/// `read` (when given) receives the typed record of a sound one.
[[nodiscard]] std::string record_defect(const nlohmann::json& record, const RecordExpectation& expected,
                                        PoseRecord* read = nullptr);

}  // namespace pkm::batch
