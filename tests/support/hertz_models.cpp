#include "tests/support/hertz_models.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "mesh/gmsh_session.hpp"

namespace pkm::mesh::testing {

namespace {

// The tet10 elements of each volume list (part p = index in `parts`) of the current Gmsh
// model, in pkm::fem's node order, with their nodes. Each part gets its own copy of every
// node: where two bodies touch at a point or line (the sphere's pole, the pin's contact
// line), Gmsh meshes the shared geometric vertex with one node, which would weld them there.
void read_tet10_parts(const std::vector<const gmsh::vectorpair*>& parts, SolidMesh& mesh,
                      std::vector<std::int32_t>& part) {
  const std::vector<int> perm = gmsh_to_pkm_order(11);
  std::vector<std::size_t> ntags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(ntags, coords, params, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> pos;
  for (std::size_t i = 0; i < ntags.size(); ++i) pos[ntags[i]] = i;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::unordered_map<std::size_t, std::int32_t> index;  // per part: no node shared between parts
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
}

// Gmsh's mesh of the current model: tets of size h_contact within `radius` of `centre`,
// graded to h over `grading` (a Ball field), second order with curved mid-edge nodes.
void mesh_refined_at(const fem::Vec3& centre, double radius, double grading, double h_contact, double h) {
  const int ball = gmsh::model::mesh::field::add("Ball");
  gmsh::model::mesh::field::setNumber(ball, "Radius", radius);
  gmsh::model::mesh::field::setNumber(ball, "Thickness", grading);
  gmsh::model::mesh::field::setNumber(ball, "VIn", h_contact);
  gmsh::model::mesh::field::setNumber(ball, "VOut", h);
  gmsh::model::mesh::field::setNumber(ball, "XCenter", centre.x());
  gmsh::model::mesh::field::setNumber(ball, "YCenter", centre.y());
  gmsh::model::mesh::field::setNumber(ball, "ZCenter", centre.z());
  gmsh::model::mesh::field::setAsBackgroundMesh(ball);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * h_contact);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 1);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.SecondOrderLinear", 0);
  gmsh::model::mesh::setOrder(2);
}

// The mesh's nodes (3 DOFs) and tet10 elements of one material into `model`; body[n] is the
// part of mesh node n. Returns the model node of each mesh node.
std::vector<fem::NodeId> add_bodies(const SolidMesh& mesh, const std::vector<std::int32_t>& part,
                                    const fem::IsotropicMaterial& material, fem::Model& model,
                                    std::vector<std::int32_t>& body) {
  body.assign(mesh.nodes.size(), -1);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (std::size_t i = 0; i < 10; ++i) body[static_cast<std::size_t>(mesh.elements[e][i])] = part[e];
  const std::int32_t mat = model.add_solid_material(material);
  std::vector<fem::NodeId> ids;
  for (const fem::Vec3& p : mesh.nodes) ids.push_back(model.add_node(p, 3));
  std::array<fem::NodeId, 10> ns{};
  for (const auto& el : mesh.elements) {
    for (std::size_t i = 0; i < 10; ++i) ns[i] = ids[static_cast<std::size_t>(el[i])];
    model.add_solid(fem::SolidType::Tet10, mat, ns);
  }
  return ids;
}

}  // namespace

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
      mesh_refined_at(fem::Vec3::Zero(), o.refine_radius_m, o.grading_distance_m, o.contact_element_size_m,
                      o.element_size_m);
      read_tet10_parts({&sphere, &block}, mesh, part);
    });
  }
  SphereOnBlockModel m;
  m.straightened_elements = straighten_invalid_tet10_elements(mesh);
  m.num_nodes = static_cast<std::int64_t>(mesh.nodes.size());
  // Which body each node belongs to (the bodies share none).
  std::vector<std::int32_t> body;
  const std::vector<fem::NodeId> ids = add_bodies(mesh, part, o.material, m.model, body);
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

void validate(const PinInBoreOptions& o) {
  const double r1 = o.pin_radius_m, r2 = o.bore_radius_m;
  const bool ok = r1 > 0 && r2 > r1 && o.plate_half_width_m > r2 && o.thickness_m > 0 && o.element_size_m > 0 &&
                  o.contact_element_size_m > 0 && o.contact_element_size_m <= o.element_size_m &&
                  o.grading_distance_m > 0 && o.refine_radius_m > 0 && o.refine_radius_m < r1;
  if (!ok) {
    throw GmshError(fmt::format(
        "PinInBoreOptions: need 0 < R1 < R2 < W, sizes > 0, contact size <= element size, refine radius < R1; got "
        "R1={} R2={} W={} t={} h={} h_c={} refine={} grading={} [m]",
        r1, r2, o.plate_half_width_m, o.thickness_m, o.element_size_m, o.contact_element_size_m, o.refine_radius_m,
        o.grading_distance_m));
  }
  try {
    fem::validate(o.material);
  } catch (const std::exception& e) {
    throw GmshError(fmt::format("PinInBoreOptions: material: {}", e.what()));
  }
}

PinInBoreModel make_pin_in_bore(const PinInBoreOptions& o) {
  validate(o);
  const double r1 = o.pin_radius_m, r2 = o.bore_radius_m, w = o.plate_half_width_m, t = o.thickness_m;
  const double yc = -(r2 - r1);  // pin centre
  SolidMesh mesh;
  mesh.type = fem::SolidType::Tet10;
  std::vector<std::int32_t> part;
  {
    GmshSession session(o.verbose);
    gmsh_call("meshing the pin in the bore", [&] {
      namespace occ = gmsh::model::occ;
      gmsh::model::add("pin_in_bore");
      gmsh::vectorpair out;
      std::vector<gmsh::vectorpair> map;
      const int disk = occ::addDisk(0, yc, 0, r1, r1);
      const int half = occ::addRectangle(0, yc - 2 * r1, 0, 2 * r1, 4 * r1);  // not tangent to the disk
      occ::intersect({{2, disk}}, {{2, half}}, out, map);
      const gmsh::vectorpair pin2d = out;
      const int plate = occ::addRectangle(0, -w, 0, w, 2 * w);
      const int hole = occ::addDisk(0, 0, 0, r2, r2);
      occ::cut({{2, plate}}, {{2, hole}}, out, map);
      const gmsh::vectorpair plate2d = out;
      // One layer of tets through the thickness (structured extrusion, not recombined).
      auto volumes = [&](const gmsh::vectorpair& faces) {
        gmsh::vectorpair ext, vols;
        occ::extrude(faces, 0, 0, t, ext, {1}, {}, false);
        for (const auto& e : ext)
          if (e.first == 3) vols.push_back(e);
        return vols;
      };
      const gmsh::vectorpair pin = volumes(pin2d);
      const gmsh::vectorpair bore = volumes(plate2d);
      occ::synchronize();
      mesh_refined_at(fem::Vec3(0, -r2, 0), o.refine_radius_m, o.grading_distance_m, o.contact_element_size_m,
                      o.element_size_m);
      read_tet10_parts({&pin, &bore}, mesh, part);
    });
  }
  PinInBoreModel m;
  m.straightened_elements = straighten_invalid_tet10_elements(mesh);
  std::vector<std::int32_t> body;
  const std::vector<fem::NodeId> ids = add_bodies(mesh, part, o.material, m.model, body);
  const double tol = 1e-9 * r2;
  const double zone = 2.0 * o.refine_radius_m;
  const fem::Vec3 contact(0, -r2, 0);
  std::vector<fem::NodeId> upper, slave_nodes, master_nodes;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const fem::Vec3& p = mesh.nodes[i];
    const bool pin = body[i] == 0;
    fem::DofMask mask = 0b100;  // plane strain
    if (std::abs(p.x()) < tol) mask |= 0b001;
    if (!pin && std::abs(p.y() + w) < tol) mask |= 0b010;
    m.model.add_support(ids[i], mask);
    const double rp = std::hypot(p.x(), p.y() - yc), rb = std::hypot(p.x(), p.y());
    if (pin && std::abs(rp - r1) < 1e-7 * r1 && p.y() > yc) upper.push_back(ids[i]);
    const double d = std::hypot(p.x() - contact.x(), p.y() - contact.y());
    if (d < zone && std::abs(p.x()) < tol && std::abs(p.y() + r2) < tol) {
      (pin ? m.pin_pole_nodes : m.bore_pole_nodes).push_back(ids[i]);
    }
    if (d >= zone) continue;
    if (pin && std::abs(rp - r1) < 1e-7 * r1) slave_nodes.push_back(ids[i]);
    if (!pin && std::abs(rb - r2) < 1e-7 * r2) master_nodes.push_back(ids[i]);
  }
  m.reference = m.model.add_node(fem::Vec3(0, yc, 0.5 * t), 6);
  m.model.add_distributing_coupling(m.reference, upper);
  m.slave_faces = fem::boundary_faces(m.model, slave_nodes);
  m.master_faces = fem::boundary_faces(m.model, master_nodes);
  return m;
}

}  // namespace pkm::mesh::testing
