#include "mesh/joint_models.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "fem/error.hpp"
#include "mesh/gmsh_session.hpp"

namespace pkm::mesh {
namespace {

constexpr int kGmshTet10 = 11;

gmsh::vectorpair boundary_surfaces(const gmsh::vectorpair& volumes) {
  gmsh::vectorpair out;
  gmsh::model::getBoundary(volumes, out, false, false, false);
  return out;
}

std::vector<int> tags_of(const gmsh::vectorpair& v) {
  std::vector<int> t;
  for (const auto& [d, tag] : v) t.push_back(std::abs(tag));
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

std::vector<int> surfaces_in_box(double x0, double y0, double z0, double x1, double y1, double z1) {
  gmsh::vectorpair out;
  gmsh::model::getEntitiesInBoundingBox(x0, y0, z0, x1, y1, z1, out, 2);
  return tags_of(out);
}

// The parts (each a list of volumes after the fragment) and the surfaces that make the node
// sets; meshes, reads the tet10 mesh and fills the JointMesh.
struct PartSpec {
  std::string name;
  fem::IsotropicMaterial material;
  gmsh::vectorpair volumes;
};

void set_interface_refinement(const std::vector<int>& interface_surfaces, const JointMeshOptions& m) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", m.element_size_m);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * m.interface_element_size_m);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  const int dist = gmsh::model::mesh::field::add("Distance");
  std::vector<double> faces(interface_surfaces.begin(), interface_surfaces.end());
  gmsh::model::mesh::field::setNumbers(dist, "FacesList", faces);
  gmsh::model::mesh::field::setNumber(dist, "NNodesByEdge", 60);
  const int thr = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(thr, "IField", dist);
  gmsh::model::mesh::field::setNumber(thr, "LcMin", m.interface_element_size_m);
  gmsh::model::mesh::field::setNumber(thr, "LcMax", m.element_size_m);
  gmsh::model::mesh::field::setNumber(thr, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(thr, "DistMax", std::max(m.interface_refinement_distance_m, 1e-9));
  gmsh::model::mesh::field::setAsBackgroundMesh(thr);
}

JointMesh mesh_parts(const std::vector<PartSpec>& parts, const std::vector<int>& interface_surfaces,
                     const std::vector<int>& mounting_surfaces, const std::vector<int>& loaded_surfaces,
                     const JointMeshOptions& m, const char* what) {
  if (interface_surfaces.empty() || mounting_surfaces.empty() || loaded_surfaces.empty()) {
    throw GmshError(fmt::format("{}: geometry has {} interface, {} mounting and {} loaded surfaces (need >= 1 each)",
                                what, interface_surfaces.size(), mounting_surfaces.size(), loaded_surfaces.size()));
  }
  JointMesh j;
  j.mesh.type = fem::SolidType::Tet10;
  for (const PartSpec& p : parts) {
    j.part_names.push_back(p.name);
    j.part_materials.push_back(p.material);
    double v = 0.0;
    for (const auto& [d, t] : p.volumes) {
      double mass = 0.0;
      gmsh::model::occ::getMass(d, t, mass);
      v += mass;
    }
    j.part_volumes_m3.push_back(v);
  }
  set_interface_refinement(interface_surfaces, m);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 1);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.SecondOrderLinear", 0);  // curved: also where refine() places its new nodes
  for (int i = 0; i < m.uniform_splits; ++i) gmsh::model::mesh::refine();
  gmsh::model::mesh::setOrder(2);

  const std::vector<int> perm = gmsh_to_pkm_order(kGmshTet10);
  std::vector<std::size_t> ntags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(ntags, coords, params, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> pos;
  pos.reserve(ntags.size());
  for (std::size_t i = 0; i < ntags.size(); ++i) pos[ntags[i]] = i;
  std::unordered_map<std::size_t, std::int32_t> index;
  index.reserve(ntags.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (const auto& [d, vol] : parts[p].volumes) {
      std::vector<std::size_t> etags, enodes;
      gmsh::model::mesh::getElementsByType(kGmshTet10, etags, enodes, vol);
      for (std::size_t e = 0; e < etags.size(); ++e) {
        std::array<std::int32_t, 20> el{};
        el.fill(-1);
        for (std::size_t i = 0; i < 10; ++i) {
          const std::size_t tag = enodes[e * 10 + static_cast<std::size_t>(perm[i])];
          auto [it, fresh] = index.try_emplace(tag, static_cast<std::int32_t>(j.mesh.nodes.size()));
          if (fresh) {
            const std::size_t q = pos.at(tag);
            j.mesh.nodes.emplace_back(coords[3 * q], coords[3 * q + 1], coords[3 * q + 2]);
          }
          el[i] = it->second;
        }
        j.mesh.elements.push_back(el);
        j.element_part.push_back(static_cast<std::int32_t>(p));
      }
    }
  }
  if (j.mesh.elements.empty()) throw GmshError(fmt::format("{}: Gmsh produced no tet10 elements", what));
  auto node_set = [&](const std::vector<int>& surfaces) {
    std::set<std::int32_t> s;
    for (int t : surfaces) {
      std::vector<std::size_t> st;
      std::vector<double> sc, sp;
      gmsh::model::mesh::getNodes(st, sc, sp, 2, t, true, false);
      for (std::size_t tag : st) {
        auto it = index.find(tag);
        if (it != index.end()) s.insert(it->second);
      }
    }
    return std::vector<std::int32_t>(s.begin(), s.end());
  };
  j.interface_nodes = node_set(interface_surfaces);
  j.mounting_nodes = node_set(mounting_surfaces);
  j.loaded_nodes = node_set(loaded_surfaces);
  j.straightened_elements = straighten_invalid_tet10_elements(j.mesh);
  return j;
}

}  // namespace

JointMesh mesh_spherical_joint(const SphericalJointOptions& o) {
  validate(o);
  GmshSession session(o.mesh.verbose);
  const double rb = 0.5 * o.ball_diameter_m, rn = 0.5 * o.neck_diameter_m, rh = 0.5 * o.housing_diameter_m;
  JointMesh j = gmsh_call("meshing the spherical joint", [&] {
    namespace occ = gmsh::model::occ;
    gmsh::model::add("spherical_joint");
    const int ball = occ::addSphere(0, 0, 0, rb);
    const int neck = occ::addCylinder(0, 0, 0, 0, 0, o.stud_length_m, rn);
    gmsh::vectorpair stud;
    std::vector<gmsh::vectorpair> map;
    occ::fuse({{3, ball}}, {{3, neck}}, stud, map);
    const int body = occ::addCylinder(0, 0, -o.housing_depth_m, 0, 0, o.housing_depth_m + o.housing_top_m, rh);
    const int cavity = occ::addSphere(0, 0, 0, rb);
    gmsh::vectorpair housing;
    occ::cut({{3, body}}, {{3, cavity}}, housing, map);
    const double t = o.housing_tilt_rad;
    if (t != 0.0) occ::rotate(housing, 0, 0, 0, 1, 0, 0, t);
    gmsh::vectorpair all;
    occ::fragment(stud, housing, all, map);
    occ::synchronize();
    const gmsh::vectorpair stud_v = map[0];
    gmsh::vectorpair housing_v;
    for (std::size_t i = stud.size(); i < map.size(); ++i)
      housing_v.insert(housing_v.end(), map[i].begin(), map[i].end());
    const std::vector<int> sa = tags_of(boundary_surfaces(stud_v)), sb = tags_of(boundary_surfaces(housing_v));
    std::vector<int> shared;
    std::set_intersection(sa.begin(), sa.end(), sb.begin(), sb.end(), std::back_inserter(shared));
    const double e = 1e-6;
    // The housing's bottom disc (radius r_h at z = -housing_depth) turned about x by t: the box
    // around the turned disc holds it and no other surface.
    const double c = std::cos(t), sn = std::sin(t), d = o.housing_depth_m;
    const double y_mid = d * sn, z_mid = -d * c, y_half = rh * std::abs(c), z_half = rh * std::abs(sn);
    const std::vector<int> mount = surfaces_in_box(-rh - e, y_mid - y_half - e, z_mid - z_half - e, rh + e,
                                                   y_mid + y_half + e, z_mid + z_half + e);
    if (mount.size() != 1) {
      throw GmshError(
          fmt::format("mesh_spherical_joint: {} surfaces found as the housing's mounting face, not 1", mount.size()));
    }
    const std::vector<int> loaded =
        surfaces_in_box(-rn - e, -rn - e, o.stud_length_m - e, rn + e, rn + e, o.stud_length_m + e);
    return mesh_parts({{"stud", o.stud_material, stud_v}, {"housing", o.housing_material, housing_v}}, shared, mount,
                      loaded, o.mesh, "mesh_spherical_joint");
  });
  j.directions = {fem::Vec3::UnitX(), fem::Vec3::UnitZ()};
  j.direction_ids = directions_of(JointType::spherical);
  return j;
}

JointMesh mesh_revolute_joint(const RevoluteJointOptions& o) {
  validate(o);
  GmshSession session(o.mesh.verbose);
  const double rp = 0.5 * o.pin_diameter_m, re = 0.5 * o.eye_outer_diameter_m, rl = 0.5 * o.lug_outer_diameter_m;
  const double te = o.eye_thickness_m, tl = o.lug_thickness_m, g = o.axial_gap_m;
  const double half_pin = 0.5 * te + g + tl;
  JointMesh j = gmsh_call("meshing the revolute joint", [&] {
    namespace occ = gmsh::model::occ;
    gmsh::model::add("revolute_joint");
    std::vector<gmsh::vectorpair> map;
    // Cylinder about y over [y0, y0 + t], radius r.
    auto ring = [&](double y0, double t, double r_out, double z0, double z1) {
      const int c = occ::addCylinder(0, y0, 0, 0, t, 0, r_out);
      const int b = occ::addBox(-r_out, y0, z0, 2 * r_out, t, z1 - z0);
      gmsh::vectorpair solid;
      occ::fuse({{3, c}}, {{3, b}}, solid, map);
      const int bore = occ::addCylinder(0, y0 - 1e-3, 0, 0, t + 2e-3, 0, rp);
      gmsh::vectorpair out;
      occ::cut(solid, {{3, bore}}, out, map);
      return out;
    };
    const int pin = occ::addCylinder(0, -half_pin, 0, 0, 2 * half_pin, 0, rp);
    const gmsh::vectorpair eye = ring(-0.5 * te, te, re, 0.0, o.arm_length_m);
    const gmsh::vectorpair lug_n = ring(-half_pin, tl, rl, -o.lug_height_m, 0.0);
    const gmsh::vectorpair lug_p = ring(0.5 * te + g, tl, rl, -o.lug_height_m, 0.0);
    const double phi = o.clevis_angle_rad;
    if (phi != 0.0) {
      occ::rotate(lug_n, 0, 0, 0, 0, 1, 0, phi);
      occ::rotate(lug_p, 0, 0, 0, 0, 1, 0, phi);
    }
    gmsh::vectorpair tools = eye;
    tools.insert(tools.end(), lug_n.begin(), lug_n.end());
    tools.insert(tools.end(), lug_p.begin(), lug_p.end());
    gmsh::vectorpair all;
    occ::fragment({{3, pin}}, tools, all, map);
    occ::synchronize();
    // map: [pin, eye..., lug_n..., lug_p...]
    auto collect = [&](std::size_t first, std::size_t count) {
      gmsh::vectorpair v;
      for (std::size_t i = first; i < first + count; ++i) v.insert(v.end(), map[i].begin(), map[i].end());
      return v;
    };
    const gmsh::vectorpair pin_v = map[0];
    const gmsh::vectorpair eye_v = collect(1, eye.size());
    const gmsh::vectorpair lug_n_v = collect(1 + eye.size(), lug_n.size());
    const gmsh::vectorpair lug_p_v = collect(1 + eye.size() + lug_n.size(), lug_p.size());
    const std::vector<int> sp = tags_of(boundary_surfaces(pin_v));
    gmsh::vectorpair others = eye_v;
    others.insert(others.end(), lug_n_v.begin(), lug_n_v.end());
    others.insert(others.end(), lug_p_v.begin(), lug_p_v.end());
    const std::vector<int> so = tags_of(boundary_surfaces(others));
    std::vector<int> shared;
    std::set_intersection(sp.begin(), sp.end(), so.begin(), so.end(), std::back_inserter(shared));
    const double e = 1e-6;
    // The lugs' bottom faces (x in [-r_l, r_l] at z = -lug_height) turned about y by phi: the
    // box around the turned rectangle holds them and no other surface.
    const double c = std::cos(phi), s = std::sin(phi), h = o.lug_height_m;
    const double x_mid = -h * s, z_mid = -h * c, x_half = rl * std::abs(c), z_half = rl * std::abs(s);
    const std::vector<int> mount = surfaces_in_box(x_mid - x_half - e, -half_pin - e, z_mid - z_half - e,
                                                   x_mid + x_half + e, half_pin + e, z_mid + z_half + e);
    const std::vector<int> loaded =
        surfaces_in_box(-re - e, -0.5 * te - e, o.arm_length_m - e, re + e, 0.5 * te + e, o.arm_length_m + e);
    if (mount.size() != 2) {
      throw GmshError(
          fmt::format("mesh_revolute_joint: found {} mounting faces with the clevis at {} rad, expected "
                      "the two lugs' bottom faces",
                      mount.size(), phi));
    }
    return mesh_parts({{"pin", o.pin_material, pin_v},
                       {"eye", o.eye_material, eye_v},
                       {"lug_neg_y", o.clevis_material, lug_n_v},
                       {"lug_pos_y", o.clevis_material, lug_p_v}},
                      shared, mount, loaded, o.mesh, "mesh_revolute_joint");
  });
  j.directions = {fem::Vec3::UnitZ(), fem::Vec3::UnitX(), fem::Vec3::UnitY()};
  j.direction_ids = directions_of(JointType::revolute);
  return j;
}

std::vector<fem::NodeId> add_bonded_joint_solids(fem::Model& model, const JointMesh& joint) {
  std::vector<std::int32_t> material;
  for (const auto& m : joint.part_materials) material.push_back(model.add_solid_material(m));
  std::vector<fem::NodeId> nodes;
  nodes.reserve(joint.mesh.nodes.size());
  for (const fem::Vec3& p : joint.mesh.nodes) nodes.push_back(model.add_node(p, 3));
  std::array<fem::NodeId, 10> ns{};
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e) {
    for (std::size_t i = 0; i < 10; ++i) ns[i] = nodes[static_cast<std::size_t>(joint.mesh.elements[e][i])];
    model.add_solid(fem::SolidType::Tet10, material[static_cast<std::size_t>(joint.element_part[e])], ns);
  }
  return nodes;
}

JointModel make_bonded_joint_model(const JointMesh& joint) {
  JointModel jm;
  jm.mesh_nodes = add_bonded_joint_solids(jm.model, joint);
  for (std::int32_t n : joint.mounting_nodes)
    jm.model.add_support(jm.mesh_nodes[static_cast<std::size_t>(n)], fem::kTranslations);
  jm.reference = jm.model.add_node(joint.centre, 6);
  std::vector<fem::NodeId> loaded;
  loaded.reserve(joint.loaded_nodes.size());
  for (std::int32_t n : joint.loaded_nodes) loaded.push_back(jm.mesh_nodes[static_cast<std::size_t>(n)]);
  jm.model.add_rigid_coupling(jm.reference, loaded);
  return jm;
}

}  // namespace pkm::mesh
