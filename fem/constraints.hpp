#pragma once
// Constraint elimination by master-slave transformation.
//
// Every constraint of the model (supports, rigid links, joints, RBE2/RBE3 couplings) is
// written as explicit slave DOFs: u_s = sum_m c_sm u_m + g_s. Chains are substituted
// until every slave is expressed in independent DOFs only, giving
//     u_full = T u_reduced + g,
// with one column of T per independent DOF. The reduced stiffness T^T K T of an SPD-on-
// the-constrained-space K stays symmetric positive definite; the reduced load is
// T^T (f - K g).
// Joint couplings in a rotated frame pick, by the largest |det|, which global components
// of the slave node to eliminate, so any orthonormal frame works.
// A DOF that two constraints define (e.g. an RBE3 reference node that a joint also makes
// the slave of another node) gives a general multipoint constraint first(u) = second(u):
// after the chains are substituted it eliminates its independent DOF of largest
// |coefficient| (partial pivoting), which is then substituted into every definition. A
// redundant equation (the same value twice) is dropped and counted.
// Errors (ConstraintError): contradictory constraints (a DOF set to two different values),
// a dependency cycle, a 3-DOF master for a rigid arm of non-zero length, collinear RBE3
// nodes.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "fem/model.hpp"

namespace pkm::fem {

class ConstraintTransformation {
 public:
  ConstraintTransformation(const Model& model, const DofMap& dofs);

  [[nodiscard]] std::int64_t num_full() const { return static_cast<std::int64_t>(offset_.size()); }
  [[nodiscard]] std::int64_t num_reduced() const { return static_cast<std::int64_t>(full_of_reduced_.size()); }
  /// Row i of T: reduced columns and coefficients (one entry, 1.0, for an independent DOF;
  /// none for a fixed one).
  [[nodiscard]] std::span<const std::int32_t> columns(std::int64_t i) const {
    return {col_.data() + row_ptr_[i], col_.data() + row_ptr_[i + 1]};
  }
  [[nodiscard]] std::span<const double> coefficients(std::int64_t i) const {
    return {val_.data() + row_ptr_[i], val_.data() + row_ptr_[i + 1]};
  }
  /// True if row i is the identity row of an independent DOF.
  [[nodiscard]] bool is_independent(std::int64_t i) const { return independent_[i] != 0; }
  [[nodiscard]] double offset(std::int64_t i) const { return offset_[i]; }
  [[nodiscard]] bool has_offset() const { return has_offset_; }
  [[nodiscard]] std::int64_t full_of_reduced(std::int64_t r) const { return full_of_reduced_[r]; }
  /// Multipoint equations from DOFs defined twice: eliminated (combined) and dropped as
  /// redundant.
  [[nodiscard]] int combined_equations() const { return combined_equations_; }
  [[nodiscard]] int redundant_equations() const { return redundant_equations_; }

  /// u_full = T u_reduced (+ g if with_offset); columns are load cases.
  [[nodiscard]] Eigen::MatrixXd expand(const Eigen::MatrixXd& reduced, bool with_offset) const;
  /// T^T f_full.
  [[nodiscard]] Eigen::MatrixXd restrict(const Eigen::MatrixXd& full) const;
  /// Same rows/columns structure (values may differ): the sparsity pattern can be reused.
  [[nodiscard]] bool same_structure(const ConstraintTransformation& other) const {
    return row_ptr_ == other.row_ptr_ && col_ == other.col_;
  }

 private:
  std::vector<std::int64_t> row_ptr_;
  std::vector<std::int32_t> col_;
  std::vector<double> val_;
  std::vector<double> offset_;
  std::vector<std::uint8_t> independent_;
  std::vector<std::int64_t> full_of_reduced_;
  bool has_offset_ = false;
  int combined_equations_ = 0;
  int redundant_equations_ = 0;
};

}  // namespace pkm::fem
