#pragma once
// Reports of a leg at a pose (`pkmfem pose`): strokes, parasitic motions, joint frames and
// limit margins, as text for people and as JSON (docs/user-guide.md lists the fields).
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/joint_limits.hpp"
#include "geometry/pose.hpp"

namespace pkm::postproc {

/// The pose as JSON, SI units, with the unit of every field in its name.
[[nodiscard]] nlohmann::json pose_json(const geometry::LegParameters& p, const geometry::LegState& st);

/// The same content as text, in mm and degrees (units printed).
[[nodiscard]] std::string pose_text(const geometry::LegParameters& p, const geometry::LegState& st);

/// A vector as a JSON array.
[[nodiscard]] nlohmann::json to_json(const Eigen::Vector3d& v);

}  // namespace pkm::postproc
