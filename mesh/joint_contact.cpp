#include "mesh/joint_contact.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace pkm::mesh {

JointContactModel make_spherical_contact_model(const JointMesh& joint) {
  if (joint.part_names.size() != 2 || joint.part_names[0] != "stud" || joint.part_names[1] != "housing") {
    throw std::invalid_argument(fmt::format("make_spherical_contact_model: expected the parts stud, housing; got {}",
                                            fmt::join(joint.part_names, ", ")));
  }
  JointContactModel c;
  fem::Model& m = c.joint.model;
  std::vector<std::int32_t> material;
  for (const auto& mat : joint.part_materials) material.push_back(m.add_solid_material(mat));
  c.joint.mesh_nodes.reserve(joint.mesh.nodes.size());
  for (const fem::Vec3& p : joint.mesh.nodes) c.joint.mesh_nodes.push_back(m.add_node(p, 3));
  // The housing's copies of the interface nodes.
  std::unordered_map<std::int32_t, fem::NodeId> copy;
  for (std::int32_t n : joint.interface_nodes) {
    const fem::NodeId d = m.add_node(joint.mesh.nodes[static_cast<std::size_t>(n)], 3);
    copy.emplace(n, d);
    c.duplicate_of_interface.push_back(d);
  }
  std::array<fem::NodeId, 10> ns{};
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e) {
    const bool housing = joint.element_part[e] == 1;
    for (std::size_t i = 0; i < 10; ++i) {
      const std::int32_t n = joint.mesh.elements[e][i];
      const auto it = housing ? copy.find(n) : copy.end();
      ns[i] = it != copy.end() ? it->second : c.joint.mesh_nodes[static_cast<std::size_t>(n)];
    }
    m.add_solid(fem::SolidType::Tet10, material[static_cast<std::size_t>(joint.element_part[e])], ns);
  }
  for (std::int32_t n : joint.mounting_nodes) {
    m.add_support(c.joint.mesh_nodes[static_cast<std::size_t>(n)], fem::kTranslations);
    if (const auto it = copy.find(n); it != copy.end()) m.add_support(it->second, fem::kTranslations);
  }
  c.joint.reference = m.add_node(joint.centre, 6);
  std::vector<fem::NodeId> loaded;
  for (std::int32_t n : joint.loaded_nodes) loaded.push_back(c.joint.mesh_nodes[static_cast<std::size_t>(n)]);
  m.add_rigid_coupling(c.joint.reference, loaded);
  m.add_support(c.joint.reference, fem::kRotations);  // the frictionless ball would spin
  std::vector<fem::NodeId> ball;
  for (std::int32_t n : joint.interface_nodes) ball.push_back(c.joint.mesh_nodes[static_cast<std::size_t>(n)]);
  c.slave_faces = fem::boundary_faces(m, ball);
  c.master_faces = fem::boundary_faces(m, c.duplicate_of_interface);
  return c;
}

std::vector<ContactLoadStep> spherical_contact_load_deflection(const JointMesh& joint, const fem::Vec3& direction,
                                                               const std::vector<double>& loads_n,
                                                               const JointContactOptions& o) {
  if (loads_n.empty() || !(loads_n.front() > 0.0) || !std::is_sorted(loads_n.begin(), loads_n.end()) ||
      std::adjacent_find(loads_n.begin(), loads_n.end()) != loads_n.end()) {
    throw std::invalid_argument("spherical_contact_load_deflection: loads must be positive and increasing");
  }
  const JointContactModel c = make_spherical_contact_model(joint);
  double e_min = joint.part_materials[0].youngs_modulus_pa;
  for (const auto& mat : joint.part_materials) e_min = std::min(e_min, mat.youngs_modulus_pa);
  // The interface size: the shortest corner-to-corner edge of the slave faces (the mesh's
  // interface_element_size is not stored with the mesh).
  double h = 1e300;
  const auto& model = c.joint.model;
  for (const auto& f : c.slave_faces) {
    for (int a = 0; a < 3; ++a) {
      h = std::min(h, (model.node(f[static_cast<std::size_t>(a)]).position -
                       model.node(f[static_cast<std::size_t>((a + 1) % 3)]).position)
                          .norm());
    }
  }
  fem::ContactOptions co;
  co.penalty_n_per_m3 = o.penalty_factor * e_min / h;
  co.clearance_m = o.clearance_m;
  co.search_distance_m = std::max(2.0 * h, 10.0 * o.clearance_m);
  co.penetration_tolerance_m = o.penetration_tolerance_m;
  co.max_iterations = o.max_iterations;
  const fem::Vec3 d = direction.normalized();
  const fem::DofMap dofs(model);
  std::vector<ContactLoadStep> steps;
  for (double f : loads_n) {
    fem::Vec6 load = fem::Vec6::Zero();
    load.head<3>() = f * d;
    const fem::LoadCase lc{"contact", {{c.joint.reference, load}}};
    const fem::ContactSolution s = fem::solve_contact(model, lc, c.slave_faces, c.master_faces, co);
    // The reference node's translations: its first three DOFs in the full vector.
    ContactLoadStep st;
    st.load_n = f;
    fem::Vec3 u;
    for (int k = 0; k < 3; ++k) u[k] = s.displacement(dofs.dof(c.joint.reference, k));
    st.deflection_m = d.dot(u);
    st.secant_n_per_m = f / st.deflection_m;
    st.tangent_n_per_m =
        steps.empty() ? st.secant_n_per_m : (f - steps.back().load_n) / (st.deflection_m - steps.back().deflection_m);
    st.iterations = s.iterations;
    st.paired_nodes = s.nodes.size();
    for (const auto& n : s.nodes) st.active_nodes += n.active ? 1 : 0;
    st.normal_force_n = s.normal_force_n;
    st.max_penetration_m = s.max_penetration_m;
    steps.push_back(st);
  }
  return steps;
}

double bonded_stiffness_rotations_held(const JointMesh& joint, const fem::Vec3& direction) {
  const JointModel jm = make_bonded_joint_model(joint);
  fem::StaticAnalysis an(jm.model);
  const fem::Condensation c = an.condense(jm.reference);
  const fem::Vec3 d = direction.normalized();
  const fem::Mat3 ktt = c.stiffness.topLeftCorner<3, 3>();
  return 1.0 / d.dot(ktt.inverse() * d);
}

}  // namespace pkm::mesh
