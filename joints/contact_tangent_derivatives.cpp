#include "joints/contact_tangent_derivatives.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <limits>
#include <utility>

#include "core/error.hpp"
#include "sensitivity/joint_solid_derivatives.hpp"

namespace pkm::joints {

namespace {

bool is_dimension(const sensitivity::JointSolidInput& in) {
  return in.material_parts == 0U;
}

}  // namespace

ContactTangentOptions with_input_derivatives(const mesh::JointBody& body, const mesh::JointMesh& joint,
                                             ContactTangentOptions options) {
  options.with_material_derivatives = true;
  options.design_velocities.clear();
  for (const sensitivity::JointSolidInput& in : sensitivity::joint_solid_inputs(body))
    if (is_dimension(in) && in.differentiated)
      options.design_velocities.push_back(sensitivity::joint_mesh_design_velocity(body, in.key, joint));
  return options;
}

ContactTangentInputDerivatives contact_tangent_input_derivatives(const mesh::JointBody& body,
                                                                 const mesh::JointMesh& joint,
                                                                 JointContactTangent tangent) {
  std::vector<sensitivity::JointSolidInput> inputs = sensitivity::joint_solid_inputs(body);
  std::size_t dimensions = 0;
  for (const auto& in : inputs) dimensions += is_dimension(in) && in.differentiated ? 1 : 0;
  if (tangent.type != body.type || tangent.part_material_derivatives.size() != joint.part_names.size() ||
      tangent.shape_derivatives.size() != dimensions) {
    throw core::Error(
        core::ErrorKind::internal,
        fmt::format("contact tangent derivatives: a tangent of the {} with {} parts' and {} shape "
                    "derivatives for the {} of {} parts and {} differentiated dimensions",
                    mesh::to_string(tangent.type), tangent.part_material_derivatives.size(),
                    tangent.shape_derivatives.size(), mesh::to_string(body.type), joint.part_names.size(), dimensions));
  }
  ContactTangentInputDerivatives out;
  out.tangent = std::move(tangent);
  out.inputs = std::move(inputs);
  const auto& parts = out.tangent.part_material_derivatives;
  std::size_t next_dimension = 0;
  for (const sensitivity::JointSolidInput& in : out.inputs) {
    if (is_dimension(in)) {
      out.dk.push_back(in.differentiated ? out.tangent.shape_derivatives[next_dimension++]
                                         : core::Matrix6::Constant(std::numeric_limits<double>::quiet_NaN()));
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
