#include "fem/superelement.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <numeric>

#include "core/assert.hpp"
#include "core/stopwatch.hpp"
#include "fem/error.hpp"

namespace pkm::fem {
namespace {

Vec3 centroid(std::span<const Vec3> p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& x : p) c += x;
  return p.empty() ? c : Vec3(c / static_cast<double>(p.size()));
}

/// The largest distance between two boundary nodes (the body's size for scaling); 1 m for a
/// single node.
double body_size(std::span<const Vec3> p) {
  double l = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) l = std::max(l, (p[i] - p[j]).norm());
  return l > 0.0 ? l : 1.0;
}

std::vector<int> offsets(std::span<const int> num_dofs) {
  std::vector<int> o(num_dofs.size() + 1, 0);
  for (std::size_t i = 0; i < num_dofs.size(); ++i) o[i + 1] = o[i] + num_dofs[i];
  return o;
}

/// Six boundary-DOF indices that anchor a free body statically determinately: the six DOFs of
/// the first 6-DOF node, or 3-2-1 translations of three well-spread 3-DOF nodes (the choice
/// of components with the best-conditioned rigid-mode block).
std::vector<int> choose_anchor(const std::string& name, std::span<const Vec3> pos, std::span<const int> ndofs,
                               const Vec3& origin) {
  const std::vector<int> off = offsets(ndofs);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (ndofs[i] == 6) {
      std::vector<int> s(6);
      std::iota(s.begin(), s.end(), off[i]);
      return s;
    }
  }
  if (pos.size() < 3) {
    throw InputError(
        fmt::format("superelement {}: a free body needs a 6-DOF boundary node or three non-collinear "
                    "3-DOF ones to hold its rigid motion, got {} 3-DOF nodes",
                    name, pos.size()));
  }
  std::size_t a = 0, b = 0, c = 0;
  for (std::size_t i = 1; i < pos.size(); ++i)
    if ((pos[i] - pos[a]).norm() > (pos[b] - pos[a]).norm()) b = i;
  const Vec3 axis = (pos[b] - pos[a]).normalized();
  double best = -1.0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const double d = (pos[i] - pos[a] - axis * axis.dot(pos[i] - pos[a])).norm();
    if (d > best) {
      best = d;
      c = i;
    }
  }
  if (!(best > 1e-9 * (pos[b] - pos[a]).norm())) {
    throw InputError(
        fmt::format("superelement {}: a free body's 3-DOF boundary nodes are collinear; "
                    "they cannot hold its rotation about their line",
                    name));
  }
  const Eigen::MatrixXd r = rigid_modes(pos, ndofs, origin);
  std::vector<int> chosen;
  double best_det = 0.0;
  for (int drop = 0; drop < 3; ++drop) {  // b keeps the two components other than `drop`
    for (int keep = 0; keep < 3; ++keep) {
      std::vector<int> s{off[a], off[a] + 1, off[a] + 2};
      for (int k = 0; k < 3; ++k)
        if (k != drop) s.push_back(off[b] + k);
      s.push_back(off[c] + keep);
      Matrix6 rs;
      for (int i = 0; i < 6; ++i) rs.row(i) = r.row(s[static_cast<std::size_t>(i)]);
      const double det = std::abs(rs.determinant());
      if (det > best_det) {
        best_det = det;
        chosen = s;
      }
    }
  }
  PKM_ASSERT(!chosen.empty(), "non-collinear nodes give a regular 3-2-1 anchor");
  return chosen;
}

}  // namespace

int Superelement::boundary_offset(std::size_t node) const {
  int o = 0;
  for (std::size_t i = 0; i < node; ++i) o += boundary_num_dofs[i];
  return o;
}

Eigen::MatrixXd rigid_modes(std::span<const Vec3> positions, std::span<const int> num_dofs, const Vec3& origin) {
  const std::vector<int> off = offsets(num_dofs);
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(off.back(), 6);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    // u = t + theta x (x - x0) = t - skew(x - x0) theta; a 6-DOF node also turns by theta.
    r.block<3, 3>(off[i], 0).setIdentity();
    r.block<3, 3>(off[i], 3) = -skew(positions[i] - origin);
    if (num_dofs[i] == 6) r.block<3, 3>(off[i] + 3, 3).setIdentity();
  }
  return r;
}

void check_superelement(const Superelement& s, const SuperelementOptions& o, SuperelementReport* report) {
  const Eigen::MatrixXd& k = s.stiffness;
  const double scale = k.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || !k.allFinite()) {
    throw FemError(fmt::format("superelement {}: stiffness is zero or not finite", s.name));
  }
  const double asym = (k - k.transpose()).cwiseAbs().maxCoeff() / scale;
  if (report != nullptr) report->asymmetry = asym;
  if (asym > o.max_asymmetry) {
    throw FemError(
        fmt::format("superelement {}: stiffness asymmetric ({:.3e} > {:.1e})", s.name, asym, o.max_asymmetry));
  }
  if (!s.free) return;
  // Homogenise: rotations times the body's size, so every entry is in N/m.
  const double l = body_size(s.boundary_positions);
  Eigen::VectorXd d = Eigen::VectorXd::Ones(k.rows());
  for (std::size_t i = 0; i < s.boundary_num_dofs.size(); ++i)
    if (s.boundary_num_dofs[i] == 6) d.segment<3>(s.boundary_offset(i) + 3).setConstant(1.0 / l);
  const Eigen::MatrixXd ks = d.asDiagonal() * (0.5 * (k + k.transpose())) * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(ks, Eigen::EigenvaluesOnly);
  Eigen::VectorXd lambda = eig.eigenvalues().cwiseAbs();
  std::sort(lambda.data(), lambda.data() + lambda.size());
  const double top = lambda[lambda.size() - 1];
  if (lambda.size() <= 6) {
    throw FemError(fmt::format("superelement {}: a free superelement needs more than six boundary DOFs, got {}", s.name,
                               lambda.size()));
  }
  const double sixth = lambda[5] / top, seventh = lambda[6] / top;
  if (report != nullptr) {
    report->sixth_eigen_fraction = sixth;
    report->seventh_eigen_fraction = seventh;
  }
  if (!(sixth <= o.rigid_mode_fraction) || !(seventh > o.rigid_mode_fraction)) {
    throw FemError(
        fmt::format("superelement {}: a free body must have exactly six rigid-body modes; the sixth and "
                    "seventh eigenvalues are {:.3e} and {:.3e} of the largest (limit {:.1e})",
                    s.name, sixth, seventh, o.rigid_mode_fraction));
  }
}

Superelement condense_to_superelement(const Model& model, std::span<const NodeId> boundary, const std::string& name,
                                      const SuperelementOptions& o, SuperelementReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  if (boundary.empty()) throw InputError(fmt::format("superelement {}: no boundary nodes", name));
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    model.check_node(boundary[i], "condense_to_superelement");
    for (std::size_t j = 0; j < i; ++j)
      if (boundary[i] == boundary[j])
        throw InputError(fmt::format("superelement {}: boundary node {} given twice", name, boundary[i]));
  }
  Superelement s;
  s.name = name;
  for (NodeId n : boundary) {
    s.boundary_positions.push_back(model.node(n).position);
    s.boundary_num_dofs.push_back(model.node(n).num_dofs);
  }
  const std::vector<int> off = offsets(s.boundary_num_dofs);
  const int nb = off.back();
  bool grounded = !model.supports().empty();
  for (const SpringElement& sp : model.springs()) grounded = grounded || sp.b == SpringElement::kGround;
  s.free = !grounded;
  const Vec3 origin = centroid(s.boundary_positions);
  if (s.free) s.anchor_dofs = choose_anchor(name, s.boundary_positions, s.boundary_num_dofs, origin);
  for (int i = 0; i < nb; ++i)
    if (std::find(s.anchor_dofs.begin(), s.anchor_dofs.end(), i) == s.anchor_dofs.end()) s.loaded_dofs.push_back(i);
  if (s.loaded_dofs.empty()) {
    throw InputError(
        fmt::format("superelement {}: every boundary DOF anchors the free body; nothing is left to "
                    "carry stiffness",
                    name));
  }
  // Boundary DOF index -> (node, component).
  auto locate = [&](int dof) {
    const auto it = std::upper_bound(off.begin(), off.end(), dof) - 1;
    const auto node = static_cast<std::size_t>(it - off.begin());
    return std::pair{boundary[node], dof - *it};
  };
  Model held = model;
  for (int a : s.anchor_dofs) {
    const auto [node, c] = locate(a);
    held.add_support(node, static_cast<DofMask>(1u << c));
  }
  StaticAnalysis analysis(held, o.analysis);
  std::vector<LoadCase> cases;
  cases.reserve(s.loaded_dofs.size());
  for (int f : s.loaded_dofs) {
    const auto [node, c] = locate(f);
    Vector6 w = Vector6::Zero();
    w[c] = 1.0;
    cases.push_back({fmt::format("unit {} at node {}", dof_name(c), node), {{node, w}}});
  }
  const StaticSolution sol = analysis.solve(cases);
  const auto nf = static_cast<Eigen::Index>(s.loaded_dofs.size());
  Eigen::MatrixXd cff(nf, nf);
  for (Eigen::Index i = 0; i < nf; ++i) {
    const auto [node, c] = locate(s.loaded_dofs[static_cast<std::size_t>(i)]);
    cff.row(i) = sol.displacements.row(analysis.dofs().dof(node, c));
  }
  const Eigen::MatrixXd csym = 0.5 * (cff + cff.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(csym);
  if (llt.info() != Eigen::Success) {
    throw FemError(fmt::format("superelement {}: the compliance on the boundary is not positive definite", name));
  }
  const Eigen::MatrixXd kc = llt.solve(Eigen::MatrixXd::Identity(nf, nf));
  // H = [-R_f R_s^-1 | I] scattered into boundary order; without an anchor H = I.
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nf, nb);
  for (Eigen::Index i = 0; i < nf; ++i) h(i, s.loaded_dofs[static_cast<std::size_t>(i)]) = 1.0;
  if (s.free) {
    const Eigen::MatrixXd r = rigid_modes(s.boundary_positions, s.boundary_num_dofs, origin);
    Matrix6 rs;
    for (int i = 0; i < 6; ++i) rs.row(i) = r.row(s.anchor_dofs[static_cast<std::size_t>(i)]);
    Eigen::MatrixXd rf(nf, 6);
    for (Eigen::Index i = 0; i < nf; ++i) rf.row(i) = r.row(s.loaded_dofs[static_cast<std::size_t>(i)]);
    const Eigen::MatrixXd g = -rf * rs.inverse();
    for (int j = 0; j < 6; ++j) h.col(s.anchor_dofs[static_cast<std::size_t>(j)]) = g.col(j);
  }
  s.stiffness = h.transpose() * kc * h;
  SuperelementReport local;
  SuperelementReport& rep = report != nullptr ? *report : local;
  check_superelement(s, o, &rep);
  s.stiffness = 0.5 * (s.stiffness + s.stiffness.transpose()).eval();
  s.recovery = sol.displacements * kc;
  s.boundary_model_nodes.assign(boundary.begin(), boundary.end());
  s.model_solids = held.solids();
  s.model_materials = held.solid_materials();
  for (const Node& n : held.nodes()) {
    s.model_positions.push_back(n.position);
    s.model_num_dofs.push_back(n.num_dofs);
  }
  rep.model_dofs = analysis.dofs().size();
  rep.max_backward_error = *std::max_element(sol.backward_error.begin(), sol.backward_error.end());
  rep.seconds = core::seconds_since(t0);
  return s;
}

Eigen::MatrixXd rotate_row_blocks(const Mat3& q, const Eigen::MatrixXd& u) {
  Eigen::MatrixXd out(u.rows(), u.cols());
  for (Eigen::Index i = 0; i < u.rows(); i += 3) out.middleRows<3>(i) = q * u.middleRows<3>(i);
  return out;
}

Eigen::MatrixXd boundary_motion_in_body_frame(const SuperelementInstance& s, const DofMap& dofs,
                                              const Eigen::MatrixXd& u) {
  Eigen::MatrixXd ub(s.body->num_boundary_dofs(), u.cols());
  Eigen::Index row = 0;
  for (const NodeId n : s.nodes)
    for (int c = 0; c < dofs.num_dofs(n); ++c) ub.row(row++) = u.row(dofs.dof(n, c));
  return rotate_row_blocks(s.rotation.transpose(), ub);
}

Eigen::MatrixXd recover_interior(const Superelement& s, const Eigen::MatrixXd& ub) {
  if (ub.rows() != s.num_boundary_dofs()) {
    throw InputError(fmt::format("superelement {}: recovery needs {} boundary DOFs, got {}", s.name,
                                 s.num_boundary_dofs(), ub.rows()));
  }
  const auto nf = static_cast<Eigen::Index>(s.loaded_dofs.size());
  Eigen::MatrixXd delta(nf, ub.cols());
  for (Eigen::Index i = 0; i < nf; ++i) delta.row(i) = ub.row(s.loaded_dofs[static_cast<std::size_t>(i)]);
  if (!s.free) return s.recovery * delta;
  const Vec3 origin = centroid(s.boundary_positions);
  const Eigen::MatrixXd r = rigid_modes(s.boundary_positions, s.boundary_num_dofs, origin);
  Matrix6 rs;
  Eigen::MatrixXd us(6, ub.cols());
  for (int i = 0; i < 6; ++i) {
    rs.row(i) = r.row(s.anchor_dofs[static_cast<std::size_t>(i)]);
    us.row(i) = ub.row(s.anchor_dofs[static_cast<std::size_t>(i)]);
  }
  const Eigen::MatrixXd alpha = rs.partialPivLu().solve(us);
  for (Eigen::Index i = 0; i < nf; ++i) delta.row(i) -= r.row(s.loaded_dofs[static_cast<std::size_t>(i)]) * alpha;
  return rigid_modes(s.model_positions, s.model_num_dofs, origin) * alpha + s.recovery * delta;
}

}  // namespace pkm::fem
