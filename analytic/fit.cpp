#include "analytic/fit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <Eigen/Cholesky>
#include <cmath>
#include <optional>

#include "analytic/errors.hpp"
#include "analytic/stiffness_model.hpp"
#include "geometry/errors.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::analytic {

const char* to_string(FitVariables v) noexcept {
  switch (v) {
    case FitVariables::pose:
      return "pose";
    case FitVariables::height:
      return "height";
    case FitVariables::d0:
      return "d0";
  }
  return "?";
}

FitVariables parse_fit_variables(std::string_view s) {
  if (s == "pose") return FitVariables::pose;
  if (s == "height") return FitVariables::height;
  if (s == "d0") return FitVariables::d0;
  throw OptionsError(fmt::format("unknown fit variables \"{}\" (allowed: pose, height, d0)", s));
}

namespace {

using VectorXd = Eigen::VectorXd;

struct Problem {
  const geometry::LegParameters& mechanism;
  const ModelConstants& model;
  const PrintedMatrix& target;
  geometry::PoseCoordinates start;
  FitVariables variables;
  const std::array<bool, 36>& excluded;

  [[nodiscard]] int size() const { return variables == FitVariables::pose ? 3 : 1; }

  [[nodiscard]] VectorXd initial() const {
    VectorXd x(size());
    if (variables == FitVariables::pose) {
      for (int i = 0; i < 3; ++i) x(i) = start.q[static_cast<std::size_t>(i)];
    } else if (variables == FitVariables::height) {
      x(0) = start.q[2];
    } else {
      x(0) = mechanism.zero_stroke_position_prrs_m;
    }
    return x;
  }

  [[nodiscard]] geometry::LegParameters mechanism_at(const VectorXd& x) const {
    geometry::LegParameters p = mechanism;
    if (variables == FitVariables::d0) {
      p.zero_stroke_position_prrs_m = x(0);
      p.zero_stroke_position_prps_m = x(0);
    }
    return p;
  }

  // The pose for x, or nullopt when it cannot be solved.
  [[nodiscard]] std::optional<geometry::LegState> state_at(const VectorXd& x) const {
    geometry::PoseCoordinates q = start;
    if (variables == FitVariables::pose) {
      for (int i = 0; i < 3; ++i) q.q[static_cast<std::size_t>(i)] = x(i);
    } else if (variables == FitVariables::height) {
      q.q[2] = x(0);
    } else {
      try {
        q = geometry::home_pose(mechanism_at(x), start.configuration);
      } catch (const geometry::PoseError&) {
        return std::nullopt;
      }
    }
    return geometry::try_inverse_kinematics(mechanism_at(x), q);
  }

  [[nodiscard]] std::optional<VectorXd> residual(const VectorXd& x) const {
    const auto st = state_at(x);
    if (!st) return std::nullopt;
    try {
      Matrix6 r = normalised_residual(stiffness_matrix(model, *st), target);
      for (int i = 0; i < 36; ++i) {
        if (excluded[static_cast<std::size_t>(i)]) r(i) = 0.0;
      }
      return VectorXd(Eigen::Map<const VectorXd>(r.data(), 36));
    } catch (const StiffnessError&) {
      return std::nullopt;
    }
  }
};

}  // namespace

FitResult fit_to_printed(const geometry::LegParameters& mechanism, const ModelConstants& model,
                         const PrintedMatrix& target, const geometry::PoseCoordinates& start,
                         const FitOptions& options) {
  if (options.max_iterations < 1) throw OptionsError("fit: max_iterations must be >= 1");
  const Problem pr{mechanism, model, target, start, options.variables, options.excluded};
  VectorXd x = pr.initial();
  auto r = pr.residual(x);
  if (!r) {
    throw geometry::PoseError(fmt::format("fit: the starting point ({} = {}) cannot be solved",
                                          to_string(options.variables), fmt::join(x, ", ")),
                              0);
  }
  double cost = r->squaredNorm();
  double lambda = 1e-3;
  FitResult out;
  const int n = pr.size();
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    // Central-difference Jacobian of the residuals.
    Eigen::MatrixXd jac(36, n);
    bool ok = true;
    for (int j = 0; j < n && ok; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(x(j)));
      VectorXd xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      const auto rp = pr.residual(xp), rm = pr.residual(xm);
      if (!rp || !rm) {
        ok = false;
        break;
      }
      jac.col(j) = (*rp - *rm) / (2.0 * h);
    }
    if (!ok) break;
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const VectorXd g = jac.transpose() * *r;
    bool accepted = false;
    for (int tries = 0; tries < 30; ++tries) {
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-30);
      const VectorXd step = a.ldlt().solve(-g);
      const VectorXd xn = x + step;
      const auto rn = pr.residual(xn);
      if (rn && rn->squaredNorm() < cost) {
        const double decrease = (cost - rn->squaredNorm()) / std::max(cost, 1e-300);
        x = xn;
        r = rn;
        cost = rn->squaredNorm();
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
        if (decrease < options.step_tolerance) out.converged = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!accepted) {
      out.converged = true;  // no descent direction left at the resolution of the derivatives
      break;
    }
    if (out.converged) break;
  }
  const auto st = pr.state_at(x);
  out.mechanism = pr.mechanism_at(x);
  out.pose = st->coordinates;
  out.strokes_m = st->strokes_m();
  out.model = stiffness_matrix(model, *st);
  out.comparison = compare_with_printed(out.model, target);
  out.cost = cost;
  return out;
}

}  // namespace pkm::analytic
