#include "fem/static_analysis.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>

#include "fem/error.hpp"

namespace pkm::fem {

void validate(const AnalysisOptions& o) {
  validate(o.solver);
  if (!(o.max_backward_error > 0.0)) {
    throw InputError(fmt::format("AnalysisOptions: max_backward_error must be > 0, got {}", o.max_backward_error));
  }
  if (!(o.max_element_asymmetry > 0.0)) {
    throw InputError(
        fmt::format("AnalysisOptions: max_element_asymmetry must be > 0, got {}", o.max_element_asymmetry));
  }
}

StaticAnalysis::StaticAnalysis(const Model& model, const AnalysisOptions& options)
    : model_(model), options_(options), dofs_(model) {
  validate(options_);
  t_ = std::make_unique<ConstraintTransformation>(model_, dofs_);
  pattern_ = std::make_unique<ReducedPattern>(model_, dofs_, *t_);
  k_ = pattern_->make_matrix();
  solver_ = make_linear_solver(options_.solver);
  set_groups();
  assemble_and_factorize();
}

void StaticAnalysis::set_groups() {
  std::vector<int> groups(static_cast<std::size_t>(t_->num_reduced()));
  for (std::int64_t r = 0; r < t_->num_reduced(); ++r)
    groups[static_cast<std::size_t>(r)] = dofs_.node_of(t_->full_of_reduced(r)).first;
  solver_->set_column_groups(std::move(groups));
}

void StaticAnalysis::update() {
  auto t = std::make_unique<ConstraintTransformation>(model_, dofs_);
  if (!t->same_structure(*t_)) {
    pattern_ = std::make_unique<ReducedPattern>(model_, dofs_, *t);
    k_ = pattern_->make_matrix();
    solver_ = make_linear_solver(options_.solver);
    t_ = std::move(t);
    set_groups();
  } else {
    t_ = std::move(t);
  }
  assemble_and_factorize();
}

std::string StaticAnalysis::describe_reduced_dof(std::int64_t r) const {
  if (r < 0 || r >= t_->num_reduced()) return fmt::format("reduced DOF {}", r);
  const auto [node, c] = dofs_.node_of(t_->full_of_reduced(r));
  const Vec3& p = model_.node(node).position;
  return fmt::format("{} of node {} at ({:.6g}, {:.6g}, {:.6g}) m", dof_name(c), node, p.x(), p.y(), p.z());
}

void StaticAnalysis::assemble_and_factorize() {
  assembly_ = assemble(model_, dofs_, *t_, *pattern_, k_);
  if (assembly_.max_element_asymmetry > options_.max_element_asymmetry) {
    throw FemError(fmt::format("assembly: an element matrix is asymmetric ({:.3e} > {:.1e})",
                               assembly_.max_element_asymmetry, options_.max_element_asymmetry));
  }
  if (k_.rows() == 0) throw InputError("analysis: every DOF is constrained; nothing to solve");
  // A DOF without any stiffness is the commonest singular model: name it before factorizing.
  for (Eigen::Index j = 0; j < k_.cols(); ++j) {
    const int last = k_.outerIndexPtr()[j + 1] - 1;
    const double d = (last >= k_.outerIndexPtr()[j] && k_.innerIndexPtr()[last] == j) ? k_.valuePtr()[last] : 0.0;
    if (!(d > 0.0)) {
      throw SolverError(fmt::format("stiffness matrix is singular: {} has no stiffness (diagonal {}); "
                                    "add a support, an element or a coupling there",
                                    describe_reduced_dof(j), d),
                        j);
    }
  }
  // ||K_r||_inf of the symmetric matrix from its upper triangle.
  std::vector<double> row_sums(static_cast<std::size_t>(k_.rows()), 0.0);
  for (Eigen::Index j = 0; j < k_.cols(); ++j) {
    for (SparseMatrix::InnerIterator it(k_, j); it; ++it) {
      row_sums[static_cast<std::size_t>(it.row())] += std::abs(it.value());
      if (it.row() != j) row_sums[static_cast<std::size_t>(j)] += std::abs(it.value());
    }
  }
  k_norm_inf_ = *std::max_element(row_sums.begin(), row_sums.end());
  try {
    solver_->factorize(k_);
  } catch (const SolverError& e) {
    if (e.column() < 0) throw;
    throw SolverError(fmt::format("{}; that is {} (a mechanism or a missing support near it)", e.what(),
                                  describe_reduced_dof(e.column())),
                      e.column());
  }
}

Eigen::MatrixXd StaticAnalysis::load_matrix(std::span<const LoadCase> cases) const {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(dofs_.size(), static_cast<Eigen::Index>(cases.size()));
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (const NodalLoad& l : cases[c].loads) {
      model_.check_node(l.node, "load case");
      const int nd = dofs_.num_dofs(l.node);
      if (nd == 3 && l.load.tail<3>().squaredNorm() > 0.0) {
        throw InputError(fmt::format("load case '{}': moment on 3-DOF node {}", cases[c].name, l.node));
      }
      for (int k = 0; k < nd; ++k) f(dofs_.dof(l.node, k), static_cast<Eigen::Index>(c)) += l.load[k];
    }
  }
  return f;
}

StaticSolution StaticAnalysis::solve(std::span<const LoadCase> cases) {
  const Eigen::MatrixXd f = load_matrix(cases);
  const auto nc = f.cols();
  Eigen::MatrixXd f_eff = f;
  if (t_->has_offset()) {
    Eigen::MatrixXd g(dofs_.size(), nc);
    for (Eigen::Index i = 0; i < g.rows(); ++i) g.row(i).setConstant(t_->offset(i));
    f_eff -= internal_forces(model_, dofs_, g);
  }
  const Eigen::MatrixXd fr = t_->restrict(f_eff);
  const Eigen::MatrixXd ur = solver_->solve(fr);
  const Eigen::MatrixXd res = symmetric_multiply(k_, ur) - fr;
  StaticSolution s;
  s.displacements = t_->expand(ur, true);
  const Eigen::MatrixXd fint = internal_forces(model_, dofs_, s.displacements);
  s.reactions = fint - f;
  for (Eigen::Index c = 0; c < nc; ++c) {
    const double fn = fr.col(c).norm();
    const double rel = fn > 0.0 ? res.col(c).norm() / fn : res.col(c).norm();
    const double eta = backward_error(res.col(c), ur.col(c), fr.col(c));
    s.relative_residual.push_back(rel);
    s.backward_error.push_back(eta);
    s.strain_energy.push_back(0.5 * s.displacements.col(c).dot(fint.col(c)));
    if (!(eta <= options_.max_backward_error)) {
      throw SolverError(
          fmt::format("load case {} ('{}'): backward error {:.3e} exceeds {:.1e} (relative residual {:.3e})", c,
                      cases[static_cast<std::size_t>(c)].name, eta, options_.max_backward_error, rel));
    }
  }
  return s;
}

double StaticAnalysis::backward_error(const Eigen::VectorXd& r, const Eigen::VectorXd& u,
                                      const Eigen::VectorXd& f) const {
  const double den = k_norm_inf_ * u.lpNorm<Eigen::Infinity>() + f.lpNorm<Eigen::Infinity>();
  return den > 0.0 ? r.lpNorm<Eigen::Infinity>() / den : 0.0;
}

Vector6 StaticAnalysis::displacement(const StaticSolution& s, NodeId node, Eigen::Index c) const {
  model_.check_node(node, "displacement");
  Vector6 u = Vector6::Zero();
  for (int k = 0; k < dofs_.num_dofs(node); ++k) u[k] = s.displacements(dofs_.dof(node, k), c);
  return u;
}

Vector6 StaticAnalysis::reaction(const StaticSolution& s, NodeId node, Eigen::Index c) const {
  model_.check_node(node, "reaction");
  Vector6 r = Vector6::Zero();
  for (int k = 0; k < dofs_.num_dofs(node); ++k) r[k] = s.reactions(dofs_.dof(node, k), c);
  return r;
}

Condensation StaticAnalysis::condense(NodeId ref) {
  model_.check_node(ref, "condense");
  if (dofs_.num_dofs(ref) != 6) {
    throw InputError(fmt::format("condense: reference node {} has 3 DOFs, needs 6", ref));
  }
  // Unit loads at the reference DOFs in reduced form: f_r = T^T e_i; u_ref = T_ref u_r.
  Eigen::MatrixXd fr = Eigen::MatrixXd::Zero(t_->num_reduced(), 6);
  for (int i = 0; i < 6; ++i) {
    const std::int64_t d = dofs_.dof(ref, i);
    const auto cols = t_->columns(d);
    const auto coefs = t_->coefficients(d);
    for (std::size_t p = 0; p < cols.size(); ++p) fr(cols[p], i) += coefs[p];
  }
  const Eigen::MatrixXd ur = solver_->solve(fr);
  const Eigen::MatrixXd res = symmetric_multiply(k_, ur) - fr;
  Condensation out;
  out.reference = ref;
  for (int i = 0; i < 6; ++i) {
    const double fn = fr.col(i).norm();
    if (fn == 0.0) {
      throw InputError(
          fmt::format("condense: {} of reference node {} is constrained to ground; "
                      "its compliance is zero and the 6x6 stiffness is unbounded",
                      dof_name(i), ref));
    }
    out.max_relative_residual = std::max(out.max_relative_residual, res.col(i).norm() / fn);
    out.max_backward_error = std::max(out.max_backward_error, backward_error(res.col(i), ur.col(i), fr.col(i)));
    for (int j = 0; j < 6; ++j) {
      const std::int64_t d = dofs_.dof(ref, j);
      const auto cols = t_->columns(d);
      const auto coefs = t_->coefficients(d);
      double u = 0.0;
      for (std::size_t p = 0; p < cols.size(); ++p) u += coefs[p] * ur(cols[p], i);
      out.compliance(j, i) = u;
    }
  }
  if (!(out.max_backward_error <= options_.max_backward_error)) {
    throw SolverError(fmt::format("condense: backward error {:.3e} exceeds {:.1e}", out.max_backward_error,
                                  options_.max_backward_error));
  }
  out.symmetry_error = (out.compliance - out.compliance.transpose()).norm() / out.compliance.norm();
  Eigen::FullPivLU<Matrix6> lu(out.compliance);
  if (lu.rank() < 6) {
    throw InputError(fmt::format("condense: compliance at node {} is singular (rank {})", ref, lu.rank()));
  }
  out.stiffness = lu.inverse();
  return out;
}

}  // namespace pkm::fem
