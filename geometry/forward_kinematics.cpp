#include "geometry/forward_kinematics.hpp"

#include <Eigen/LU>
#include <cmath>
#include <fmt/format.h>

#include "geometry/errors.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::geometry {

namespace {
// Slider positions at q, or nullopt when a link cannot reach.
std::optional<Eigen::Vector3d> slider_positions(const LegParameters& p, Configuration c, const Eigen::Vector3d& q) {
  const auto st = try_inverse_kinematics(p, PoseCoordinates{c, {q[0], q[1], q[2]}});
  if (!st) return std::nullopt;
  return Eigen::Vector3d(st->limbs[0].slider_position_m, st->limbs[1].slider_position_m,
                         st->limbs[2].slider_position_m);
}
}  // namespace

ForwardKinematicsResult forward_kinematics(const LegParameters& p, Configuration c,
                                           const std::array<double, 3>& strokes_m,
                                           const PoseCoordinates& initial_guess,
                                           const ForwardKinematicsOptions& options) {
  if (initial_guess.configuration != c) {
    throw PoseError("forward kinematics: the initial guess is in another configuration", 0);
  }
  Eigen::Vector3d target;
  for (int i = 0; i < 3; ++i) target[i] = zero_stroke_position_m(p, i) + strokes_m[static_cast<std::size_t>(i)];
  Eigen::Vector3d q(initial_guess.q[0], initial_guess.q[1], initial_guess.q[2]);
  // Step sizes: angles in rad, the position coordinate in m; both O(1e-7) relative.
  const Eigen::Vector3d h(1e-7, 1e-7, 1e-7 * p.platform_side_m);
  double residual = 0.0;
  for (int it = 0; it <= options.max_iterations; ++it) {
    const auto d = slider_positions(p, c, q);
    if (!d) break;
    const Eigen::Vector3d r = *d - target;
    residual = r.cwiseAbs().maxCoeff();
    if (residual <= options.tolerance_m) {
      return {inverse_kinematics(p, PoseCoordinates{c, {q[0], q[1], q[2]}}), it, residual};
    }
    Eigen::Matrix3d jac;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d qp = q, qm = q;
      qp[j] += h[j];
      qm[j] -= h[j];
      const auto dp = slider_positions(p, c, qp), dm = slider_positions(p, c, qm);
      if (!dp || !dm) {
        throw PoseError(fmt::format("forward kinematics: strokes ({:.6g}, {:.6g}, {:.6g}) mm lead to the edge of "
                                    "the reachable set in configuration {} (a link at full reach)",
                                    strokes_m[0] * 1e3, strokes_m[1] * 1e3, strokes_m[2] * 1e3, to_string(c)),
                        0);
      }
      jac.col(j) = (*dp - *dm) / (2.0 * h[j]);
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jac);
    if (!lu.isInvertible()) {
      throw PoseError(fmt::format("forward kinematics: singular actuation Jacobian at q = ({:.6g}, {:.6g}, {:.6g}) "
                                  "in configuration {}",
                                  q[0], q[1], q[2], to_string(c)),
                      0);
    }
    Eigen::Vector3d step = lu.solve(r);
    // Damp steps that would leave the reachable set.
    for (int k = 0; k < 30 && !slider_positions(p, c, q - step); ++k) step *= 0.5;
    q -= step;
  }
  throw PoseError(fmt::format("forward kinematics did not converge for strokes ({:.6g}, {:.6g}, {:.6g}) mm in "
                              "configuration {}: residual {:.3g} mm after {} iterations",
                              strokes_m[0] * 1e3, strokes_m[1] * 1e3, strokes_m[2] * 1e3, to_string(c),
                              residual * 1e3, options.max_iterations),
                  0);
}

PoseCoordinates home_pose(const LegParameters& p, Configuration c) {
  if (c == Configuration::I) {
    const double horizontal = p.zero_stroke_position_prrs_m - p.platform_side_m / 2;
    const double l1 = p.link_length_prrs_m;
    if (!(std::abs(horizontal) < l1)) {
      throw PoseError(fmt::format("configuration I home: with D0 = {:.6g} mm the PrRS links ({:.6g} mm) cannot "
                                  "reach a parallel platform",
                                  p.zero_stroke_position_prrs_m * 1e3, l1 * 1e3),
                      1);
    }
    return PoseCoordinates{c, {0.0, 0.0, std::sqrt(l1 * l1 - horizontal * horizontal)}};
  }
  const double prrs = p.segment_initial_m + p.segment_middle_m;
  // Initial guess: alpha' = pi/6, gamma = 0 and yc from limb 1 at that angle.
  const double a = p.platform_side_m, l1 = p.link_length_prrs_m;
  const double dx = p.zero_stroke_position_prrs_m + prrs - a / 2;
  const double alpha0 = 3.14159265358979323846 / 6.0;
  const double y1 = -std::sqrt(std::max(0.0, l1 * l1 - dx * dx));
  const double yc0 = y1 + std::sqrt(3.0) / 6.0 * a * std::cos(alpha0);
  return forward_kinematics(p, c, {prrs, prrs, p.stroke_max_m}, PoseCoordinates{c, {alpha0, 0.0, yc0}})
      .state.coordinates;
}

}  // namespace pkm::geometry
