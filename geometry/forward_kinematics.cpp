#include "geometry/forward_kinematics.hpp"

#include <fmt/format.h>
#include <Eigen/LU>
#include <cmath>

#include "core/units.hpp"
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

Eigen::Matrix3d slider_position_jacobian(const LegParameters& p, const PoseCoordinates& pose) {
  const Eigen::Vector3d q(pose.q[0], pose.q[1], pose.q[2]);
  const Eigen::Vector3d h(1e-7, 1e-7, 1e-7 * p.platform_side_m);
  Eigen::Matrix3d jac;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d qp = q, qm = q;
    qp[j] += h[j];
    qm[j] -= h[j];
    const auto dp = slider_positions(p, pose.configuration, qp), dm = slider_positions(p, pose.configuration, qm);
    if (!dp || !dm) {
      throw PoseError(fmt::format("slider-position Jacobian: pose ({:.6g}, {:.6g}, {:.6g}) is at the edge of the "
                                  "reachable set in configuration {}",
                                  q[0], q[1], q[2], to_string(pose.configuration)),
                      0);
    }
    jac.col(j) = (*dp - *dm) / (2.0 * h[j]);
  }
  return jac;
}

ForwardKinematicsResult forward_kinematics(const LegParameters& p, Configuration c,
                                           const std::array<double, 3>& strokes_m, const PoseCoordinates& initial_guess,
                                           const ForwardKinematicsOptions& options) {
  if (initial_guess.configuration != c) {
    throw PoseError("forward kinematics: the initial guess is in another configuration", 0);
  }
  Eigen::Vector3d target;
  for (int i = 0; i < 3; ++i) target[i] = zero_stroke_position_m(p, i) + strokes_m[static_cast<std::size_t>(i)];
  Eigen::Vector3d q(initial_guess.q[0], initial_guess.q[1], initial_guess.q[2]);
  double residual = 0.0;
  for (int it = 0; it <= options.max_iterations; ++it) {
    const auto d = slider_positions(p, c, q);
    if (!d) {
      throw PoseError(fmt::format("forward kinematics: the {} ({:.6g}, {:.6g}, {:.6g}) is not reachable in "
                                  "configuration {}",
                                  it == 0 ? "initial guess" : "Newton iterate", q[0], q[1], q[2], to_string(c)),
                      0);
    }
    const Eigen::Vector3d r = *d - target;
    residual = r.cwiseAbs().maxCoeff();
    if (residual <= options.tolerance_m) {
      return {inverse_kinematics(p, PoseCoordinates{c, {q[0], q[1], q[2]}}), it, residual};
    }
    const Eigen::Matrix3d jac = slider_position_jacobian(p, PoseCoordinates{c, {q[0], q[1], q[2]}});
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jac);
    if (!lu.isInvertible()) {
      throw PoseError(fmt::format("forward kinematics: singular actuation Jacobian at q = ({:.6g}, {:.6g}, {:.6g}) "
                                  "in configuration {}",
                                  q[0], q[1], q[2], to_string(c)),
                      0);
    }
    // Damped Newton: halve the step until the iterate stays reachable and the residual
    // decreases (a plain Newton step can jump to another assembly mode or off the set).
    const Eigen::Vector3d step = lu.solve(r);
    double t = 1.0;
    for (int k = 0; k < 30; ++k, t *= 0.5) {
      const auto trial = slider_positions(p, c, q - t * step);
      if (trial && (*trial - target).norm() < r.norm()) break;
    }
    q -= t * step;
  }
  throw PoseError(fmt::format("forward kinematics did not converge for strokes ({:.6g}, {:.6g}, {:.6g}) mm in "
                              "configuration {}: residual {:.3g} mm after {} iterations",
                              strokes_m[0] * 1e3, strokes_m[1] * 1e3, strokes_m[2] * 1e3, to_string(c), residual * 1e3,
                              options.max_iterations),
                  0);
}

ForwardKinematicsResult forward_kinematics_from_home(const LegParameters& p, Configuration c,
                                                     const std::array<double, 3>& strokes_m) {
  const PoseCoordinates home = home_pose(p, c);
  const auto start = inverse_kinematics(p, home).strokes_m();
  ForwardKinematicsResult current{inverse_kinematics(p, home), 0, 0.0};
  double t = 0.0, dt = 0.125;
  int total_iterations = 0;
  while (t < 1.0) {
    const double next = std::min(1.0, t + dt);
    std::array<double, 3> s{};
    for (std::size_t i = 0; i < 3; ++i) s[i] = start[i] + next * (strokes_m[i] - start[i]);
    try {
      ForwardKinematicsOptions o;
      o.max_iterations = 30;
      auto r = forward_kinematics(p, c, s, current.state.coordinates, o);
      total_iterations += r.iterations;
      current = std::move(r);
      t = next;
      dt = std::min(0.25, dt * 2.0);
    } catch (const PoseError&) {
      dt *= 0.5;
      if (dt < 1.0 / 1024.0) {
        throw PoseError(
            fmt::format("forward kinematics: the stroke path from home to ({:.6g}, {:.6g}, {:.6g}) mm "
                        "in configuration {} meets a singularity or the edge of the reachable set "
                        "{:.1f} % of the way",
                        strokes_m[0] * 1e3, strokes_m[1] * 1e3, strokes_m[2] * 1e3, to_string(c), 100.0 * t),
            0);
      }
    }
  }
  current.iterations = total_iterations;
  return current;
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
  const double alpha0 = core::kPi / 6.0;
  const double y1 = -std::sqrt(std::max(0.0, l1 * l1 - dx * dx));
  const double yc0 = y1 + std::sqrt(3.0) / 6.0 * a * std::cos(alpha0);
  return forward_kinematics(p, c, {prrs, prrs, p.stroke_max_m}, PoseCoordinates{c, {alpha0, 0.0, yc0}})
      .state.coordinates;
}

}  // namespace pkm::geometry
