#pragma once
// Sparse assembly of the reduced stiffness T^T K T directly from element matrices.
//
// The sparsity pattern (upper triangle, compressed sparse column) is computed once from
// the element connectivity and the constraint transformation; assemble() then only writes
// values into that fixed pattern (binary search per column), so a sweep over poses
// reassembles without re-sorting. Element DOFs whose T rows are identity rows are
// scattered directly; elements touching constrained DOFs go through the small dense
// product T_e^T K_e T_e.
#include <cstdint>
#include <vector>

#include <Eigen/SparseCore>

#include "fem/constraints.hpp"
#include "fem/model.hpp"

namespace pkm::fem {

/// Upper triangle of a symmetric matrix, CSC with sorted row indices.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct AssemblyReport {
  double max_element_asymmetry = 0.0;  ///< max_e ||K_e - K_e^T||_max / ||K_e||_max
  std::int64_t num_elements = 0;
};

class ReducedPattern {
 public:
  static constexpr std::int64_t kMaxScatterEntries = 8'000'000;
  ReducedPattern(const Model& model, const DofMap& dofs, const ConstraintTransformation& t);
  /// A zero-valued matrix with the pattern.
  [[nodiscard]] SparseMatrix make_matrix() const;
  [[nodiscard]] std::int64_t size() const { return n_; }
  [[nodiscard]] std::int64_t nonzeros() const { return static_cast<std::int64_t>(rows_.size()); }

 private:
  friend AssemblyReport assemble(const Model&, const DofMap&, const ConstraintTransformation&, const ReducedPattern&,
                                 SparseMatrix&);
  std::int64_t n_ = 0;
  std::vector<int> col_ptr_;
  std::vector<int> rows_;
  // Per element: its sorted reduced DOFs (CSR) and, when the table is small enough
  // (<= kMaxScatterEntries), the value-array position of every upper pair of them, so
  // that reassembly is a pure scatter; otherwise positions are found by binary search.
  std::vector<std::int64_t> elem_ptr_;
  std::vector<int> elem_dofs_;
  std::vector<std::int64_t> scatter_ptr_;
  std::vector<int> scatter_;
};

/// Fills k (made by pattern.make_matrix()) with T^T K T; the model's topology and the
/// transformation's structure must be those the pattern was built from.
AssemblyReport assemble(const Model& model, const DofMap& dofs, const ConstraintTransformation& t,
                        const ReducedPattern& pattern, SparseMatrix& k);

/// f_int = K_full u_full computed element by element (no assembly); u has one column per case.
Eigen::MatrixXd internal_forces(const Model& model, const DofMap& dofs, const Eigen::MatrixXd& u);

}  // namespace pkm::fem
