#pragma once
// The "richardson" block of the fe_solid_reduced_extrapolated model's record (docs/batch.md,
// "Records"): the three element sizes and reduced DOFs, each level's eigenvalues, and per
// eigenvalue its observed order (null when the three values are not monotone) and whether it
// was extrapolated; how many significant entries of K were. The model's "k" is the
// extrapolated stiffness itself.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/extrapolated_solid.hpp"

namespace pkm::batch {

[[nodiscard]] nlohmann::json extrapolation_block(const pipeline::ExtrapolatedSolidLeg& leg);

/// The first defect of a richardson block as a phrase naming the field and the value; empty
/// when sound: ratio > 1, three positive element sizes coarse to fine, three DOF counts, three
/// rows of six finite eigenvalues, the order band (two positive numbers), six orders (finite or
/// null), six booleans, six finite
/// extrapolated eigenvalues, 0 <= extrapolated_entries <= significant_entries <= 21.
[[nodiscard]] std::string extrapolation_block_defect(const nlohmann::json& b, const std::string& where);

}  // namespace pkm::batch
