#pragma once
// The "richardson" block of the fe_solid_reduced_extrapolated model's record (docs/batch.md,
// "Records"): the three element sizes and reduced DOFs, each level's eigenvalues, and per
// eigenvalue its observed order (none when the three values are not monotone) and whether it
// was extrapolated; how many significant entries of K were. The model's "k" is the
// extrapolated stiffness itself.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace pkm::pipeline {
struct ExtrapolatedSolidLeg;
}

namespace pkm::batch {

struct ExtrapolationRecord {
  double ratio = 0.0;                                      ///< > 1
  std::array<double, 3> element_sizes_m{};                 ///< coarse to fine
  std::array<std::int64_t, 3> dofs{};                      ///< of the three reduced legs
  std::array<std::array<double, 6>, 3> eigenvalues{};      ///< per level, ascending
  std::array<std::optional<double>, 6> eigenvalue_orders;  ///< observed order; none when not monotone
  std::array<bool, 6> eigenvalue_extrapolated{};
  std::array<double, 6> extrapolated_eigenvalues{};
  std::array<double, 2> order_band{};  ///< the orders accepted as asymptotic
  int significant_entries = 0;         ///< of the upper triangle's 21
  int extrapolated_entries = 0;        ///< <= significant_entries
  std::string rule;                    ///< the rule in words (empty in a record without it)
};

[[nodiscard]] ExtrapolationRecord extrapolation_record(const pipeline::ExtrapolatedSolidLeg& leg);
[[nodiscard]] nlohmann::json to_json(const ExtrapolationRecord& r);

/// Reads the block at `where` (a path in the record, for messages). Throws core::Error of kind io
/// naming the field and its value unless: ratio > 1, three positive element sizes coarse to
/// fine, three positive DOF counts, three rows of six finite eigenvalues, the order band (two
/// positive numbers), six orders (finite or null), six booleans, six finite extrapolated
/// eigenvalues, 0 <= extrapolated_entries <= significant_entries <= 21.
[[nodiscard]] ExtrapolationRecord extrapolation_record_from_json(const nlohmann::json& b, const std::string& where);

}  // namespace pkm::batch
