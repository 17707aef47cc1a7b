#include "mesh/reduced_leg_expansion.hpp"

#include <fmt/format.h>

#include "fem/error.hpp"
#include "fem/superelement.hpp"

namespace pkm::mesh {

ExpandedLeg expand_reduced_leg(const LegFeModel& reduced, const fem::DofMap& dofs,
                               const Eigen::MatrixXd& displacements) {
  if (displacements.rows() != dofs.size()) {
    throw fem::InputError(
        fmt::format("expand_reduced_leg: {} displacement rows for {} DOFs", displacements.rows(), dofs.size()));
  }
  ExpandedLeg out;
  out.leg = reduced;
  fem::Model& m = out.leg.model;
  // Per instance: the appended nodes of its body and their recovered displacements.
  std::vector<std::pair<std::vector<fem::NodeId>, Eigen::MatrixXd>> recovered;
  const auto& instances = reduced.model.superelements();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const fem::SuperelementInstance& inst = instances[i];
    const fem::Superelement& body = *inst.body;
    if (body.model_solids.empty() || body.boundary_model_nodes.size() != inst.nodes.size()) {
      throw fem::InputError(
          fmt::format("expand_reduced_leg: superelement {} carries no interior model to draw", body.name));
    }
    const fem::Vec3 t = m.node(inst.nodes[0]).position - inst.rotation * body.boundary_positions[0];
    std::vector<fem::NodeId> map(body.model_positions.size(), -1);
    for (std::size_t k = 0; k < inst.nodes.size(); ++k)
      map[static_cast<std::size_t>(body.boundary_model_nodes[k])] = inst.nodes[k];
    std::vector<fem::NodeId> added;
    for (std::size_t n = 0; n < map.size(); ++n) {
      if (map[n] >= 0) continue;
      map[n] = m.add_node(inst.rotation * body.model_positions[n] + t, body.model_num_dofs[n]);
      added.push_back(static_cast<fem::NodeId>(n));
    }
    std::vector<std::int32_t> materials;
    for (const auto& mat : body.model_materials) materials.push_back(m.add_solid_material(mat));
    const int part = i < reduced.superelement_part.size() ? reduced.superelement_part[i] : 0;
    for (const fem::SolidElement& e : body.model_solids) {
      std::vector<fem::NodeId> nodes;
      for (int a = 0; a < fem::num_nodes(e.type); ++a) nodes.push_back(map[static_cast<std::size_t>(e.nodes[a])]);
      m.add_solid(e.type, materials[static_cast<std::size_t>(e.material)], nodes);
      out.leg.solid_part.push_back(part);
    }
    // Boundary displacements into the body frame, recovered, back into frame O.
    const Eigen::MatrixXd u_body = fem::rotate_row_blocks(
        inst.rotation, fem::recover_interior(body, fem::boundary_motion_in_body_frame(inst, dofs, displacements)));
    std::vector<Eigen::Index> offset(body.model_num_dofs.size() + 1, 0);
    for (std::size_t n = 0; n < body.model_num_dofs.size(); ++n) offset[n + 1] = offset[n] + body.model_num_dofs[n];
    Eigen::MatrixXd u_added(0, displacements.cols());
    Eigen::Index total = 0;
    for (fem::NodeId n : added) total += body.model_num_dofs[static_cast<std::size_t>(n)];
    u_added.resize(total, displacements.cols());
    Eigen::Index r = 0;
    for (fem::NodeId n : added) {
      const int nd = body.model_num_dofs[static_cast<std::size_t>(n)];
      u_added.middleRows(r, nd) = u_body.middleRows(offset[static_cast<std::size_t>(n)], nd);
      r += nd;
    }
    recovered.emplace_back(std::move(added), std::move(u_added));
  }
  const fem::DofMap full(m);
  out.displacements.resize(full.size(), displacements.cols());
  out.displacements.topRows(displacements.rows()) = displacements;
  Eigen::Index r = displacements.rows();
  for (const auto& [added, u] : recovered) {
    out.displacements.middleRows(r, u.rows()) = u;
    r += u.rows();
  }
  return out;
}

}  // namespace pkm::mesh
