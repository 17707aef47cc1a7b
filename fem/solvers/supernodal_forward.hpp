#pragma once
// Forward substitution Y = L^-1 P B with a supernodal CHOLMOD factor P A P^T = L L^T for
// right-hand sides that are sparse (a few gap rows of a contact problem), visiting only the
// supernodes that the right-hand sides reach.
//
// The nonzeros of L^-1 c for a sparse c lie on the paths from the supernodes of c's
// nonzeros to the root of the supernodal elimination tree (the parent of supernode s is the
// supernode of the first row below its diagonal block), so the substitution runs over the
// union of those paths in increasing order: per supernode s (columns k1..k2, rows R_s below),
//     Y[k1:k2] <- L_ss^-1 Y[k1:k2]         (dtrsm),
//     Y[R_s]   <- Y[R_s] - L_{R_s,s} Y[k1:k2]  (dgemm, scattered),
// BLAS-3 on all right-hand sides of a block at once. With a nested-dissection ordering a
// path is a small share of L (the separators on the way up), against all of L for CHOLMOD's
// dense cholmod_solve(CHOLMOD_L). The flop count of a block is known before it is solved
// (flops()), so a caller can weigh it against a refactorization.
//
// Limits: supernodal LL^T factors of int index type (cholmod_analyze/cholmod_factorize);
// the factor must outlive the object and not change (the CHOLMOD back-end makes a new object
// after every factorization).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

struct cholmod_factor_struct;

namespace pkm::fem {

class SupernodalForward {
 public:
  explicit SupernodalForward(const cholmod_factor_struct* factor);

  /// Y = L^-1 P B for the columns of B (n x m, unpermuted); `rows` lists the rows in which
  /// any column of B may be nonzero (others are ignored, so must be zero).
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& b, std::span<const int> rows) const;
  /// Flops of solve() per right-hand side whose nonzeros are within `rows`.
  [[nodiscard]] double flops(std::span<const int> rows) const;
  /// The pivot ranges [first, end) (rows of Y) that solve() can make nonzero for `rows`:
  /// increasing, disjoint, adjacent ranges merged.
  [[nodiscard]] std::vector<std::pair<int, int>> support(std::span<const int> rows) const;
  /// The first pivot (position in P) of the row set: right-hand sides with nearby positions
  /// share most of their paths, so sorting by it makes tight blocks.
  [[nodiscard]] std::int64_t first_pivot(std::span<const int> rows) const;

 private:
  /// The supernodes on the paths from `rows` to the root, in increasing order.
  [[nodiscard]] std::vector<int> reach(std::span<const int> rows) const;

  const cholmod_factor_struct* factor_;
  std::vector<int> inverse_perm_;     // row -> pivot position
  std::vector<int> super_of_column_;  // pivot position -> supernode
  std::vector<int> parent_;           // supernodal elimination tree (-1: root)
  std::vector<double> flops_of_;      // per supernode, per right-hand side
};

}  // namespace pkm::fem
