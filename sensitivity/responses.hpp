#pragma once
// The responses whose sensitivities are reported, from K and dK/dp: the significant entries of
// K, its eigenvalues and the paper's indices (analytic/indices.hpp), each with its derivative
// and elasticity with respect to every input.
//   entries:          K_ij, i <= j, with |K_ij| >= significance * max|K|
//   eigenvalues:      of the symmetric part, ascending; d lambda_k = v_k^T dK v_k (v_k unit),
//                     exact for a simple eigenvalue; a repeated one (relative gap below
//                     kDegenerateGap of the largest) has no derivative and is marked so
//   determinant:      d det K = det K tr(K^-1 dK)
//   compliance_trace: d tr(K^-1) = -tr(K^-1 dK K^-1)
//   ksi:              lambda_min / lambda_max, by the quotient rule
// Elasticity e = (p / R) dR/dp: the relative change of R per relative change of p, 0 where R = 0.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "analytic/stiffness_matrix.hpp"
#include "core/matrix6.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity {

inline constexpr double kDegenerateGap = 1e-9;

struct Response {
  std::string name;  ///< "K11", "lambda1", "det", "trace_compliance", "ksi"
  std::string unit;  ///< of the value, in K's convention
  double value = 0.0;
  bool differentiable = true;                    ///< false for a repeated eigenvalue
  std::array<double, kInputCount> derivative{};  ///< dR/dp per SI unit of p
  std::array<double, kInputCount> elasticity{};  ///< (p/R) dR/dp
  /// dR/dp per joint-solid input (joint_solid_input_table() order, NaN: not differentiated) for
  /// a model whose joints are the joint solids' matrices; empty for a model they do not enter.
  std::vector<double> joint_derivative;
};

/// The responses of K (in its own convention, which gives the units) with derivatives dk.
/// `inputs` gives the values p for the elasticities.
[[nodiscard]] std::vector<Response> stiffness_responses(const analytic::StiffnessMatrix& stiffness,
                                                        const std::array<core::Matrix6, kInputCount>& dk,
                                                        const InputValues& inputs, double significance = 1e-6);

/// The derivatives of every response of stiffness_responses(stiffness, ..., significance) along
/// further directions dk (one vector per direction, the responses in the same order): for
/// inputs outside Input, e.g. a joint solid's.
[[nodiscard]] std::vector<std::vector<double>> response_derivatives(const analytic::StiffnessMatrix& stiffness,
                                                                    std::span<const core::Matrix6> dk,
                                                                    double significance = 1e-6);

/// A principal response: a diagonal entry, an eigenvalue, trace(K^-1) or the KSI (not an
/// off-diagonal entry nor det K). These are what a batch record keeps of a model's derivatives
/// and what the sensitivity report charts.
[[nodiscard]] bool is_principal(const Response& r) noexcept;

/// The inputs ranked by |elasticity| of one response, largest first (ties keep input order).
[[nodiscard]] std::array<Input, kInputCount> ranked_inputs(const Response& r) noexcept;

}  // namespace pkm::sensitivity
