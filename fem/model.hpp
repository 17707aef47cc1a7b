#pragma once
// The finite-element model: nodes (3 or 6 DOFs), elements, constraints. Loads live in
// LoadCase objects so that one model serves many load cases (see static_analysis.hpp).
//
// Building a model:
//   Model m;
//   NodeId a = m.add_node({0, 0, 0});                    // 6 DOFs (beam/spring node)
//   NodeId b = m.add_node({0.28, 0, 0});
//   m.add_beam(a, b, BeamSection::circular_tube(0.010, 0.007, 0.3), steel, {0, 0, 1});
//   m.add_support(a, kAllDofs);                          // clamp
//   NodeId s = m.add_node({0, 0, 0}, 3);                 // 3 DOFs (solid node)
//   m.add_joint(master, slave, frame, JointKind::Revolute);
// Node ids are dense indices in insertion order. Every add_* validates its input and
// throws InputError with the element/node and the offending values.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "fem/beam3d.hpp"
#include "fem/material.hpp"
#include "fem/section.hpp"
#include "fem/types.hpp"

namespace pkm::fem {

struct Superelement;  // fem/superelement.hpp

/// Bit i set = local DOF i (ux uy uz rx ry rz) selected.
using DofMask = std::uint8_t;
inline constexpr DofMask kTranslations = 0b000111;
inline constexpr DofMask kRotations = 0b111000;
inline constexpr DofMask kAllDofs = 0b111111;
/// Name of DOF component 0..5 ("ux", ..., "rz").
const char* dof_name(int component);

struct Node {
  Vec3 position;
  int num_dofs;  ///< 3 (solid node) or 6 (beam, spring, reference node)
};

struct BeamElement {
  NodeId a, b;
  BeamSection section;
  IsotropicMaterial material;
  Vec3 orientation;  ///< any vector not parallel to the axis; fixes local y (see beam_rotation)
  BeamTheory theory;
};

/// 6x6 spring on the relative motion u_b - u_a (b = kGround: spring to ground at a).
struct SpringElement {
  static constexpr NodeId kGround = -1;
  NodeId a, b;
  Matrix6 local_stiffness;
  Mat3 frame;  ///< columns = local axes in global coordinates
};

enum class SolidType : std::uint8_t { Tet4, Tet10, Hex8, Hex20 };
/// Number of nodes of a solid type (4, 10, 8, 20).
int num_nodes(SolidType type);
const char* solid_type_name(SolidType type);

struct SolidElement {
  SolidType type;
  std::int32_t material;         ///< index into Model::solid_materials()
  std::array<NodeId, 20> nodes;  ///< first num_nodes(type) used, order of solid_shapes.hpp
};

/// Homogeneous or prescribed displacement of the selected DOFs (values[i] for DOF i).
struct Support {
  NodeId node;
  DofMask mask;
  Vector6 values;
};

/// Coupling of coincident nodes: the selected local DOFs (in `frame`, columns = local
/// axes) of `slave` equal those of `master`; the others stay free. Rigid link: slave
/// follows master's rigid-body motion, u_s = u_m + theta_m x (x_s - x_m), theta_s = theta_m.
struct Coupling {
  enum class Kind : std::uint8_t { RigidLink, Joint };
  Kind kind;
  NodeId master, slave;
  Mat3 frame;
  DofMask coupled;  ///< Joint only: local DOFs coupled (translations bits 0-2, rotations 3-5)
};

/// Joint kinds of add_joint; the joint axis is the frame's local x.
enum class JointKind : std::uint8_t {
  Spherical,  ///< 3 translations coupled, rotations free (S joint)
  Revolute,   ///< 3 translations + rotations about local y, z coupled; free about x (R joint)
  Prismatic,  ///< translations along local y, z + 3 rotations coupled; free along x (P joint)
  Fixed,      ///< all 6 coupled
};
DofMask coupled_dofs(JointKind kind);

/// RBE2-like: every node of the set moves rigidly with the 6-DOF reference node.
/// RBE3-like (distributing): the reference node's motion is the weighted least-squares
/// rigid motion of the set (translations of the set nodes only); it adds no stiffness.
struct NodeSetCoupling {
  enum class Kind : std::uint8_t { Rigid, Distributing };
  Kind kind;
  NodeId reference;
  std::vector<NodeId> nodes;
  std::vector<double> weights;  ///< Distributing only; empty = all 1
};

/// A superelement (fem/superelement.hpp) placed in the model by the rigid motion
/// x = rotation x_body + translation: boundary node i of the body is model node nodes[i]. Its
/// stiffness in global axes is B K B^T with B = diag(rotation) per 3-DOF block.
struct SuperelementInstance {
  std::shared_ptr<const Superelement> body;
  std::vector<NodeId> nodes;
  Mat3 rotation;
};

class Model {
 public:
  /// Adds a node with 3 or 6 DOFs; returns its id.
  NodeId add_node(const Vec3& position_m, int num_dofs = 6);
  /// Two-node beam between 6-DOF nodes; returns the beam index.
  std::int32_t add_beam(NodeId a, NodeId b, const BeamSection& section, const IsotropicMaterial& material,
                        const Vec3& orientation, BeamTheory theory = BeamTheory::Timoshenko);
  /// 6x6 spring on u_b - u_a in `frame`; b = SpringElement::kGround ties a to ground.
  std::int32_t add_spring(NodeId a, NodeId b, const Matrix6& local_stiffness, const Mat3& frame = Mat3::Identity());
  /// Registers a solid material; returns its index for add_solid.
  std::int32_t add_solid_material(const IsotropicMaterial& material);
  /// Solid element on 3-DOF (or 6-DOF: rotations unused) nodes, node order of solid_shapes.hpp.
  std::int32_t add_solid(SolidType type, std::int32_t material, std::span<const NodeId> nodes);
  /// Fixes (values = 0) or prescribes the DOFs in mask.
  void add_support(NodeId node, DofMask mask, const Vector6& values = Vector6::Zero());
  /// Slave follows master rigidly (master needs 6 DOFs unless the nodes coincide).
  void add_rigid_link(NodeId master, NodeId slave);
  /// Couples the `coupled` local DOFs (in frame) of slave to master; see JointKind.
  void add_joint(NodeId master, NodeId slave, const Mat3& frame, DofMask coupled);
  void add_joint(NodeId master, NodeId slave, const Mat3& frame, JointKind kind) {
    add_joint(master, slave, frame, coupled_dofs(kind));
  }
  /// RBE2-like rigid coupling of `nodes` to the 6-DOF reference node.
  void add_rigid_coupling(NodeId reference, std::span<const NodeId> nodes);
  /// RBE3-like distributing coupling (weights empty = uniform).
  void add_distributing_coupling(NodeId reference, std::span<const NodeId> nodes, std::span<const double> weights = {});

  /// Places a superelement: `nodes` (one per boundary node, same DOF counts) must be the body's
  /// boundary rigidly moved by `rotation` (proper orthogonal) and a translation, to 1e-9 of
  /// the body's size. Returns the instance index.
  std::int32_t add_superelement(std::shared_ptr<const Superelement> body, std::span<const NodeId> nodes,
                                const Mat3& rotation);

  /// Moves a node (same topology: a pose sweep reuses the sparsity pattern).
  void set_node_position(NodeId node, const Vec3& position_m);

  [[nodiscard]] const std::vector<Node>& nodes() const { return nodes_; }
  [[nodiscard]] const Node& node(NodeId id) const;
  [[nodiscard]] const std::vector<BeamElement>& beams() const { return beams_; }
  [[nodiscard]] std::vector<BeamElement>& beams() { return beams_; }
  [[nodiscard]] const std::vector<SpringElement>& springs() const { return springs_; }
  [[nodiscard]] std::vector<SpringElement>& springs() { return springs_; }
  [[nodiscard]] const std::vector<SolidElement>& solids() const { return solids_; }
  [[nodiscard]] const std::vector<IsotropicMaterial>& solid_materials() const { return solid_materials_; }
  [[nodiscard]] const std::vector<SuperelementInstance>& superelements() const { return superelements_; }
  [[nodiscard]] const std::vector<Support>& supports() const { return supports_; }
  [[nodiscard]] const std::vector<Coupling>& couplings() const { return couplings_; }
  [[nodiscard]] const std::vector<NodeSetCoupling>& node_set_couplings() const { return node_set_couplings_; }
  [[nodiscard]] std::size_t num_nodes() const { return nodes_.size(); }

  /// Throws InputError unless `id` is a node of this model (`what` names the caller).
  void check_node(NodeId id, const char* what) const;

 private:
  std::vector<Node> nodes_;
  std::vector<BeamElement> beams_;
  std::vector<SpringElement> springs_;
  std::vector<SolidElement> solids_;
  std::vector<IsotropicMaterial> solid_materials_;
  std::vector<SuperelementInstance> superelements_;
  std::vector<Support> supports_;
  std::vector<Coupling> couplings_;
  std::vector<NodeSetCoupling> node_set_couplings_;
};

/// Global DOF numbering of the unconstrained ("full") system: node offsets in order.
class DofMap {
 public:
  explicit DofMap(const Model& model);
  /// Full DOF index of component c (0..num_dofs-1) of node n.
  [[nodiscard]] std::int64_t dof(NodeId n, int c) const { return offsets_[n] + c; }
  [[nodiscard]] int num_dofs(NodeId n) const { return static_cast<int>(offsets_[n + 1] - offsets_[n]); }
  [[nodiscard]] std::int64_t size() const { return offsets_.back(); }
  /// Node owning a full DOF (binary search) and its component.
  [[nodiscard]] std::pair<NodeId, int> node_of(std::int64_t dof) const;

 private:
  std::vector<std::int64_t> offsets_;
};

}  // namespace pkm::fem
