#include "joints/contact_tangent_derivatives.hpp"

#include <fmt/format.h>

#include <limits>
#include <utility>

#include "core/error.hpp"
#include "sensitivity/joint_solid_derivatives.hpp"

namespace pkm::joints {

ContactTangentInputDerivatives contact_tangent_input_derivatives(const mesh::JointBody& body,
                                                                 const mesh::JointMesh& joint,
                                                                 JointContactTangent tangent) {
  if (tangent.type != body.type || tangent.part_material_derivatives.size() != joint.part_names.size()) {
    throw core::Error(core::ErrorKind::internal,
                      fmt::format("contact tangent derivatives: a tangent of the {} with {} parts' derivatives for the "
                                  "{} of {} parts",
                                  mesh::to_string(tangent.type), tangent.part_material_derivatives.size(),
                                  mesh::to_string(body.type), joint.part_names.size()));
  }
  ContactTangentInputDerivatives out;
  out.tangent = std::move(tangent);
  out.inputs = sensitivity::joint_solid_inputs(body);
  const auto& parts = out.tangent.part_material_derivatives;
  for (sensitivity::JointSolidInput& in : out.inputs) {
    if (in.material_parts == 0U) {
      in.differentiated = false;
      out.dk.push_back(core::Matrix6::Constant(std::numeric_limits<double>::quiet_NaN()));
      continue;
    }
    core::Matrix6 d = core::Matrix6::Zero();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (((in.material_parts >> i) & 1U) == 0U) continue;
      const fem::IsotropicMaterial& mat = joint.part_materials[i];
      const double meshed = in.poisson_ratio ? mat.poisson_ratio : mat.youngs_modulus_pa;
      if (meshed != in.value_si) {
        throw core::Error(core::ErrorKind::internal,
                          fmt::format("contact tangent derivatives: the mesh's {} has {} = {}, the body {}",
                                      joint.part_names[i], in.key, meshed, in.value_si));
      }
      d += parts[i][in.poisson_ratio ? 1 : 0];
    }
    out.dk.push_back(d);
  }
  return out;
}

}  // namespace pkm::joints
