#include "analytic/indices.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <limits>

namespace pkm::analytic {

StiffnessIndices stiffness_indices(const Matrix6& k) {
  StiffnessIndices out;
  for (int i = 0; i < 6; ++i) out.diagonal[static_cast<std::size_t>(i)] = k(i, i);
  const Matrix6 sym = 0.5 * (k + k.transpose());
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(sym, Eigen::EigenvaluesOnly);
  for (int i = 0; i < 6; ++i) out.eigenvalues[static_cast<std::size_t>(i)] = eig.eigenvalues()(i);
  out.determinant = k.determinant();
  const double lmin = out.eigenvalues[0], lmax = out.eigenvalues[5];
  out.positive_definite = lmin > 0.0;
  out.ksi = lmax != 0.0 ? lmin / lmax : 0.0;
  out.compliance_trace = out.positive_definite ? k.inverse().trace() : std::numeric_limits<double>::infinity();
  const double scale = k.cwiseAbs().maxCoeff();
  out.symmetry_error = scale > 0.0 ? (k - k.transpose()).cwiseAbs().maxCoeff() / scale : 0.0;
  return out;
}

}  // namespace pkm::analytic
