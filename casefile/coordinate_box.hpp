#pragma once
// The names of a configuration's independent coordinates in case files, and the optional
// sampling box given by the three keys <name>_range_deg / <name>_range_mm.
#include <array>
#include <optional>

#include "casefile/table_reader.hpp"
#include "geometry/workspace.hpp"

namespace pkm::casefile {

/// I: alpha, beta, zc; III: alpha_prime, gamma, yc (angles then the position coordinate).
[[nodiscard]] std::array<const char*, 3> coordinate_keys(geometry::Configuration c) noexcept;

/// Reads <q1>_range_deg, <q2>_range_deg, <q3>_range_mm ([min, max] each) into a box in rad
/// and m; nullopt when none is given. Throws CaseError naming file:line and key for a range
/// with min > max or when only some of the three are given.
[[nodiscard]] std::optional<geometry::CoordinateBox> parse_coordinate_box(TableReader& r, geometry::Configuration c);

}  // namespace pkm::casefile
