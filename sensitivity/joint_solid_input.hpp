#pragma once
// The inputs of the joint solids (sensitivity/joint_solid_derivatives.hpp): their names, units
// and kinds, the same for every case (the values are the case's), and one input with its value,
// what the sensitivity reports name it by.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/joint_models.hpp"
#include "mesh/joint_names.hpp"

namespace pkm::sensitivity {

/// What a joint solid's input is.
enum class JointInputKind {
  youngs_modulus,  ///< a part's E, Pa (> 0)
  poisson_ratio,   ///< a part's nu (in (-1, 0.5))
  length,          ///< a dimension, m (> 0)
  offset,          ///< a dimension that may be of either sign, m (the S housing's top above the ball's centre)
};

/// One joint-solid input's name and unit.
struct JointSolidInputInfo {
  mesh::JointType joint;
  std::string_view key;     ///< the [joints] case key, "joints.revolute.pin_diameter_mm"
  std::string_view symbol;  ///< "R d_pin"
  std::string_view si_unit;
  double case_to_si;  ///< the case key's unit to SI (1e-3 for _mm)
  JointInputKind kind;
};

/// The 24 inputs: the S joint's (its parts' E and nu, then its six dimensions), then the R
/// joint's (pin, eye and clevis E and nu, then its eight dimensions): the order of
/// joint_solid_inputs and of the batch's records.
[[nodiscard]] std::span<const JointSolidInputInfo> joint_solid_input_table() noexcept;

/// The index in joint_solid_input_table() of the input named by its case key or its symbol.
[[nodiscard]] std::optional<std::size_t> find_joint_solid_input(std::string_view key_or_symbol) noexcept;

/// The table's keys, in its order.
[[nodiscard]] std::vector<std::string> joint_solid_input_keys();

/// Sets the input `index` of joint_solid_input_table() to `value_si` in the options of its joint
/// (`s` for the S joint's, `r` for the R joint's): a dimension, or a part's E or nu (the R
/// clevis's: both lugs'). Nothing is validated (mesh::validate does).
void set_joint_solid_input(mesh::SphericalJointOptions& s, mesh::RevoluteJointOptions& r, std::size_t index,
                           double value_si);

/// An input of a joint solid: a part's material constant or one of its dimensions, named by its
/// [joints] case key, with the case's value.
struct JointSolidInput {
  mesh::JointType joint = mesh::JointType::spherical;
  std::string key;      ///< "joints.revolute.pin_diameter_mm"
  std::string symbol;   ///< "R d_pin"
  std::string si_unit;  ///< of the value and of the derivatives' denominator: "m", "Pa", "1"
  double value_si = 0.0;
  /// A material constant: bit i set for part i of mesh::JointMesh::part_names made of that
  /// material (the R clevis: both lugs); 0 for a dimension.
  std::uint32_t material_parts = 0U;
  bool poisson_ratio = false;  ///< a material constant that is nu (else E)
  bool differentiated =
      true;  ///< false: a dimension with no design velocity (the S rims': joint_solid_derivatives.hpp)
};

}  // namespace pkm::sensitivity
