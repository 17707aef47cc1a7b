#include "fem/contact/contact_shape_derivative.hpp"

#include <fmt/format.h>

#include <array>
#include <map>

#include "fem/contact/contact_geometry.hpp"

namespace pkm::fem {

namespace {

using contact_geometry::kSubTriangles;

void check_sizes(const ContactProblem& problem, std::span<const char> active, const DofMap& dofs,
                 const Eigen::MatrixXd& phi) {
  if (active.size() != problem.paired_nodes().size() || phi.rows() != dofs.size())
    throw InputError(
        fmt::format("contact penalty shape derivative: {} active flags for {} paired nodes, fields of {} "
                    "rows for {} DOFs",
                    active.size(), problem.paired_nodes().size(), phi.rows(), dofs.size()));
}

// The row a . Phi (1 x m) of a paired node: n . (Phi_s - sum_k w_k Phi_k).
Eigen::RowVectorXd gap_row(const ContactNode& cn, const DofMap& dofs, const Eigen::MatrixXd& phi) {
  Eigen::RowVectorXd r = cn.normal.transpose() * phi.middleRows(dofs.dof(cn.node, 0), 3);
  for (std::size_t k = 0; k < 3; ++k)
    r -=
        cn.weights(static_cast<Eigen::Index>(k)) * cn.normal.transpose() * phi.middleRows(dofs.dof(cn.master[k], 0), 3);
  return r;
}

// A triangle's doubled area vector c = (x1 - x0) x (x2 - x0) and its rate dc when its corners
// move at v: dc = (v1 - v0) x (x2 - x0) + (x1 - x0) x (v2 - v0).
struct AreaVector {
  Vec3 c, dc;
};
AreaVector area_vector(const Model& model, std::span<const Vec3> v, const std::array<NodeId, 3>& n) {
  const Vec3& x0 = model.node(n[0]).position;
  const Vec3 e1 = model.node(n[1]).position - x0, e2 = model.node(n[2]).position - x0;
  const Vec3 v0 = v[static_cast<std::size_t>(n[0])];
  return {e1.cross(e2),
          (v[static_cast<std::size_t>(n[1])] - v0).cross(e2) + e1.cross(v[static_cast<std::size_t>(n[2])] - v0)};
}

// The rate of the slave nodes' tributary areas, per interface: d A_s = sum_T (1/3) d|T|.
std::vector<std::map<NodeId, double>> area_rates(const ContactProblem& problem, const Model& model,
                                                 std::span<const Vec3> v) {
  std::vector<std::map<NodeId, double>> out;
  for (const PairedInterface& in : problem.interfaces()) {
    std::map<NodeId, double> rate;
    for (const SurfaceFace& f : in.slave_faces) {
      for (const auto& st : kSubTriangles) {
        std::array<NodeId, 3> n{};
        for (std::size_t k = 0; k < 3; ++k) n[k] = f[static_cast<std::size_t>(st[k])];
        const auto [c, dc] = area_vector(model, v, n);
        const double d_area = 0.5 * c.normalized().dot(dc);
        for (const NodeId k : n) rate[k] += d_area / 3.0;
      }
    }
    out.push_back(std::move(rate));
  }
  return out;
}

// The rate of a paired node's normal (the header's formula, the axis as the pairing applied it).
Vec3 normal_rate(const ContactNode& cn, const Model& model, std::span<const Vec3> v, const Vec3& normal_axis) {
  const auto [c, dc] = area_vector(model, v, cn.master);
  const Vec3 nf = c.normalized();
  const Vec3 dnf = (dc - nf * nf.dot(dc)) / c.norm();
  if (normal_axis.isZero()) return dnf;
  // As the pairing: a facet normal along the axis keeps its own.
  const Vec3 axis = normal_axis.normalized();
  const Vec3 across = nf - nf.dot(axis) * axis;
  if (!(across.norm() > 1e-6)) return dnf;
  const Vec3 d_across = dnf - dnf.dot(axis) * axis;
  return (d_across - cn.normal * cn.normal.dot(d_across)) / across.norm();
}

}  // namespace

Eigen::MatrixXd contact_penalty_shape_derivative(const ContactProblem& problem, const Model& model, const DofMap& dofs,
                                                 std::span<const char> active, const Eigen::MatrixXd& phi,
                                                 std::span<const Vec3> velocity) {
  check_sizes(problem, active, dofs, phi);
  if (velocity.size() != model.nodes().size())
    throw InputError(fmt::format("contact penalty shape derivative: {} velocities for {} nodes", velocity.size(),
                                 model.nodes().size()));
  const double eps = problem.penalty_n_per_m3();
  const std::vector<std::map<NodeId, double>> d_area = area_rates(problem, model, velocity);
  const auto pos = [&](NodeId n) -> const Vec3& { return model.node(n).position; };
  const auto vel = [&](NodeId n) -> const Vec3& { return velocity[static_cast<std::size_t>(n)]; };
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(phi.cols(), phi.cols());
  const std::vector<ContactNode>& nodes = problem.paired_nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (active[i] == 0) continue;
    const ContactNode& cn = nodes[i];
    const auto interface = static_cast<std::size_t>(cn.interface);
    const Vec3 dn = normal_rate(cn, model, velocity, problem.interfaces()[interface].normal_axis);
    const auto& t = cn.master;
    const Vec3 dw = contact_geometry::closest_on_triangle_rate(pos(cn.node), pos(t[0]), pos(t[1]), pos(t[2]),
                                                               vel(cn.node), vel(t[0]), vel(t[1]), vel(t[2]));
    const Eigen::RowVectorXd r = gap_row(cn, dofs, phi);
    Eigen::RowVectorXd dr = dn.transpose() * phi.middleRows(dofs.dof(cn.node, 0), 3);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      const Vec3 d_weighted_normal = dw(kk) * cn.normal + cn.weights(kk) * dn;
      dr -= d_weighted_normal.transpose() * phi.middleRows(dofs.dof(t[k], 0), 3);
    }
    const double da = d_area[interface].at(cn.node);
    const Eigen::MatrixXd rr = r.transpose() * r;
    const Eigen::MatrixXd rdr = r.transpose() * dr;
    out += eps * (da * rr + cn.area_m2 * (rdr + rdr.transpose()));
  }
  return out;
}

Eigen::MatrixXd contact_penalty_nodal_forces(const ContactProblem& problem, const DofMap& dofs,
                                             std::span<const char> active, const Eigen::MatrixXd& phi) {
  check_sizes(problem, active, dofs, phi);
  const double eps = problem.penalty_n_per_m3();
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(phi.rows(), phi.cols());
  const std::vector<ContactNode>& nodes = problem.paired_nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (active[i] == 0) continue;
    const ContactNode& cn = nodes[i];
    const Eigen::RowVectorXd w = eps * cn.area_m2 * gap_row(cn, dofs, phi);
    f.middleRows(dofs.dof(cn.node, 0), 3) += cn.normal * w;
    for (std::size_t k = 0; k < 3; ++k)
      f.middleRows(dofs.dof(cn.master[k], 0), 3) -= cn.weights(static_cast<Eigen::Index>(k)) * cn.normal * w;
  }
  return f;
}

}  // namespace pkm::fem
