#include "sensitivity/responses.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include "core/non_finite.hpp"

namespace pkm::sensitivity {

namespace {

using core::kInf;
using core::kNaN;

void set_elasticities(Response& r, const InputValues& inputs) {
  for (int k = 0; k < kInputCount; ++k) {
    const auto u = static_cast<std::size_t>(k);
    r.elasticity[u] = r.value != 0.0 ? r.derivative[u] * value(inputs, static_cast<Input>(k)) / r.value : 0.0;
  }
}

}  // namespace

std::vector<Response> stiffness_responses(const analytic::StiffnessMatrix& stiffness,
                                          const std::array<core::Matrix6, kInputCount>& dk, const InputValues& inputs,
                                          double significance) {
  const core::Matrix6& k = stiffness.k;
  // Eigenvalues, det and trace(K^-1) have units only when every entry has the same one.
  const bool uniform =
      stiffness.homogenisation == analytic::Homogenisation::divide && stiffness.units == analytic::UnitReading::si;
  const std::string mixed = "mixed (physical K)";
  std::vector<Response> out;
  const double kmax = k.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      if (!(std::abs(k(i, j)) >= significance * kmax)) continue;
      Response r;
      r.name = {'K', static_cast<char>('1' + i), static_cast<char>('1' + j)};
      r.value = k(i, j);
      r.unit = analytic::entry_unit(stiffness, i, j);
      for (std::size_t u = 0; u < dk.size(); ++u) r.derivative[u] = dk[u](i, j);
      out.push_back(r);
    }
  }
  const core::Matrix6 sym = 0.5 * (k + k.transpose());
  const Eigen::SelfAdjointEigenSolver<core::Matrix6> eig(sym);
  const auto& lambda = eig.eigenvalues();
  const auto& v = eig.eigenvectors();
  const double lmax = std::max(std::abs(lambda(0)), std::abs(lambda(5)));
  std::array<Response, 6> eigen_responses;
  for (int e = 0; e < 6; ++e) {
    Response& r = eigen_responses[static_cast<std::size_t>(e)];
    r.name = std::string("lambda") + static_cast<char>('1' + e);
    r.value = lambda(e);
    r.unit = uniform ? "N/m" : mixed;
    const double gap_below = e > 0 ? lambda(e) - lambda(e - 1) : kInf;
    const double gap_above = e < 5 ? lambda(e + 1) - lambda(e) : kInf;
    r.differentiable = std::min(gap_below, gap_above) > kDegenerateGap * lmax;
    // v^T dK v = v^T ((dK + dK^T)/2) v: the skew part of dK has no quadratic form.
    for (std::size_t u = 0; u < dk.size(); ++u)
      r.derivative[u] = r.differentiable ? v.col(e).dot(dk[u] * v.col(e)) : kNaN;
  }
  // det K needs K invertible; trace(K^-1) is defined (as in analytic::stiffness_indices) for a
  // positive definite K only.
  const Eigen::FullPivLU<core::Matrix6> lu(k);
  const double det = lu.determinant();
  const bool invertible = lu.isInvertible();
  const bool positive_definite = invertible && lambda(0) > 0.0;
  const core::Matrix6 kinv = invertible ? core::Matrix6(lu.inverse()) : core::Matrix6::Zero();
  Response rdet{"det", uniform ? "(N/m)^6" : mixed, det, invertible, {}, {}, {}};
  Response rtrace{"trace_compliance",
                  uniform ? "m/N" : mixed,
                  positive_definite ? kinv.trace() : kInf,
                  positive_definite,
                  {},
                  {},
                  {}};
  Response rksi{"ksi", "1", lambda(5) != 0.0 ? lambda(0) / lambda(5) : 0.0, true, {}, {}, {}};
  const core::Matrix6 kinv2 = kinv * kinv;
  const Response& l1 = eigen_responses[0];
  const Response& l6 = eigen_responses[5];
  rksi.differentiable = l1.differentiable && l6.differentiable && lambda(5) != 0.0;
  for (std::size_t u = 0; u < dk.size(); ++u) {
    // tr(K^-1 dK) and tr(K^-1 dK K^-1) = tr(K^-2 dK): sums of elementwise products.
    rdet.derivative[u] = invertible ? det * (kinv.transpose().cwiseProduct(dk[u])).sum() : kNaN;
    rtrace.derivative[u] = positive_definite ? -(kinv2.transpose().cwiseProduct(dk[u])).sum() : kNaN;
    rksi.derivative[u] = rksi.differentiable
                             ? (l1.derivative[u] * lambda(5) - lambda(0) * l6.derivative[u]) / (lambda(5) * lambda(5))
                             : kNaN;
  }
  for (auto& r : eigen_responses) out.push_back(r);
  out.push_back(rdet);
  out.push_back(rtrace);
  out.push_back(rksi);
  for (auto& r : out) set_elasticities(r, inputs);
  return out;
}

std::vector<std::vector<double>> response_derivatives(const analytic::StiffnessMatrix& stiffness,
                                                      std::span<const core::Matrix6> dk, double significance) {
  // The responses are linear in dk: kInputCount directions at a time in the inputs' places.
  std::vector<std::vector<double>> out(dk.size());
  for (std::size_t first = 0; first < dk.size(); first += kInputCount) {
    std::array<core::Matrix6, kInputCount> along{};
    for (std::size_t u = 0; u < along.size(); ++u)
      along[u] = first + u < dk.size() ? dk[first + u] : core::Matrix6::Zero();
    for (const Response& r : stiffness_responses(stiffness, along, InputValues{}, significance)) {
      for (std::size_t u = 0; u < along.size() && first + u < dk.size(); ++u) out[first + u].push_back(r.derivative[u]);
    }
  }
  return out;
}

bool is_principal(const Response& r) noexcept {
  const std::string& n = r.name;
  const bool diagonal = n.size() == 3 && n[0] == 'K' && n[1] == n[2];
  return diagonal || n.rfind("lambda", 0) == 0 || n == "trace_compliance" || n == "ksi";
}

std::array<Input, kInputCount> ranked_inputs(const Response& r) noexcept {
  std::array<Input, kInputCount> order{};
  for (int k = 0; k < kInputCount; ++k) order[static_cast<std::size_t>(k)] = static_cast<Input>(k);
  std::stable_sort(order.begin(), order.end(), [&r](Input a, Input b) {
    const double ea = std::abs(r.elasticity[static_cast<std::size_t>(a)]);
    const double eb = std::abs(r.elasticity[static_cast<std::size_t>(b)]);
    return (std::isnan(eb) ? -1.0 : eb) < (std::isnan(ea) ? -1.0 : ea);
  });
  return order;
}

}  // namespace pkm::sensitivity
