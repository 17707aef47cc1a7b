#include "fem/model.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "fem/error.hpp"
#include "fem/spring6.hpp"
#include "fem/superelement.hpp"

namespace pkm::fem {

const char* dof_name(int c) {
  static constexpr std::array<const char*, 6> names{"ux", "uy", "uz", "rx", "ry", "rz"};
  return (c >= 0 && c < 6) ? names[c] : "?";
}

int num_nodes(SolidType t) {
  switch (t) {
    case SolidType::Tet4:
      return 4;
    case SolidType::Tet10:
      return 10;
    case SolidType::Hex8:
      return 8;
    case SolidType::Hex20:
      return 20;
  }
  return 0;
}

const char* solid_type_name(SolidType t) {
  switch (t) {
    case SolidType::Tet4:
      return "tet4";
    case SolidType::Tet10:
      return "tet10";
    case SolidType::Hex8:
      return "hex8";
    case SolidType::Hex20:
      return "hex20";
  }
  return "?";
}

DofMask coupled_dofs(JointKind k) {
  switch (k) {
    case JointKind::Spherical:
      return kTranslations;
    case JointKind::Revolute:
      return kTranslations | 0b110000;
    case JointKind::Prismatic:
      return 0b000110 | kRotations;
    case JointKind::Fixed:
      return kAllDofs;
  }
  return 0;
}

void Model::check_node(NodeId id, const char* what) const {
  if (id < 0 || static_cast<std::size_t>(id) >= nodes_.size()) {
    throw InputError(fmt::format("{}: node {} does not exist (model has {} nodes)", what, id, nodes_.size()));
  }
}

const Node& Model::node(NodeId id) const {
  check_node(id, "Model::node");
  return nodes_[static_cast<std::size_t>(id)];
}

NodeId Model::add_node(const Vec3& p, int num_dofs) {
  if (num_dofs != 3 && num_dofs != 6) {
    throw InputError(fmt::format("add_node: a node has 3 or 6 DOFs, got {}", num_dofs));
  }
  if (!p.allFinite()) throw InputError("add_node: non-finite position");
  nodes_.push_back({p, num_dofs});
  return static_cast<NodeId>(nodes_.size() - 1);
}

void Model::set_node_position(NodeId n, const Vec3& p) {
  check_node(n, "set_node_position");
  nodes_[static_cast<std::size_t>(n)].position = p;
}

std::int32_t Model::add_beam(NodeId a, NodeId b, const BeamSection& s, const IsotropicMaterial& m,
                             const Vec3& orientation, BeamTheory theory) {
  check_node(a, "add_beam");
  check_node(b, "add_beam");
  if (node(a).num_dofs != 6 || node(b).num_dofs != 6) {
    throw InputError(fmt::format("add_beam: nodes {} and {} must both have 6 DOFs", a, b));
  }
  validate(s);
  validate(m);
  (void)beam_rotation(node(a).position, node(b).position, orientation);  // checks L, v
  beams_.push_back({a, b, s, m, orientation, theory});
  return static_cast<std::int32_t>(beams_.size() - 1);
}

std::int32_t Model::add_spring(NodeId a, NodeId b, const Matrix6& k, const Mat3& frame) {
  check_node(a, "add_spring");
  if (b != SpringElement::kGround) check_node(b, "add_spring");
  if (node(a).num_dofs != 6 || (b != SpringElement::kGround && node(b).num_dofs != 6)) {
    throw InputError(fmt::format("add_spring: nodes {} and {} must have 6 DOFs", a, b));
  }
  validate_spring(k, frame);
  springs_.push_back({a, b, k, frame});
  return static_cast<std::int32_t>(springs_.size() - 1);
}

std::int32_t Model::add_solid_material(const IsotropicMaterial& m) {
  validate(m);
  solid_materials_.push_back(m);
  return static_cast<std::int32_t>(solid_materials_.size() - 1);
}

std::int32_t Model::add_solid(SolidType type, std::int32_t material, std::span<const NodeId> ns) {
  const int n = pkm::fem::num_nodes(type);
  if (static_cast<int>(ns.size()) != n) {
    throw InputError(fmt::format("add_solid: {} needs {} nodes, got {}", solid_type_name(type), n, ns.size()));
  }
  if (material < 0 || static_cast<std::size_t>(material) >= solid_materials_.size()) {
    throw InputError(fmt::format("add_solid: material {} does not exist", material));
  }
  SolidElement e{type, material, {}};
  e.nodes.fill(-1);
  for (int i = 0; i < n; ++i) {
    check_node(ns[i], "add_solid");
    e.nodes[i] = ns[i];
  }
  solids_.push_back(e);
  return static_cast<std::int32_t>(solids_.size() - 1);
}

std::int32_t Model::add_superelement(std::shared_ptr<const Superelement> body, std::span<const NodeId> ns,
                                     const Mat3& rotation) {
  if (!body) throw InputError("add_superelement: no superelement given");
  const std::size_t nb = body->boundary_positions.size();
  if (ns.size() != nb) {
    throw InputError(
        fmt::format("add_superelement: superelement {} has {} boundary nodes, got {}", body->name, nb, ns.size()));
  }
  if (!rotation.allFinite() || (rotation.transpose() * rotation - Mat3::Identity()).norm() > 1e-9 ||
      rotation.determinant() < 0.0) {
    throw InputError(
        fmt::format("add_superelement: superelement {}: the rotation is not proper orthogonal", body->name));
  }
  double size = 0.0;
  for (const Vec3& p : body->boundary_positions) size = std::max(size, (p - body->boundary_positions[0]).norm());
  const double tolerance = 1e-9 * std::max(size, 1e-3);
  for (std::size_t i = 0; i < nb; ++i) {
    check_node(ns[i], "add_superelement");
    if (node(ns[i]).num_dofs != body->boundary_num_dofs[i]) {
      throw InputError(
          fmt::format("add_superelement: superelement {}: boundary node {} has {} DOFs, model node {} has {}",
                      body->name, i, body->boundary_num_dofs[i], ns[i], node(ns[i]).num_dofs));
    }
  }
  const Vec3 translation = node(ns[0]).position - rotation * body->boundary_positions[0];
  for (std::size_t i = 0; i < nb; ++i) {
    const Vec3 expected = rotation * body->boundary_positions[i] + translation;
    const double miss = (node(ns[i]).position - expected).norm();
    if (miss > tolerance) {
      throw InputError(
          fmt::format("add_superelement: superelement {}: model node {} is {:.3e} m from where the rigid "
                      "placement puts boundary node {} (tolerance {:.1e} m)",
                      body->name, ns[i], miss, i, tolerance));
    }
  }
  superelements_.push_back({std::move(body), std::vector<NodeId>(ns.begin(), ns.end()), rotation});
  return static_cast<std::int32_t>(superelements_.size() - 1);
}

void Model::add_support(NodeId n, DofMask mask, const Vector6& values) {
  check_node(n, "add_support");
  const int nd = node(n).num_dofs;
  if ((mask & ~((1u << nd) - 1u)) != 0u) {
    throw InputError(fmt::format("add_support: node {} has {} DOFs, mask {:#b} selects more", n, nd, mask));
  }
  supports_.push_back({n, mask, values});
}

void Model::add_rigid_link(NodeId master, NodeId slave) {
  check_node(master, "add_rigid_link");
  check_node(slave, "add_rigid_link");
  if (master == slave) throw InputError(fmt::format("add_rigid_link: node {} linked to itself", master));
  couplings_.push_back({Coupling::Kind::RigidLink, master, slave, Mat3::Identity(), kAllDofs});
}

void Model::add_joint(NodeId master, NodeId slave, const Mat3& frame, DofMask coupled) {
  check_node(master, "add_joint");
  check_node(slave, "add_joint");
  if (master == slave) throw InputError(fmt::format("add_joint: node {} joined to itself", master));
  if ((frame.transpose() * frame - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-9) {
    throw InputError(fmt::format("add_joint {}-{}: frame is not orthonormal", master, slave));
  }
  if ((coupled & kRotations) != 0 && (node(master).num_dofs != 6 || node(slave).num_dofs != 6)) {
    throw InputError(fmt::format("add_joint {}-{}: rotations coupled but a node has 3 DOFs", master, slave));
  }
  couplings_.push_back({Coupling::Kind::Joint, master, slave, frame, coupled});
}

void Model::add_rigid_coupling(NodeId ref, std::span<const NodeId> ns) {
  check_node(ref, "add_rigid_coupling");
  if (node(ref).num_dofs != 6) {
    throw InputError(fmt::format("add_rigid_coupling: reference node {} needs 6 DOFs", ref));
  }
  if (ns.empty()) throw InputError("add_rigid_coupling: empty node set");
  for (NodeId n : ns) check_node(n, "add_rigid_coupling");
  node_set_couplings_.push_back({NodeSetCoupling::Kind::Rigid, ref, std::vector<NodeId>(ns.begin(), ns.end()), {}});
}

void Model::add_distributing_coupling(NodeId ref, std::span<const NodeId> ns, std::span<const double> w) {
  check_node(ref, "add_distributing_coupling");
  if (node(ref).num_dofs != 6) {
    throw InputError(fmt::format("add_distributing_coupling: reference node {} needs 6 DOFs", ref));
  }
  if (ns.size() < 3) {
    throw InputError(
        fmt::format("add_distributing_coupling: reference {} needs >= 3 non-collinear nodes, got {}", ref, ns.size()));
  }
  if (!w.empty() && w.size() != ns.size()) {
    throw InputError(fmt::format("add_distributing_coupling: {} weights for {} nodes", w.size(), ns.size()));
  }
  for (double x : w) {
    if (!(x > 0.0)) throw InputError(fmt::format("add_distributing_coupling: weight {} <= 0", x));
  }
  for (NodeId n : ns) check_node(n, "add_distributing_coupling");
  node_set_couplings_.push_back({NodeSetCoupling::Kind::Distributing, ref, std::vector<NodeId>(ns.begin(), ns.end()),
                                 std::vector<double>(w.begin(), w.end())});
}

DofMap::DofMap(const Model& model) {
  offsets_.resize(model.num_nodes() + 1);
  offsets_[0] = 0;
  for (std::size_t i = 0; i < model.num_nodes(); ++i) offsets_[i + 1] = offsets_[i] + model.nodes()[i].num_dofs;
}

std::pair<NodeId, int> DofMap::node_of(std::int64_t dof) const {
  const auto it = std::upper_bound(offsets_.begin(), offsets_.end(), dof);
  const auto n = static_cast<NodeId>(it - offsets_.begin() - 1);
  return {n, static_cast<int>(dof - offsets_[static_cast<std::size_t>(n)])};
}

}  // namespace pkm::fem
