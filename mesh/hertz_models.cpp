#include "mesh/hertz_models.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "mesh/gmsh_session.hpp"

namespace pkm::mesh {

void validate(const SphereOnBlockOptions& o) {
  const bool ok = o.sphere_radius_m > 0 && o.block_radius_m > 0 && o.block_height_m > 0 && o.element_size_m > 0 &&
                  o.contact_element_size_m > 0 && o.contact_element_size_m <= o.element_size_m &&
                  o.grading_distance_m > 0 && o.refine_radius_m > 0 &&
                  o.refine_radius_m < std::min({o.sphere_radius_m, o.block_radius_m, o.block_height_m});
  if (!ok) {
    throw GmshError(fmt::format(
        "SphereOnBlockOptions: need lengths > 0, contact size <= element size, refine radius < min(R, R_b, H); got "
        "R={} R_b={} H={} h={} h_c={} refine={} grading={} [m]",
        o.sphere_radius_m, o.block_radius_m, o.block_height_m, o.element_size_m, o.contact_element_size_m,
        o.refine_radius_m, o.grading_distance_m));
  }
  try {
    fem::validate(o.material);
  } catch (const std::exception& e) {
    throw GmshError(fmt::format("SphereOnBlockOptions: material: {}", e.what()));
  }
}

SphereOnBlockModel make_sphere_on_block(const SphereOnBlockOptions& o) {
  validate(o);
  const double r = o.sphere_radius_m, rb = o.block_radius_m, hb = o.block_height_m;
  SolidMesh mesh;
  mesh.type = fem::SolidType::Tet10;
  std::vector<std::int32_t> part;
  {
    GmshSession session(o.verbose);
    gmsh_call("meshing the sphere on the block", [&] {
      namespace occ = gmsh::model::occ;
      gmsh::model::add("sphere_on_block");
      gmsh::vectorpair out;
      std::vector<gmsh::vectorpair> map;
      const int s = occ::addSphere(0, 0, r, r);
      const int sb = occ::addBox(0, 0, 0, r, r, r);
      occ::intersect({{3, s}}, {{3, sb}}, out, map);
      const gmsh::vectorpair sphere = out;
      const int c = occ::addCylinder(0, 0, -hb, 0, 0, hb, rb);
      const int cb = occ::addBox(0, 0, -hb, rb, rb, hb);
      occ::intersect({{3, c}}, {{3, cb}}, out, map);
      const gmsh::vectorpair block = out;
      occ::synchronize();
      const int ball = gmsh::model::mesh::field::add("Ball");
      gmsh::model::mesh::field::setNumber(ball, "Radius", o.refine_radius_m);
      gmsh::model::mesh::field::setNumber(ball, "Thickness", o.grading_distance_m);
      gmsh::model::mesh::field::setNumber(ball, "VIn", o.contact_element_size_m);
      gmsh::model::mesh::field::setNumber(ball, "VOut", o.element_size_m);
      gmsh::model::mesh::field::setNumber(ball, "XCenter", 0);
      gmsh::model::mesh::field::setNumber(ball, "YCenter", 0);
      gmsh::model::mesh::field::setNumber(ball, "ZCenter", 0);
      gmsh::model::mesh::field::setAsBackgroundMesh(ball);
      gmsh::option::setNumber("Mesh.MeshSizeMax", o.element_size_m);
      gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * o.contact_element_size_m);
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
      gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 1);
      gmsh::model::mesh::generate(3);
      gmsh::option::setNumber("Mesh.SecondOrderLinear", 0);
      gmsh::model::mesh::setOrder(2);
      const std::vector<int> perm = gmsh_to_pkm_order(11);
      std::vector<std::size_t> ntags;
      std::vector<double> coords, params;
      gmsh::model::mesh::getNodes(ntags, coords, params, -1, -1, false, false);
      std::unordered_map<std::size_t, std::size_t> pos;
      for (std::size_t i = 0; i < ntags.size(); ++i) pos[ntags[i]] = i;
      std::unordered_map<std::size_t, std::int32_t> index;
      const std::array<const gmsh::vectorpair*, 2> parts{&sphere, &block};
      for (std::size_t p = 0; p < 2; ++p) {
        for (const auto& [d, vol] : *parts[p]) {
          std::vector<std::size_t> et, en;
          gmsh::model::mesh::getElementsByType(11, et, en, vol);
          for (std::size_t e = 0; e < et.size(); ++e) {
            std::array<std::int32_t, 20> el{};
            el.fill(-1);
            for (std::size_t i = 0; i < 10; ++i) {
              const std::size_t tag = en[e * 10 + static_cast<std::size_t>(perm[i])];
              auto [it, fresh] = index.try_emplace(tag, static_cast<std::int32_t>(mesh.nodes.size()));
              if (fresh) {
                const std::size_t q = pos.at(tag);
                mesh.nodes.emplace_back(coords[3 * q], coords[3 * q + 1], coords[3 * q + 2]);
              }
              el[i] = it->second;
            }
            mesh.elements.push_back(el);
            part.push_back(static_cast<std::int32_t>(p));
          }
        }
      }
    });
  }
  SphereOnBlockModel m;
  m.straightened_elements = straighten_invalid_tet10_elements(mesh);
  m.num_nodes = static_cast<std::int64_t>(mesh.nodes.size());
  // Which body each node belongs to (the bodies share none).
  std::vector<std::int32_t> body(mesh.nodes.size(), -1);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (std::size_t i = 0; i < 10; ++i) body[static_cast<std::size_t>(mesh.elements[e][i])] = part[e];
  const std::int32_t mat = m.model.add_solid_material(o.material);
  std::vector<fem::NodeId> ids;
  for (const fem::Vec3& p : mesh.nodes) ids.push_back(m.model.add_node(p, 3));
  std::array<fem::NodeId, 10> ns{};
  for (const auto& el : mesh.elements) {
    for (std::size_t i = 0; i < 10; ++i) ns[i] = ids[static_cast<std::size_t>(el[i])];
    m.model.add_solid(fem::SolidType::Tet10, mat, ns);
  }
  const double tol = 1e-9 * r;
  m.reference = m.model.add_node(fem::Vec3(0, 0, r), 6);
  m.model.add_support(m.reference, static_cast<fem::DofMask>(fem::kAllDofs & ~fem::DofMask{0b100}));
  std::vector<fem::NodeId> top, slave_nodes, master_nodes;
  const double zone = 2.0 * o.refine_radius_m;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const fem::Vec3& p = mesh.nodes[i];
    const bool sphere = body[i] == 0;
    if (sphere && std::abs(p.z() - r) < tol) {
      top.push_back(ids[i]);
      continue;
    }
    fem::DofMask mask = 0;
    if (std::abs(p.x()) < tol) mask |= 0b001;
    if (std::abs(p.y()) < tol) mask |= 0b010;
    if (!sphere && std::abs(p.z() + hb) < tol) mask = fem::kTranslations;
    if (mask != 0) m.model.add_support(ids[i], mask);
    if (p.norm() < zone) {
      if (sphere && std::abs((p - fem::Vec3(0, 0, r)).norm() - r) < 1e-7 * r) slave_nodes.push_back(ids[i]);
      if (!sphere && std::abs(p.z()) < tol) master_nodes.push_back(ids[i]);
    }
  }
  m.model.add_rigid_coupling(m.reference, top);
  m.slave_faces = fem::boundary_faces(m.model, slave_nodes);
  m.master_faces = fem::boundary_faces(m.model, master_nodes);
  return m;
}

}  // namespace pkm::mesh
