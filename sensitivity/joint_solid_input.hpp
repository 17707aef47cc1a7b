#pragma once
// One input of a joint solid (sensitivity/joint_solid_derivatives.hpp), what the sensitivity
// reports name it by.
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/joint_names.hpp"

namespace pkm::sensitivity {

/// An input of a joint solid: a part's material constant or one of its dimensions, named by its
/// [joints] case key.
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

/// The keys of the S joint's inputs, then the R joint's: the order in which the FE legs give
/// their joint inputs (pipeline::fe_joint_input_sensitivities) and the batch records them.
[[nodiscard]] std::vector<std::string> joint_solid_input_keys();

}  // namespace pkm::sensitivity
