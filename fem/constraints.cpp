#include "fem/constraints.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <string>

#include "fem/error.hpp"

namespace pkm::fem {
namespace {

struct Term {
  std::int64_t dof;
  double coef;
};

// `origin` indexes Builder::origins_ (formatted lazily, only for error messages).
struct Definition {
  std::vector<Term> terms;
  double constant = 0.0;
  int origin = -1;
};

struct Origin {
  enum class Kind : std::uint8_t { Support, RigidLink, Joint, RigidCoupling, DistributingCoupling } kind;
  int index;
  NodeId a, b;
};

enum class State : std::uint8_t { Independent, Defined, Resolving, Resolved };

class Builder {
 public:
  Builder(const Model& m, const DofMap& d) : model_(m), dofs_(d) {
    const auto n = static_cast<std::size_t>(d.size());
    defs_.resize(n);
    state_.assign(n, State::Independent);
  }

  int add_origin(Origin::Kind kind, int index, NodeId a, NodeId b) {
    origins_.push_back({kind, index, a, b});
    return static_cast<int>(origins_.size() - 1);
  }
  std::string describe(int origin) const {
    if (origin < 0) return "?";
    const Origin& o = origins_[static_cast<std::size_t>(origin)];
    switch (o.kind) {
      case Origin::Kind::Support:
        return fmt::format("a support on node {}", o.a);
      case Origin::Kind::RigidLink:
        return fmt::format("rigid link {} ({} -> {})", o.index, o.a, o.b);
      case Origin::Kind::Joint:
        return fmt::format("joint {} ({} -> {})", o.index, o.a, o.b);
      case Origin::Kind::RigidCoupling:
        return fmt::format("rigid coupling {} (reference {})", o.index, o.a);
      case Origin::Kind::DistributingCoupling:
        return fmt::format("distributing coupling {} (reference {})", o.index, o.a);
    }
    return "?";
  }

  std::string dof_label(std::int64_t dof) const {
    const auto [node, c] = dofs_.node_of(dof);
    return fmt::format("{} of node {}", dof_name(c), node);
  }

  // A DOF that is already a slave is not eliminated twice: the two definitions give the
  // equation def_first(u) - def_second(u) = 0, kept for combine() (general multipoint
  // constraint), which eliminates one of its independent DOFs instead.
  void define(std::int64_t slave, Definition def) {
    auto& st = state_[static_cast<std::size_t>(slave)];
    if (st != State::Independent) {
      equations_.push_back({slave, defs_[static_cast<std::size_t>(slave)].origin, std::move(def)});
      return;
    }
    st = State::Defined;
    defs_[static_cast<std::size_t>(slave)] = std::move(def);
  }

  void supports() {
    int index = 0;
    for (const Support& s : model_.supports()) {
      const int origin = add_origin(Origin::Kind::Support, index++, s.node, s.node);
      for (int c = 0; c < 6; ++c) {
        if ((s.mask >> c) & 1u) define(dofs_.dof(s.node, c), {{}, s.values[c], origin});
      }
    }
  }

  // Slave follows master rigidly: u_s = u_m - skew(r) theta_m, theta_s = theta_m.
  void rigid(NodeId master, NodeId slave, int origin) {
    const Node& m = model_.node(master);
    const Node& s = model_.node(slave);
    const Vec3 r = s.position - m.position;
    if (m.num_dofs == 3 && (r.norm() > 0.0 || s.num_dofs == 6)) {
      throw ConstraintError(
          fmt::format("{}: master node {} has 3 DOFs but the link needs its rotations (arm {} m, slave DOFs {})",
                      describe(origin), master, r.norm(), s.num_dofs));
    }
    const Mat3 sk = skew(r);
    for (int k = 0; k < 3; ++k) {
      Definition d{{{dofs_.dof(master, k), 1.0}}, 0.0, origin};
      if (m.num_dofs == 6) {
        for (int j = 0; j < 3; ++j) {
          if (sk(k, j) != 0.0) d.terms.push_back({dofs_.dof(master, 3 + j), -sk(k, j)});
        }
      }
      define(dofs_.dof(slave, k), std::move(d));
    }
    if (s.num_dofs == 6) {
      for (int k = 0; k < 3; ++k) define(dofs_.dof(slave, 3 + k), {{{dofs_.dof(master, 3 + k), 1.0}}, 0.0, origin});
    }
  }

  // Coupled local components (rows e_k^T of the frame) of a 3-vector block at `base`.
  void joint_block(NodeId master, NodeId slave, const Mat3& frame, unsigned bits, int base, int origin) {
    std::vector<int> ks;
    for (int k = 0; k < 3; ++k)
      if ((bits >> k) & 1u) ks.push_back(k);
    const int m = static_cast<int>(ks.size());
    if (m == 0) return;
    Eigen::MatrixXd e(m, 3);
    for (int i = 0; i < m; ++i) e.row(i) = frame.col(ks[static_cast<std::size_t>(i)]).transpose();
    // Choose the m global components of the slave with the best-conditioned block.
    std::vector<int> best;
    double best_det = -1.0;
    for (int mask = 1; mask < 8; ++mask) {
      if (__builtin_popcount(static_cast<unsigned>(mask)) != m) continue;
      std::vector<int> sel;
      for (int j = 0; j < 3; ++j)
        if ((mask >> j) & 1) sel.push_back(j);
      Eigen::MatrixXd es(m, m);
      for (int j = 0; j < m; ++j) es.col(j) = e.col(sel[static_cast<std::size_t>(j)]);
      const double det = std::abs(es.determinant());
      if (det > best_det + 1e-12) {
        best_det = det;
        best = sel;
      }
    }
    std::vector<int> free;
    for (int j = 0; j < 3; ++j)
      if (std::find(best.begin(), best.end(), j) == best.end()) free.push_back(j);
    Eigen::MatrixXd es(m, m);
    for (int j = 0; j < m; ++j) es.col(j) = e.col(best[static_cast<std::size_t>(j)]);
    const Eigen::MatrixXd inv = es.inverse();
    const Eigen::MatrixXd on_master = inv * e;  // m x 3
    for (int p = 0; p < m; ++p) {
      Definition d{{}, 0.0, origin};
      for (int j = 0; j < 3; ++j) {
        if (std::abs(on_master(p, j)) > 1e-15) d.terms.push_back({dofs_.dof(master, base + j), on_master(p, j)});
      }
      for (int f : free) {
        Eigen::VectorXd ef = e.col(f);
        const double c = -(inv.row(p) * ef)(0);
        if (std::abs(c) > 1e-15) d.terms.push_back({dofs_.dof(slave, base + f), c});
      }
      define(dofs_.dof(slave, base + best[static_cast<std::size_t>(p)]), std::move(d));
    }
  }

  void couplings() {
    int index = 0;
    for (const Coupling& c : model_.couplings()) {
      if (c.kind == Coupling::Kind::RigidLink) {
        rigid(c.master, c.slave, add_origin(Origin::Kind::RigidLink, index, c.master, c.slave));
      } else {
        const int origin = add_origin(Origin::Kind::Joint, index, c.master, c.slave);
        joint_block(c.master, c.slave, c.frame, c.coupled & 7u, 0, origin);
        joint_block(c.master, c.slave, c.frame, (c.coupled >> 3) & 7u, 3, origin);
      }
      ++index;
    }
    index = 0;
    for (const NodeSetCoupling& c : model_.node_set_couplings()) {
      if (c.kind == NodeSetCoupling::Kind::Rigid) {
        const int origin = add_origin(Origin::Kind::RigidCoupling, index, c.reference, c.reference);
        for (NodeId n : c.nodes) rigid(c.reference, n, origin);
      } else {
        distributing(c, add_origin(Origin::Kind::DistributingCoupling, index, c.reference, c.reference));
      }
      ++index;
    }
  }

  // RBE3-like: u_ref = ubar + theta x (x_ref - xbar), theta = J^-1 sum w_i r_i x u_i.
  void distributing(const NodeSetCoupling& c, int origin) {
    const std::size_t n = c.nodes.size();
    std::vector<double> w(n, 1.0);
    if (!c.weights.empty()) w = c.weights;
    double wsum = 0.0;
    Vec3 xbar = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      wsum += w[i];
      xbar += w[i] * model_.node(c.nodes[i]).position;
    }
    xbar /= wsum;
    Mat3 jm = Mat3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 r = model_.node(c.nodes[i]).position - xbar;
      jm += w[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    Eigen::FullPivLU<Mat3> lu(jm);
    if (lu.rank() < 3 || lu.rcond() < 1e-12) {
      throw ConstraintError(fmt::format("{}: the {} nodes are collinear (rotation undefined)", describe(origin), n));
    }
    const Mat3 jinv = lu.inverse();
    const Mat3 skd = skew(model_.node(c.reference).position - xbar);
    std::array<Definition, 6> defs;
    for (auto& d : defs) d.origin = origin;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 r = model_.node(c.nodes[i]).position - xbar;
      const Mat3 a_theta = jinv * (w[i] * skew(r));
      const Mat3 a_u = (w[i] / wsum) * Mat3::Identity() - skd * a_theta;
      for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 3; ++j) {
          const std::int64_t dof = dofs_.dof(c.nodes[i], j);
          if (a_u(k, j) != 0.0) defs[static_cast<std::size_t>(k)].terms.push_back({dof, a_u(k, j)});
          if (a_theta(k, j) != 0.0) defs[static_cast<std::size_t>(3 + k)].terms.push_back({dof, a_theta(k, j)});
        }
      }
    }
    for (int k = 0; k < 6; ++k) define(dofs_.dof(c.reference, k), std::move(defs[static_cast<std::size_t>(k)]));
  }

  // Substitutes chains: afterwards defs_[i] of every slave refers to independent DOFs only.
  void resolve(std::int64_t i) {
    auto& st = state_[static_cast<std::size_t>(i)];
    if (st == State::Resolved || st == State::Independent) return;
    if (st == State::Resolving) {
      throw ConstraintError(fmt::format("constraint cycle through DOF {} ({})", dof_label(i),
                                        describe(defs_[static_cast<std::size_t>(i)].origin)));
    }
    st = State::Resolving;
    Definition& d = defs_[static_cast<std::size_t>(i)];
    std::vector<Term> out;
    double constant = d.constant;
    const std::vector<Term> terms = d.terms;
    for (const Term& t : terms) {
      const auto tj = static_cast<std::size_t>(t.dof);
      if (state_[tj] == State::Independent) {
        out.push_back(t);
        continue;
      }
      resolve(t.dof);
      const Definition& sub = defs_[tj];
      constant += t.coef * sub.constant;
      for (const Term& s : sub.terms) out.push_back({s.dof, t.coef * s.coef});
    }
    d.terms = merged(std::move(out));
    d.constant = constant;
    st = State::Resolved;
  }

  // Sorted by DOF, equal DOFs summed, zero coefficients dropped.
  static std::vector<Term> merged(std::vector<Term> out) {
    std::sort(out.begin(), out.end(), [](const Term& a, const Term& b) { return a.dof < b.dof; });
    std::vector<Term> m;
    for (const Term& t : out) {
      if (!m.empty() && m.back().dof == t.dof) {
        m.back().coef += t.coef;
      } else {
        m.push_back(t);
      }
    }
    std::erase_if(m, [](const Term& t) { return t.coef == 0.0; });
    return m;
  }

  // coef * (definition d with every slave replaced by its resolved definition) into out.
  void substitute_into(const Definition& d, double coef, std::vector<Term>& out, double& constant) const {
    constant += coef * d.constant;
    for (const Term& t : d.terms) {
      const auto tj = static_cast<std::size_t>(t.dof);
      if (state_[tj] == State::Independent) {
        out.push_back({t.dof, coef * t.coef});
      } else {
        const Definition& sub = defs_[tj];
        constant += coef * t.coef * sub.constant;
        for (const Term& s : sub.terms) out.push_back({s.dof, coef * t.coef * s.coef});
      }
    }
  }

  // General multipoint constraints, after resolve(): each equation first(u) - second(u) = 0,
  // written in the independent DOFs, eliminates its independent DOF of largest |coefficient|
  // (partial pivoting): u_p = -(sum_{j != p} a_j u_j + c) / a_p, substituted into every
  // definition that uses u_p, so all definitions stay in independent DOFs. An equation that
  // vanishes is redundant (e.g. a DOF fixed twice to the same value); one that leaves only
  // a non-zero constant is contradictory and throws.
  void combine() {
    for (const Equation& eq : equations_) {
      std::vector<Term> terms;
      double constant = 0.0;
      const Definition& first = defs_[static_cast<std::size_t>(eq.dof)];
      substitute_into(first, 1.0, terms, constant);
      substitute_into(eq.second, -1.0, terms, constant);
      terms = merged(std::move(terms));
      double largest = 0.0;
      for (const Term& t : terms) largest = std::max(largest, std::abs(t.coef));
      // Round-off of the substitutions: coefficients below 1e-12 of the largest are zero.
      std::erase_if(terms, [&](const Term& t) { return std::abs(t.coef) <= 1e-12 * largest; });
      if (terms.empty()) {
        const double scale = std::max({std::abs(first.constant), std::abs(eq.second.constant), 1e-300});
        if (std::abs(constant) > 1e-12 * scale && std::abs(constant) > 1e-300) {
          throw ConstraintError(fmt::format(
              "contradictory constraints on DOF {}: {} sets it to {:.6g} and {} to {:.6g}", dof_label(eq.dof),
              describe(eq.first_origin), first.constant, describe(eq.second.origin), eq.second.constant));
        }
        ++redundant_;
        continue;
      }
      const auto pivot = std::max_element(
          terms.begin(), terms.end(), [](const Term& a, const Term& b) { return std::abs(a.coef) < std::abs(b.coef); });
      const std::int64_t p = pivot->dof;
      const double ap = pivot->coef;
      Definition dp{{}, -constant / ap, eq.second.origin};
      for (const Term& t : terms)
        if (t.dof != p) dp.terms.push_back({t.dof, -t.coef / ap});
      for (std::size_t i = 0; i < defs_.size(); ++i) {
        if (state_[i] != State::Resolved) continue;
        Definition& d = defs_[i];
        const auto it = std::lower_bound(d.terms.begin(), d.terms.end(), p,
                                         [](const Term& t, std::int64_t dof) { return t.dof < dof; });
        if (it == d.terms.end() || it->dof != p) continue;
        const double c = it->coef;
        d.terms.erase(it);
        d.constant += c * dp.constant;
        for (const Term& t : dp.terms) d.terms.push_back({t.dof, c * t.coef});
        d.terms = merged(std::move(d.terms));
      }
      defs_[static_cast<std::size_t>(p)] = std::move(dp);
      state_[static_cast<std::size_t>(p)] = State::Resolved;
      ++combined_;
    }
  }

  struct Equation {
    std::int64_t dof;  ///< the DOF defined twice: defs_[dof] is the first definition
    int first_origin;
    Definition second;
  };

  const Model& model_;
  const DofMap& dofs_;
  std::vector<Definition> defs_;
  std::vector<State> state_;
  std::vector<Origin> origins_;
  std::vector<Equation> equations_;
  int combined_ = 0;
  int redundant_ = 0;
};

}  // namespace

ConstraintTransformation::ConstraintTransformation(const Model& model, const DofMap& dofs) {
  Builder b(model, dofs);
  b.supports();
  b.couplings();
  const std::int64_t n = dofs.size();
  for (std::int64_t i = 0; i < n; ++i) b.resolve(i);
  b.combine();
  combined_equations_ = b.combined_;
  redundant_equations_ = b.redundant_;

  std::vector<std::int32_t> reduced_of(static_cast<std::size_t>(n), -1);
  independent_.assign(static_cast<std::size_t>(n), 0);
  for (std::int64_t i = 0; i < n; ++i) {
    if (b.state_[static_cast<std::size_t>(i)] == State::Independent) {
      reduced_of[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(full_of_reduced_.size());
      full_of_reduced_.push_back(i);
      independent_[static_cast<std::size_t>(i)] = 1;
    }
  }
  row_ptr_.assign(static_cast<std::size_t>(n + 1), 0);
  offset_.assign(static_cast<std::size_t>(n), 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (independent_[si]) {
      col_.push_back(reduced_of[si]);
      val_.push_back(1.0);
    } else {
      const Definition& d = b.defs_[si];
      for (const Term& t : d.terms) {
        col_.push_back(reduced_of[static_cast<std::size_t>(t.dof)]);
        val_.push_back(t.coef);
      }
      offset_[si] = d.constant;
      if (d.constant != 0.0) has_offset_ = true;
    }
    row_ptr_[si + 1] = static_cast<std::int64_t>(col_.size());
  }
}

Eigen::MatrixXd ConstraintTransformation::expand(const Eigen::MatrixXd& reduced, bool with_offset) const {
  const std::int64_t n = num_full();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, reduced.cols());
  for (std::int64_t i = 0; i < n; ++i) {
    for (std::int64_t p = row_ptr_[i]; p < row_ptr_[i + 1]; ++p)
      out.row(i) += val_[static_cast<std::size_t>(p)] * reduced.row(col_[static_cast<std::size_t>(p)]);
    if (with_offset) out.row(i).array() += offset_[static_cast<std::size_t>(i)];
  }
  return out;
}

Eigen::MatrixXd ConstraintTransformation::restrict(const Eigen::MatrixXd& full) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(num_reduced(), full.cols());
  for (std::int64_t i = 0; i < num_full(); ++i) {
    for (std::int64_t p = row_ptr_[i]; p < row_ptr_[i + 1]; ++p)
      out.row(col_[static_cast<std::size_t>(p)]) += val_[static_cast<std::size_t>(p)] * full.row(i);
  }
  return out;
}

}  // namespace pkm::fem
