#include "joints/contact_tangent.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "fem/contact/contact_shape_derivative.hpp"
#include "fem/error.hpp"
#include "fem/solid_energy.hpp"
#include "sensitivity/condensed_body.hpp"

namespace pkm::joints {

namespace {

// The length that turns a force increment into a moment increment for the rotational DOFs:
// the joints' size (only the set's retention depends on it; the response is linear on a set).
constexpr double kMomentArmM = 0.01;
// The largest asymmetry of the frozen-set compliance accepted (FrozenSetTangent::asymmetry).
constexpr double kAsymmetryBar = 1e-6;

// 1 N along a translation DOF, 1 N m about a rotation.
core::Vector6 unit_load(int dof) {
  core::Vector6 f = core::Vector6::Zero();
  f(dof) = 1.0;
  return f;
}

std::vector<char> active_set(const fem::ContactSolution& s) {
  std::vector<char> a;
  a.reserve(s.nodes.size());
  for (const auto& n : s.nodes) a.push_back(n.active ? 1 : 0);
  return a;
}

// A design velocity on the joint's mesh nodes onto the contact model's nodes: the mesh nodes
// (model nodes 0..n-1), each interface copy with its original, the reference node at rest.
std::vector<fem::Vec3> model_velocity(const JointContactModel& c, const mesh::JointMesh& joint,
                                      const std::vector<fem::Vec3>& mesh_velocity) {
  if (mesh_velocity.size() != joint.mesh.nodes.size()) {
    throw core::Error(core::ErrorKind::internal,
                      fmt::format("joint contact tangent: a design velocity of {} nodes for a mesh of {}",
                                  mesh_velocity.size(), joint.mesh.nodes.size()));
  }
  std::vector<fem::Vec3> v(c.joint.model.nodes().size(), fem::Vec3::Zero());
  for (std::size_t n = 0; n < mesh_velocity.size(); ++n)
    v[static_cast<std::size_t>(c.joint.mesh_nodes[n])] = mesh_velocity[n];
  for (std::size_t i = 0; i < c.duplicate_of_interface.size(); ++i)
    v[static_cast<std::size_t>(c.duplicate_of_interface[i])] =
        mesh_velocity[static_cast<std::size_t>(c.duplicated_mesh_nodes[i])];
  return v;
}

}  // namespace

FrozenSetTangent frozen_set_tangent(const mesh::JointMesh& joint, const fem::Vec3& preload_direction, double preload_n,
                                    fem::DofMask held_reference, const JointContactOptions& options,
                                    FrozenSetOutputs outputs) {
  return frozen_set_tangent(joint, make_joint_contact_model(joint, preload_direction.normalized(), &held_reference),
                            preload_direction, preload_n, options, outputs);
}

FrozenSetTangent frozen_set_tangent(const mesh::JointMesh& joint, JointContactModel model,
                                    const fem::Vec3& preload_direction, double preload_n,
                                    const JointContactOptions& options, FrozenSetOutputs outputs) {
  if (!(preload_n > 0.0) || !std::isfinite(preload_n))
    throw std::invalid_argument(
        fmt::format("joint contact tangent: the preload must be > 0 and finite, got {} N", preload_n));
  const auto t0 = std::chrono::steady_clock::now();
  FrozenSetTangent t;
  t.preload_direction = preload_direction.normalized();
  const fem::DofMask held_reference = model.layout.held_reference;
  for (int i = 0; i < 6; ++i)
    if (((held_reference >> i) & 1U) == 0) t.dofs.push_back(i);
  // The model's stabilising spring holds the reference translations inside a clearance; the
  // free tilts need one too: k l^2 on the rotations (l = kMomentArmM), removed like it below.
  const double spring = stabilising_spring(joint)(0, 0);
  const double rotational_spring = spring * kMomentArmM * kMomentArmM;
  core::Matrix6 tilt_spring = core::Matrix6::Zero();
  for (int i = 3; i < 6; ++i)
    if (((held_reference >> i) & 1U) == 0) tilt_spring(i, i) = rotational_spring;
  if (!tilt_spring.isZero())
    model.joint.model.add_spring(model.joint.reference, fem::SpringElement::kGround, tilt_spring);
  const fem::DofMap dofs(model.joint.model);
  const std::unique_ptr<fem::ContactProblem> contact = make_joint_contact_problem(joint, model, options);
  fem::ContactProblem& problem = *contact;
  const fem::NodeId ref = model.joint.reference;
  auto reference_displacement = [&](const fem::ContactSolution& s) {
    Eigen::VectorXd u(static_cast<Eigen::Index>(t.dofs.size()));
    for (std::size_t i = 0; i < t.dofs.size(); ++i)
      u(static_cast<Eigen::Index>(i)) = s.displacement(dofs.dof(ref, t.dofs[i]));
    return u;
  };
  core::Vector6 preload = core::Vector6::Zero();
  preload.head<3>() = preload_n * t.preload_direction;
  const fem::ContactSolution s0 = problem.solve(fem::LoadCase{"preload", {{ref, preload}}});
  const std::vector<char> set0 = active_set(s0);
  const Eigen::VectorXd u0 = reference_displacement(s0);
  t.paired_nodes = s0.nodes.size();
  for (char a : set0) t.active_nodes += a != 0 ? 1 : 0;
  const std::string where = fmt::format("joint contact tangent at {:g} N along ({:g}, {:g}, {:g})", preload_n,
                                        t.preload_direction.x(), t.preload_direction.y(), t.preload_direction.z());
  // The contact, not the stabilising spring, must carry the preload (as joint_contact_curves
  // requires): the spring's share k d.u of the load along d.
  double along = 0.0;
  for (std::size_t i = 0; i < t.dofs.size(); ++i)
    if (t.dofs[i] < 3) along += t.preload_direction(t.dofs[i]) * u0(static_cast<Eigen::Index>(i));
  if (t.active_nodes == 0 || !(spring * along < 0.5 * preload_n)) {
    throw fem::ContactError(fmt::format(
        "{}: the contact cannot carry the preload: {} of {} paired nodes in contact, the weak stabilising spring "
        "({:g} N/m) carries {:.4g} N of it",
        where, t.active_nodes, t.paired_nodes, spring, spring * along));
  }

  const auto n = static_cast<Eigen::Index>(t.dofs.size());
  const bool with_unit_fields = outputs.material_derivatives || !outputs.design_velocities.empty();
  Eigen::MatrixXd compliance(n, n);
  // The frozen set's response to a unit load (1 N, or 1 N m) at each free reference DOF, solved
  // on the preload's factor; the set holds along the increment delta of each when every paired
  // node's gap g0 + delta dg keeps its sign in the set (the first Newton point of a solve from
  // the set, which is then its solution).
  std::vector<fem::ContactSolution> increments;
  for (Eigen::Index i = 0; i < n; ++i) {
    increments.push_back(problem.frozen_set_increment(
        fem::LoadCase{"unit increment", {{ref, unit_load(t.dofs[static_cast<std::size_t>(i)])}}}, set0));
    compliance.col(i) = reference_displacement(increments.back());
  }
  double fraction = 1e-2;
  for (int attempt = 0;; ++attempt) {
    bool kept = true;
    for (std::size_t i = 0; i < increments.size() && kept; ++i) {
      const double delta = fraction * preload_n * (t.dofs[i] < 3 ? 1.0 : kMomentArmM);
      for (std::size_t k = 0; k < set0.size() && kept; ++k)
        kept = (s0.nodes[k].gap_m + delta * increments[i].nodes[k].gap_m < 0.0) == (set0[k] != 0);
    }
    if (kept) break;
    if (attempt == 4) {
      throw fem::ContactError(fmt::format(
          "{}: the active set ({} of {} paired nodes) changes under every load increment down to {:g} of the preload: "
          "nodes at the edge of contact, no tangent",
          where, t.active_nodes, t.paired_nodes, fraction));
    }
    fraction /= 10.0;
  }
  t.increment_fraction = fraction;
  // The fields per unit load, kept as columns only for the derivatives.
  Eigen::MatrixXd unit_fields(with_unit_fields ? static_cast<Eigen::Index>(dofs.size()) : 0, with_unit_fields ? n : 0);
  for (std::size_t i = 0; i < increments.size(); ++i) {
    if (with_unit_fields) unit_fields.col(static_cast<Eigen::Index>(i)) = increments[i].displacement;
    if (!outputs.fields) continue;
    fem::ContactSolution unit = s0;
    unit.displacement = increments[i].displacement;
    for (std::size_t k = 0; k < unit.nodes.size(); ++k) unit.nodes[k].pressure_pa = increments[i].nodes[k].pressure_pa;
    t.fields.push_back(contact_solution_fields(model, dofs, unit, 1.0, fem::Vec3::Unit(t.dofs[i] % 3), joint));
  }
  // Maxwell-Betti: on the frozen set the compliance is symmetric to the solves' rounding; a
  // column in the wrong unit or a solve gone wrong is not. Measured entry by entry against the
  // diagonal (the blocks are in m/N, 1/N and rad/(N m)).
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k)
      t.asymmetry = std::max(t.asymmetry, std::abs(compliance(i, k) - compliance(k, i)) /
                                              std::sqrt(std::abs(compliance(i, i) * compliance(k, k))));
  if (!(t.asymmetry < kAsymmetryBar))
    throw fem::FemError(
        fmt::format("{}: the frozen-set compliance is not symmetric ({:.3g} of its diagonal)", where, t.asymmetry));
  compliance = 0.5 * (compliance + compliance.transpose()).eval();
  const Eigen::LLT<Eigen::MatrixXd> llt(compliance);
  if (llt.info() != Eigen::Success)
    throw fem::FemError(fmt::format("{}: the frozen-set compliance is not positive definite", where));
  t.stiffness = llt.solve(Eigen::MatrixXd::Identity(n, n));
  // d(C^-1) = C^-1 (U^T dK U) C^-1 per solid material (the header comment), before the springs
  // are removed from C^-1 (they do not depend on the parts' materials here: held).
  if (outputs.material_derivatives) {
    const fem::Model& solids = model.joint.model;
    for (std::size_t i = 0; i < solids.solid_materials().size(); ++i) {
      const auto d = fem::solid_material_derivatives(solids, dofs, unit_fields, 1U << i);
      auto through = [&](const Eigen::MatrixXd& a) {
        const Eigen::MatrixXd x = t.stiffness * (0.5 * (a + a.transpose())) * t.stiffness;
        return Eigen::MatrixXd(0.5 * (x + x.transpose()));
      };
      t.material_derivatives.push_back({through(d.youngs), through(d.poisson)});
    }
  }
  t.penalty_n_per_m3 = problem.penalty_n_per_m3();
  if (!outputs.design_velocities.empty()) {
    // The fields of unit reference motions, Phi = U C^-1, and the loaded face's coupling
    // forces, once for every velocity.
    const Eigen::MatrixXd phi = unit_fields * t.stiffness;
    const fem::Model& m = model.joint.model;
    const Eigen::MatrixXd forces =
        fem::solid_nodal_forces(m, dofs, phi) + fem::contact_penalty_nodal_forces(problem, dofs, set0, phi);
    sensitivity::RigidFace face{ref, {}};
    for (const std::int32_t node : joint.loaded_nodes)
      face.nodes.push_back(model.joint.mesh_nodes[static_cast<std::size_t>(node)]);
    for (const std::vector<fem::Vec3>& mesh_velocity : outputs.design_velocities) {
      const std::vector<fem::Vec3> v = model_velocity(model, joint, mesh_velocity);
      Eigen::MatrixXd d = sensitivity::condensed_shape_derivative(m, dofs, phi, forces, {&face, 1}, v) +
                          fem::contact_penalty_shape_derivative(problem, m, dofs, set0, phi, v);
      t.shape_derivatives.push_back(0.5 * (d + d.transpose()));
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    t.stiffness(i, i) -= t.dofs[static_cast<std::size_t>(i)] < 3 ? spring : rotational_spring;
  t.stiffness = 0.5 * (t.stiffness + t.stiffness.transpose()).eval();
  // Without the springs a direction that only they held has no stiffness left.
  if (Eigen::LLT<Eigen::MatrixXd>(t.stiffness).info() != Eigen::Success)
    throw fem::FemError(fmt::format(
        "{}: without the stabilising springs the tangent is not positive definite (a direction the contact does not "
        "hold)",
        where));
  t.seconds = core::seconds_since(t0);
  return t;
}

namespace {

// The matrix `m` over the reference DOFs `dofs` into the 6x6 `k`.
void place(const std::vector<int>& dofs, const Eigen::MatrixXd& m, core::Matrix6& k) {
  for (std::size_t a = 0; a < dofs.size(); ++a)
    for (std::size_t b = 0; b < dofs.size(); ++b)
      k(dofs[a], dofs[b]) = m(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
}

}  // namespace

JointContactTangent joint_contact_tangent(const mesh::JointMesh& joint, mesh::JointType type,
                                          const ContactTangentOptions& o) {
  const bool spherical_mesh = joint.part_names.size() == 2;
  if (spherical_mesh != (type == mesh::JointType::spherical))
    throw std::invalid_argument(fmt::format("joint contact tangent: the mesh is not of the {}", to_string(type)));
  JointContactTangent t;
  t.type = type;
  // Compression pushes the loaded part towards the mount: -z in both joint frames.
  const fem::Vec3 along_link(0.0, 0.0, o.link == mesh::LinkLoad::compression ? -1.0 : 1.0);
  // The S contact model's own held DOFs (joint_contact_layout).
  auto held = [&](const fem::Vec3& d) { return joint_contact_layout(joint, d).held_reference; };
  const FrozenSetOutputs outputs{o.with_fields, o.with_material_derivatives, o.design_velocities};
  if (type == mesh::JointType::spherical) {
    t.parts.push_back(frozen_set_tangent(joint, along_link, o.preload_n, held(along_link), o.contact, outputs));
    t.preload =
        fmt::format("ball in socket, link in {} at {:g} N; reference rotations held", mesh::name(o.link), o.preload_n);
  } else {
    // The link's force along z and the same force along +y, which closes the axial play onto
    // the +y lug face: both interfaces carry load, and contact holds every DOF but the spin.
    const fem::Vec3 preload = o.preload_n * (along_link + fem::Vec3::UnitY());
    t.parts.push_back(frozen_set_tangent(joint, make_revolute_bore_and_thrust_model(joint), preload, preload.norm(),
                                         o.contact, outputs));
    t.preload = fmt::format(
        "pin in eye bore and eye on the +y lug face in one model, link in {} at {:g} N and {:g} N along the pin; "
        "reference ry held",
        mesh::name(o.link), o.preload_n, o.preload_n);
  }
  for (const auto& part : t.parts) place(part.dofs, part.stiffness, t.stiffness);
  if (o.with_material_derivatives) {
    // One contact model per joint, its solid material i the mesh's part i.
    const FrozenSetTangent& part = t.parts.front();
    if (part.material_derivatives.size() != joint.part_names.size()) {
      throw core::Error(core::ErrorKind::internal,
                        fmt::format("joint contact tangent: {} solid materials in the contact model of {} parts",
                                    part.material_derivatives.size(), joint.part_names.size()));
    }
    for (const MaterialTangentDerivative& d : part.material_derivatives) {
      std::array<core::Matrix6, 2> placed{core::Matrix6::Zero(), core::Matrix6::Zero()};
      place(part.dofs, d.youngs, placed[0]);
      place(part.dofs, d.poisson, placed[1]);
      t.part_material_derivatives.push_back(placed);
    }
  }
  for (const Eigen::MatrixXd& d : t.parts.front().shape_derivatives) {
    core::Matrix6 placed = core::Matrix6::Zero();
    place(t.parts.front().dofs, d, placed);
    t.shape_derivatives.push_back(placed);
  }
  return t;
}

}  // namespace pkm::joints
