#pragma once
// The names of the joints, of the directions the mechanism loads them in, and of the contact
// measures: enums with one name table each, as used in case files ([joints]), the joint
// stiffness file, reports and the joints command. Gmsh-free (casefile/ uses it).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pkm::mesh {

/// The two joints of a limb: S (spherical: ball in a socket) and R (revolute: pin, eye and
/// clevis).
enum class JointType { spherical, revolute };

/// A joint's loaded direction, in the joint's own frame (mesh/joint_models.hpp): S radial (x)
/// and axial (z, along the stud); R radial along the link (z), radial across the clevis (x) and
/// axial along the pin (y). Listed in the joint stiffness file's order.
enum class JointDirection {
  spherical_radial,
  spherical_axial,
  revolute_radial_along_link,
  revolute_radial_across_clevis,
  revolute_axial
};

/// Which contact stiffness becomes Ksp / Krp: the secant load / deflection from the unloaded
/// state, or the tangent (the last load step's difference quotient).
enum class ContactMeasure { secant, tangent };

/// The sign of a link's axial force, which decides the side a joint's contact closes on (the
/// preload of the joints' contact tangents, joints/contact_tangent.hpp).
enum class LinkLoad { compression, tension };

/// "spherical" | "revolute" (case files, the joint stiffness file).
[[nodiscard]] const char* name(JointType t) noexcept;
/// "S joint" | "R joint" (messages and descriptions).
[[nodiscard]] const char* to_string(JointType t) noexcept;
/// The direction's name within its joint: "radial", "axial", "radial_along_link", ...
[[nodiscard]] const char* name(JointDirection d) noexcept;
/// "secant" | "tangent".
[[nodiscard]] const char* name(ContactMeasure m) noexcept;

[[nodiscard]] JointType joint_of(JointDirection d) noexcept;
/// "<joint>_<direction>", e.g. "spherical_axial" (the file's table names).
[[nodiscard]] std::string key(JointDirection d);
/// Every direction, in the file's order.
[[nodiscard]] const std::vector<JointDirection>& all_joint_directions();
/// The directions of one joint, in the file's order.
[[nodiscard]] std::vector<JointDirection> directions_of(JointType t);
/// The direction of joint `t` named `s`; none when `t` has no such direction.
[[nodiscard]] std::optional<JointDirection> find_direction(JointType t, std::string_view s);
/// The names find_direction accepts for `t`, in order.
[[nodiscard]] std::vector<std::string> direction_names(JointType t);
[[nodiscard]] std::optional<JointType> find_joint_type(std::string_view s);
[[nodiscard]] std::optional<ContactMeasure> find_contact_measure(std::string_view s);
[[nodiscard]] std::vector<std::string> contact_measure_names();
/// "compression" | "tension".
[[nodiscard]] const char* name(LinkLoad l) noexcept;
[[nodiscard]] std::optional<LinkLoad> find_link_load(std::string_view s);
[[nodiscard]] std::vector<std::string> link_load_names();

}  // namespace pkm::mesh
