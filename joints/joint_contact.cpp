#include "joints/joint_contact.hpp"
#include "fem/element_results.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include "core/stopwatch.hpp"

namespace pkm::joints {

namespace {

bool is_spherical(const mesh::JointMesh& j) {
  return j.part_names.size() == 2 && j.part_names[0] == "stud" && j.part_names[1] == "housing";
}
bool is_revolute(const mesh::JointMesh& j) {
  return j.part_names.size() == 4 && j.part_names[0] == "pin" && j.part_names[1] == "eye";
}

using core::seconds_since;

}  // namespace

JointContactLayout joint_contact_layout(const mesh::JointMesh& joint, const fem::Vec3& direction) {
  JointContactLayout l;
  if (is_spherical(joint)) {
    l.interface = JointContactInterface::ball_in_socket;
    l.held_reference = fem::kRotations;
    l.free_modes =
        "frictionless ball in its socket: free to spin about the joint centre; the reference node's rotations are "
        "held (the normal contact forces pass through the centre; under a radial load the held rotations carry the "
        "neck's bending moment: the loaded face is guided, unlike the moment-free bonded extraction)";
    return l;
  }
  if (is_revolute(joint)) {
    const fem::Vec3 d = direction.normalized();
    if (std::abs(d.y()) < 1e-9) {
      l.interface = JointContactInterface::pin_in_eye_bore;
      l.loaded_part_is_slave = false;  // the eye (loaded) carries the bore, the master
      l.held_reference = static_cast<fem::DofMask>(fem::kRotations | 0b010);
      l.free_modes =
          "radial: pin press-fitted (bonded) in the clevis lugs, frictionless in the eye bore: the eye spins about the "
          "pin axis and slides along it; the reference node's rotations and its translation along the pin axis (uy) "
          "are held";
      return l;
    }
    if (std::abs(std::abs(d.y()) - 1.0) < 1e-9) {
      l.interface = JointContactInterface::eye_on_lug_face;
      l.held_reference = static_cast<fem::DofMask>(fem::kRotations | 0b101);
      l.free_modes =
          "axial: the frictionless eye slides along the pin across the axial play onto the facing lug's inner face "
          "(frictionless thrust-face contact); the unloaded pin / eye-bore interface is left out, the eye guided "
          "radially instead: the reference node's rotations and its translations across the pin (ux, uz) are held";
      return l;
    }
    throw std::invalid_argument(fmt::format(
        "R joint contact: direction ({}, {}, {}) is neither radial (normal to the pin axis y) nor axial (along y): "
        "load one of them at a time",
        d.x(), d.y(), d.z()));
  }
  throw std::invalid_argument(fmt::format("joint contact: expected the parts stud, housing or pin, eye, lugs; got {}",
                                          fmt::join(joint.part_names, ", ")));
}

namespace {
// The softest part's Young's modulus: the scale of the penalty and of the stabilising spring.
double smallest_youngs_modulus(const mesh::JointMesh& joint) {
  double e_min = joint.part_materials[0].youngs_modulus_pa;
  for (const auto& mat : joint.part_materials) e_min = std::min(e_min, mat.youngs_modulus_pa);
  return e_min;
}
}  // namespace

core::Matrix6 stabilising_spring(const mesh::JointMesh& joint) {
  const double e_min = smallest_youngs_modulus(joint);
  core::Matrix6 k = core::Matrix6::Zero();
  k.topLeftCorner<3, 3>() = fem::Mat3::Identity() * (kStabilisingSpringFactor * e_min * 1e-3);
  return k;
}

namespace {

// The R joint's thrust faces: the eye's (part 1) two side faces y = y_min, y_max of its
// nodes, slave; the lugs' inner faces (part 2 at its largest y, part 3 at its smallest),
// master; with `positive_side_only` the +y pair alone (the eye's y_max face, part 3's), and the
// separation is that pair's play. Planar faces: their tet10 nodes lie on the plane to rounding.
// `copy`: the eye's own copies of the nodes it shared with the pin.
void set_thrust_faces(const mesh::JointMesh& joint, const std::unordered_map<std::int32_t, fem::NodeId>& copy,
                      bool positive_side_only, JointContactModel& c, std::vector<fem::SurfaceFace>& slave_faces,
                      std::vector<fem::SurfaceFace>& master_faces) {
  constexpr int kEye = 1, kLugNeg = 2, kLugPos = 3;
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> y_min{inf, inf, inf, inf}, y_max{-inf, -inf, -inf, -inf};
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e) {
    const auto part = static_cast<std::size_t>(joint.element_part[e]);
    for (std::size_t i = 0; i < 10; ++i) {
      const double y = joint.mesh.nodes[static_cast<std::size_t>(joint.mesh.elements[e][i])].y();
      y_min[part] = std::min(y_min[part], y);
      y_max[part] = std::max(y_max[part], y);
    }
  }
  const double tol = 1e-9;
  std::unordered_set<fem::NodeId> eye_sides, lug_faces;
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e) {
    const int part = joint.element_part[e];
    for (std::size_t i = 0; i < 10; ++i) {
      const std::int32_t n = joint.mesh.elements[e][i];
      const double y = joint.mesh.nodes[static_cast<std::size_t>(n)].y();
      const bool eye_neg = !positive_side_only && std::abs(y - y_min[kEye]) < tol;
      const bool lug_neg = !positive_side_only && part == kLugNeg && std::abs(y - y_max[kLugNeg]) < tol;
      if (part == kEye && (eye_neg || std::abs(y - y_max[kEye]) < tol)) {
        const auto it = copy.find(n);
        eye_sides.insert(it != copy.end() ? it->second : c.joint.mesh_nodes[static_cast<std::size_t>(n)]);
      } else if (lug_neg || (part == kLugPos && std::abs(y - y_min[kLugPos]) < tol)) {
        lug_faces.insert(c.joint.mesh_nodes[static_cast<std::size_t>(n)]);
      }
    }
  }
  const std::vector<fem::NodeId> slave(eye_sides.begin(), eye_sides.end()), master(lug_faces.begin(), lug_faces.end());
  slave_faces = fem::boundary_faces(c.joint.model, slave);
  master_faces = fem::boundary_faces(c.joint.model, master);
  c.initial_separation_m = positive_side_only ? y_min[kLugPos] - y_max[kEye]
                                              : std::min(y_min[kLugPos] - y_max[kEye], y_min[kEye] - y_max[kLugNeg]);
  if (!(c.initial_separation_m > 0.0) || slave_faces.empty() || master_faces.empty()) {
    throw std::invalid_argument(fmt::format(
        "R joint thrust faces: {} eye side faces, {} lug faces, axial play {} m (need faces and a play > 0)",
        slave_faces.size(), master_faces.size(), c.initial_separation_m));
  }
}

JointContactModel build_contact_model(const mesh::JointMesh& joint, const JointContactLayout& layout);

}  // namespace

JointContactModel make_joint_contact_model(const mesh::JointMesh& joint, const fem::Vec3& direction,
                                           const fem::DofMask* held_reference) {
  JointContactLayout layout = joint_contact_layout(joint, direction);
  if (held_reference != nullptr) layout.held_reference = *held_reference;
  return build_contact_model(joint, layout);
}

JointContactLayout revolute_bore_and_thrust_layout() {
  JointContactLayout l;
  l.interface = JointContactInterface::pin_in_bore_and_eye_on_lug_face;
  l.loaded_part_is_slave = false;  // the start is fem's (the touching nodes), not first_active_set's
  l.held_reference = static_cast<fem::DofMask>(0b010000);  // ry
  l.free_modes =
      "pin press-fitted (bonded) in the clevis lugs, frictionless in the eye bore, and the eye's side face on the "
      "+y lug face across the axial play (frictionless thrust face), in one model: the eye spins about the pin "
      "axis, the reference node's rotation ry is held";
  return l;
}

JointContactModel make_revolute_bore_and_thrust_model(const mesh::JointMesh& joint) {
  if (!is_revolute(joint))
    throw std::invalid_argument(fmt::format("R joint bore and thrust model: expected the parts pin, eye, lugs; got {}",
                                            fmt::join(joint.part_names, ", ")));
  return build_contact_model(joint, revolute_bore_and_thrust_layout());
}

namespace {

JointContactModel build_contact_model(const mesh::JointMesh& joint, const JointContactLayout& layout) {
  JointContactModel c;
  c.layout = layout;
  const auto master = c.layout.separated_part;
  fem::Model& m = c.joint.model;
  std::vector<std::int32_t> material;
  for (const auto& mat : joint.part_materials) material.push_back(m.add_solid_material(mat));
  c.joint.mesh_nodes.reserve(joint.mesh.nodes.size());
  for (const fem::Vec3& p : joint.mesh.nodes) c.joint.mesh_nodes.push_back(m.add_node(p, 3));
  // The interface nodes that the master part's elements use get a master-side copy (for the
  // S joint all of them; for the R joint those of the eye bore, not those of the lug bores).
  std::unordered_set<std::int32_t> in_master;
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e)
    if (joint.element_part[e] == master) in_master.insert(joint.mesh.elements[e].begin(), joint.mesh.elements[e].end());
  std::unordered_map<std::int32_t, fem::NodeId> copy;
  for (std::int32_t n : joint.interface_nodes) {
    if (in_master.count(n) == 0) continue;
    const fem::NodeId d = m.add_node(joint.mesh.nodes[static_cast<std::size_t>(n)], 3);
    copy.emplace(n, d);
    c.duplicated_mesh_nodes.push_back(n);
    c.duplicate_of_interface.push_back(d);
  }
  std::array<fem::NodeId, 10> ns{};
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e) {
    const bool on_master = joint.element_part[e] == master;
    for (std::size_t i = 0; i < 10; ++i) {
      const std::int32_t n = joint.mesh.elements[e][i];
      const auto it = on_master ? copy.find(n) : copy.end();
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
  m.add_support(c.joint.reference, c.layout.held_reference);
  // A weak spring to ground on the reference node's translations, k = 1e-6 E_min x 1 mm
  // (210 N/m for steel, ~1e-6 of the joints' stiffnesses, in parallel with them): the loaded
  // part is held by the contact alone, and inside a clearance it has no stiffness; the spring
  // keeps the contact solver's Newton matrix non-singular there, so it moves the part across
  // the clearance onto the contact. joint_contact_curves subtracts its share from the curve
  // and refuses a solution in which the spring, not the contact, carries the load.
  m.add_spring(c.joint.reference, fem::SpringElement::kGround, stabilising_spring(joint));
  if (c.layout.interface != JointContactInterface::eye_on_lug_face) {
    // Slave: part 0's faces on the duplicated interface (their nodes are the originals);
    // master: the separated part's faces on the copies.
    std::vector<fem::NodeId> originals;
    for (std::int32_t n : c.duplicated_mesh_nodes) originals.push_back(c.joint.mesh_nodes[static_cast<std::size_t>(n)]);
    c.slave_faces = fem::boundary_faces(m, originals);
    c.master_faces = fem::boundary_faces(m, c.duplicate_of_interface);
    if (c.layout.interface == JointContactInterface::pin_in_bore_and_eye_on_lug_face)
      set_thrust_faces(joint, copy, true, c, c.thrust_slave_faces, c.thrust_master_faces);
  } else {
    set_thrust_faces(joint, copy, false, c, c.slave_faces, c.master_faces);
  }
  return c;
}

}  // namespace

namespace {
// The shortest corner-to-corner edge of the faces.
double shortest_edge(const fem::Model& model, const std::vector<fem::SurfaceFace>& faces) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& f : faces) {
    for (std::size_t a = 0; a < 3; ++a)
      h = std::min(h, (model.node(f[a]).position - model.node(f[(a + 1) % 3]).position).norm());
  }
  return h;
}

// The pairing of one interface whose slave faces' shortest edge is h. The radial clearance c
// opens the ball/socket and pin/bore gaps, radius max(2 h, 10 c). The thrust face's gap is the
// geometric axial play g (no clearance): its pairing reaches across the play, radius 2 h + g,
// and only nodes whose normal projection lands on the lug face (to 5 % of an edge: the faceted
// edge of a round lug) pair.
struct InterfacePairing {
  double clearance_m = 0.0, search_distance_m = 0.0;
  double max_tangential_offset_m = std::numeric_limits<double>::infinity();
};
InterfacePairing interface_pairing(double h, double clearance_m, double play_m, bool thrust) {
  if (thrust) return {0.0, 2.0 * h + play_m, 0.05 * h};
  return {clearance_m, std::max(2.0 * h, 10.0 * clearance_m)};
}
}  // namespace

fem::ContactOptions joint_contact_options(const mesh::JointMesh& joint, const JointContactModel& c,
                                          const JointContactOptions& o) {
  if (!(o.penalty_n_per_m3 >= 0.0) || !std::isfinite(o.penalty_n_per_m3))
    throw std::invalid_argument(
        fmt::format("joint contact: penalty_n_per_m3 must be 0 (the penalty factor's) or > 0 and finite, got {}",
                    o.penalty_n_per_m3));
  const double e_min = smallest_youngs_modulus(joint);
  // The interface size: the shortest corner-to-corner edge of the slave faces (the mesh's
  // interface_element_size is not stored with the mesh).
  const double h = shortest_edge(c.joint.model, c.slave_faces);
  fem::ContactOptions co;
  co.penalty_n_per_m3 = o.penalty_n_per_m3 > 0.0 ? o.penalty_n_per_m3 : o.penalty_factor * e_min / h;
  const InterfacePairing p = interface_pairing(h, o.clearance_m, c.initial_separation_m,
                                               c.layout.interface == JointContactInterface::eye_on_lug_face);
  co.clearance_m = p.clearance_m;
  co.search_distance_m = p.search_distance_m;
  co.max_tangential_offset_m = p.max_tangential_offset_m;
  co.penetration_tolerance_m = o.penetration_tolerance_m;
  co.max_iterations = o.max_iterations;
  return co;
}

std::unique_ptr<fem::ContactProblem> make_joint_contact_problem(const mesh::JointMesh& joint,
                                                                const JointContactModel& c,
                                                                const JointContactOptions& o) {
  const fem::ContactOptions co = joint_contact_options(joint, c, o);
  if (c.layout.interface != JointContactInterface::pin_in_bore_and_eye_on_lug_face)
    return std::make_unique<fem::ContactProblem>(c.joint.model, c.slave_faces, c.master_faces, co);
  // Each interface paired as its own model pairs it: the bore with the clearance, the thrust
  // face across the play with the edge filter; one penalty, from the shorter of their edges.
  // The bore's normals are taken normal to the pin axis (the cylinder's own): on the faceted
  // bore the frictionless eye would otherwise resist sliding along the pin. The play is taken
  // as taken up (the thrust gaps closed by it): small sliding cannot carry the eye across it
  // while the bore holds it, so the thrust face starts touching.
  const double h_bore = shortest_edge(c.joint.model, c.slave_faces);
  const double h_thrust = shortest_edge(c.joint.model, c.thrust_slave_faces);
  fem::ContactOptions shared = co;
  shared.penalty_n_per_m3 = o.penalty_n_per_m3 > 0.0
                                ? o.penalty_n_per_m3
                                : o.penalty_factor * smallest_youngs_modulus(joint) / std::min(h_bore, h_thrust);
  const InterfacePairing bore = interface_pairing(h_bore, o.clearance_m, 0.0, false);
  const InterfacePairing thrust = interface_pairing(h_thrust, o.clearance_m, c.initial_separation_m, true);
  const std::array<fem::ContactInterface, 2> interfaces{
      fem::ContactInterface{c.slave_faces, c.master_faces, bore.clearance_m, bore.search_distance_m,
                            bore.max_tangential_offset_m, fem::Vec3::UnitY()},
      fem::ContactInterface{c.thrust_slave_faces, c.thrust_master_faces, -c.initial_separation_m,
                            thrust.search_distance_m, thrust.max_tangential_offset_m}};
  return std::make_unique<fem::ContactProblem>(c.joint.model, interfaces, shared);
}

namespace {

void check_loads(const std::vector<double>& loads_n) {
  if (loads_n.empty() || !(loads_n.front() > 0.0) || !std::is_sorted(loads_n.begin(), loads_n.end()) ||
      std::adjacent_find(loads_n.begin(), loads_n.end()) != loads_n.end()) {
    throw std::invalid_argument(
        fmt::format("joint contact: loads must be positive and increasing; got [{}] N", fmt::join(loads_n, ", ")));
  }
}

}  // namespace

JointContactFields contact_solution_fields(const JointContactModel& c, const fem::DofMap& dofs,
                                           const fem::ContactSolution& s, double load, const fem::Vec3& d,
                                           const mesh::JointMesh& joint) {
  JointContactFields f;
  f.load_n = load;
  f.direction = d;
  const fem::Model& m = c.joint.model;
  const auto np = static_cast<Eigen::Index>(joint.mesh.nodes.size() + c.duplicate_of_interface.size());
  for (Eigen::Index i = 0; i < np; ++i) f.points.push_back(m.node(static_cast<fem::NodeId>(i)).position);
  for (std::size_t e = 0; e < m.solids().size(); ++e) {
    std::array<std::int32_t, 10> cell{};
    for (std::size_t k = 0; k < 10; ++k) cell[k] = m.solids()[e].nodes[k];
    f.cells.push_back(cell);
    f.cell_part.push_back(joint.element_part[e]);
  }
  f.displacement_m.resize(3, np);
  for (Eigen::Index i = 0; i < np; ++i)
    for (int k = 0; k < 3; ++k) f.displacement_m(k, i) = s.displacement(dofs.dof(static_cast<fem::NodeId>(i), k));
  f.von_mises_pa = fem::nodal_von_mises(m, dofs, s.displacement, np);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.contact_pressure_pa = Eigen::VectorXd::Constant(np, nan);
  f.gap_m = Eigen::VectorXd::Constant(np, nan);
  f.active.assign(static_cast<std::size_t>(np), 0);
  f.paired.assign(static_cast<std::size_t>(np), 0);
  for (const auto& n : s.nodes) {
    f.contact_pressure_pa(n.node) = n.pressure_pa;
    f.gap_m(n.node) = n.gap_m;
    f.active[static_cast<std::size_t>(n.node)] = n.active ? 1 : 0;
    f.paired[static_cast<std::size_t>(n.node)] = 1;
  }
  return f;
}

namespace {
// Each paired node takes the status of the nearest point of `from` (brute force: a few
// thousand points on each side, a fraction of a second next to one factorization).
std::vector<char> status_from(const ContactStatusPoints& from, const fem::Model& model,
                              const std::vector<fem::ContactNode>& paired) {
  std::vector<char> active(paired.size(), 0);
  for (std::size_t i = 0; i < paired.size(); ++i) {
    const fem::Vec3& x = model.node(paired[i].node).position;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < from.points.size(); ++k) {
      const double d = (from.points[k] - x).squaredNorm();
      if (d < best) {
        best = d;
        active[i] = from.active[k];
      }
    }
  }
  return active;
}

// The first load step's active set: the given start (the previous level's first-step
// status, by nearest node); across the R joint's axial play, the face the load pushes the eye
// onto (master normal against the load), not every node at the smallest gap (both sides);
// otherwise the touching nodes the load pushes onto: a rigid motion of the loaded part along
// d changes a paired node's gap by s n.d per unit (s = +1 when the loaded part carries the
// slave surface, -1 when it carries the master: JointContactLayout), so the nodes with
// s n.d < 0 are the ones it closes. Only a start (the iteration decides the set, the same
// minimiser), about half the paired nodes fewer than fem's default start (every touching
// node), whose first Newton point releases about that half anyway.
std::vector<char> first_active_set(const JointContactLayout& layout, const fem::Vec3& d,
                                   const fem::ContactProblem& problem, const fem::Model& model,
                                   const ContactStatusPoints* start) {
  if (start != nullptr && !start->points.empty()) return status_from(*start, model, problem.paired_nodes());
  std::vector<char> active;
  if (layout.interface == JointContactInterface::eye_on_lug_face) {
    for (const auto& n : problem.paired_nodes()) active.push_back(n.normal.dot(d) < -0.5 ? 1 : 0);
    return active;
  }
  const double s = layout.loaded_part_is_slave ? 1.0 : -1.0;
  active = problem.touching();
  const auto& paired = problem.paired_nodes();
  for (std::size_t i = 0; i < paired.size(); ++i)
    if (!(s * paired[i].normal.dot(d) < 0.0)) active[i] = 0;
  return active;
}

// One point of the curve from the solution `s` at load f along d: the deflection d.u of the
// reference, the joint's own force (the stabilising spring k I on the reference translations
// is in parallel with the joint along d, the held reference DOFs normal to d carry no force
// along it, so its share k d.u is subtracted exactly: F_joint = F - k delta), secant and
// tangent (from `previous`, the step before, if any), and the solver's counts. A solution in
// which the spring carries half the load or more means the contact did not carry it (e.g. a
// ball pulled out of an open socket): refused, naming `where`.
ContactLoadStep load_step(const fem::ContactSolution& s, double f, const fem::Vec3& d, const fem::Vec3& u,
                          double k_spring, const ContactLoadStep* previous, const std::string& where,
                          double problem_clearance) {
  ContactLoadStep st;
  st.load_n = f;
  st.paired_nodes = s.nodes.size();
  for (const auto& n : s.nodes) st.active_nodes += n.active ? 1 : 0;
  st.deflection_m = d.dot(u);
  const double spring_force = k_spring * st.deflection_m;
  if (!(spring_force < 0.5 * f)) {
    throw fem::ContactError(fmt::format(
        "{}: solve_contact: the contact cannot carry the load: the weak stabilising spring of the reference node ({:g} "
        "N/m) carries {:.4g} N of it ({} of {} paired nodes in contact, initial gap {} m)",
        where, k_spring, spring_force, st.active_nodes, st.paired_nodes, problem_clearance));
  }
  st.spring_force_n = spring_force;
  st.secant_n_per_m = (f - spring_force) / st.deflection_m;
  st.tangent_n_per_m = previous == nullptr ? st.secant_n_per_m
                                           : (f - spring_force - (previous->load_n - previous->spring_force_n)) /
                                                 (st.deflection_m - previous->deflection_m);
  st.iterations = s.iterations;
  st.factorizations = s.factorizations;
  st.update_rows = s.update_rows;
  st.factor_seconds = s.factor_seconds;
  st.update_seconds = s.update_seconds;
  st.solve_seconds = s.solve_seconds;
  st.normal_force_n = s.normal_force_n;
  st.max_penetration_m = s.max_penetration_m;
  return st;
}
}  // namespace

std::vector<JointContactCurve> joint_contact_curves(const mesh::JointMesh& joint,
                                                    const std::vector<fem::Vec3>& directions,
                                                    const std::vector<std::string>& direction_names,
                                                    const std::vector<double>& loads_n, const JointContactOptions& o,
                                                    int fields_step, std::vector<JointContactFields>* fields,
                                                    const std::vector<ContactStatusPoints>* start,
                                                    const std::function<void(const JointContactCurve&)>& on_curve) {
  check_loads(loads_n);
  if (start != nullptr && start->size() != directions.size())
    throw std::invalid_argument(
        fmt::format("joint_contact_curves: {} start sets for {} directions", start->size(), directions.size()));
  if (directions.size() != direction_names.size())
    throw std::invalid_argument("joint_contact_curves: one name per direction");
  if (fields_step >= static_cast<int>(loads_n.size()))
    throw std::invalid_argument(
        fmt::format("joint_contact_curves: fields step {} of {} loads", fields_step, loads_n.size()));
  if (fields != nullptr) fields->clear();
  // The bonded comparison: one condensation of the bonded model.
  const core::Matrix6 k_bonded = [&] {
    const mesh::JointModel jm = mesh::make_bonded_joint_model(joint);
    fem::StaticAnalysis an(jm.model);
    return core::Matrix6(an.condense(jm.reference).stiffness);
  }();
  std::vector<JointContactCurve> curves;
  std::unique_ptr<JointContactModel> model;
  std::unique_ptr<fem::DofMap> dofs;
  std::unique_ptr<fem::ContactProblem> problem;
  for (std::size_t k = 0; k < directions.size(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const fem::Vec3 d = directions[k].normalized();
    const JointContactLayout layout = joint_contact_layout(joint, d);
    if (!model || model->layout.interface != layout.interface) {
      problem.reset();
      model = std::make_unique<JointContactModel>(make_joint_contact_model(joint, d));
      dofs = std::make_unique<fem::DofMap>(model->joint.model);
      problem = std::make_unique<fem::ContactProblem>(model->joint.model, model->slave_faces, model->master_faces,
                                                      joint_contact_options(joint, *model, o));
    }
    const double problem_clearance =
        layout.interface == JointContactInterface::eye_on_lug_face ? model->initial_separation_m : o.clearance_m;
    JointContactCurve curve;
    curve.direction_name = direction_names[k];
    curve.direction = d;
    curve.bonded_n_per_m = bonded_stiffness_same_bcs(k_bonded, d, layout.held_reference);
    curve.bonded_is_bound = layout.interface != JointContactInterface::eye_on_lug_face;
    curve.dofs = dofs->size();
    curve.free_modes = layout.free_modes;
    std::vector<char> active =
        first_active_set(layout, d, *problem, model->joint.model, start != nullptr ? &(*start)[k] : nullptr);
    for (std::size_t i = 0; i < loads_n.size(); ++i) {
      const double f = loads_n[i];
      core::Vector6 load = core::Vector6::Zero();
      load.head<3>() = f * d;
      const fem::LoadCase lc{"contact", {{model->joint.reference, load}}};
      fem::ContactSolution s;
      try {
        s = problem->solve(lc, active);
      } catch (const fem::ContactError& e) {
        throw fem::ContactError(fmt::format("direction {} ({:g}, {:g}, {:g}), load {:.6g} N (step {} of {}): {}",
                                            curve.direction_name, d.x(), d.y(), d.z(), f, i + 1, loads_n.size(),
                                            e.what()));
      }
      active.clear();
      for (const auto& n : s.nodes) active.push_back(n.active ? 1 : 0);
      if (i == 0) {
        for (const auto& n : s.nodes)
          curve.first_step_status.points.push_back(model->joint.model.node(n.node).position);
        curve.first_step_status.active = active;
      }
      fem::Vec3 u;
      for (int c = 0; c < 3; ++c) u[c] = s.displacement(dofs->dof(model->joint.reference, c));
      const std::string where = fmt::format("direction {} ({:g}, {:g}, {:g}), load {:.6g} N (step {} of {})",
                                            curve.direction_name, d.x(), d.y(), d.z(), f, i + 1, loads_n.size());
      const ContactLoadStep st =
          load_step(s, f, d, u, stabilising_spring(joint)(0, 0), curve.steps.empty() ? nullptr : &curve.steps.back(),
                    where, problem_clearance);
      curve.steps.push_back(st);
      if (fields != nullptr && static_cast<int>(i) == fields_step)
        fields->push_back(contact_solution_fields(*model, *dofs, s, f, d, joint));
    }
    curve.seconds = seconds_since(t0);
    if (on_curve) on_curve(curve);
    curves.push_back(std::move(curve));
  }
  return curves;
}

std::vector<ContactLoadStep> joint_contact_load_deflection(const mesh::JointMesh& joint, const fem::Vec3& direction,
                                                           const std::vector<double>& loads_n,
                                                           const JointContactOptions& options) {
  return joint_contact_curves(joint, {direction}, {"d"}, loads_n, options).front().steps;
}

double bonded_stiffness_same_bcs(const core::Matrix6& k, const fem::Vec3& direction, fem::DofMask held) {
  std::vector<int> free;
  for (int c = 0; c < 3; ++c)
    if ((held & (1u << c)) == 0) free.push_back(c);
  const fem::Vec3 d = direction.normalized();
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd kff(n, n);
  Eigen::VectorXd df(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    df(i) = d(free[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < n; ++j)
      kff(i, j) = k(free[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]);
  }
  for (int c = 0; c < 3; ++c) {
    if ((held & (1u << c)) != 0 && std::abs(d(c)) > 1e-9)
      throw std::invalid_argument(fmt::format("bonded_stiffness_same_bcs: direction along held DOF {}", c));
  }
  return 1.0 / df.dot(kff.ldlt().solve(df));
}

double bonded_stiffness_same_bcs(const mesh::JointMesh& joint, const fem::Vec3& direction) {
  const JointContactLayout layout = joint_contact_layout(joint, direction);
  const mesh::JointModel jm = mesh::make_bonded_joint_model(joint);
  fem::StaticAnalysis an(jm.model);
  return bonded_stiffness_same_bcs(core::Matrix6(an.condense(jm.reference).stiffness), direction,
                                   layout.held_reference);
}

}  // namespace pkm::joints
