#pragma once
// The rows of the unit-load displacements at one element's DOFs, which the FE derivatives of
// the stiffness contract with the element's dKe/dp.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

namespace pkm::sensitivity::detail {

template <int N>
using ElementRows = Eigen::Matrix<double, N, 6>;

/// Rows of U (full DOFs x 6 load cases) at `dofs`.
template <std::size_t N>
[[nodiscard]] ElementRows<static_cast<int>(N)> element_rows(const Eigen::MatrixXd& u,
                                                            const std::array<std::int64_t, N>& dofs) {
  ElementRows<static_cast<int>(N)> out;
  for (std::size_t i = 0; i < N; ++i) out.row(static_cast<Eigen::Index>(i)) = u.row(dofs[i]);
  return out;
}

}  // namespace pkm::sensitivity::detail
