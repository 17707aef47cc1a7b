#pragma once
// Forward kinematics (strokes -> pose) by Newton's method on the inverse kinematics, and
// the home poses the paper states.
#include <array>

#include "geometry/pose.hpp"

namespace pkm::geometry {

struct ForwardKinematicsOptions {
  int max_iterations = 100;
  double tolerance_m = 1e-13;  ///< on max_i |Di(q) - Di*|
};

struct ForwardKinematicsResult {
  LegState state;
  int iterations = 0;
  double residual_m = 0.0;
};

/// Solves Di(q) = D0i + stroke_i (i = 1..3) for the independent coordinates q, by damped
/// Newton (step halved until the residual decreases) with a central-difference Jacobian,
/// starting from `initial_guess`.
///
/// The 3-PRS has several assembly modes for the same strokes. The one returned is the one
/// Newton reaches from the initial guess, on the inverse kinematics' '+' branch (slider
/// outboard, links leaning in): the branch of the pose that is continuously connected to
/// the guess when the guess is close. Callers pass the home pose (home_pose()) unless they
/// track a path. Throws PoseError if Newton does not converge or leaves the reachable set.
[[nodiscard]] ForwardKinematicsResult forward_kinematics(const LegParameters& p, Configuration c,
                                                         const std::array<double, 3>& strokes_m,
                                                         const PoseCoordinates& initial_guess,
                                                         const ForwardKinematicsOptions& options = {});

/// Forward kinematics by continuation from the home pose: the strokes move along the
/// straight line from the home strokes to `strokes_m` in steps (halved on failure, at least
/// 1/1024 of the path), each solved by forward_kinematics from the previous pose. Returns the
/// assembly mode connected to the home pose along that path; throws PoseError when the path
/// meets a singularity or leaves the reachable set, naming how far along it got.
[[nodiscard]] ForwardKinematicsResult forward_kinematics_from_home(const LegParameters& p, Configuration c,
                                                                   const std::array<double, 3>& strokes_m);

/// dD/dq: the 3x3 derivative of the slider positions with respect to the independent
/// coordinates, by central differences (steps 1e-7 rad and 1e-7 a). Near its singularities
/// forward kinematics is ill-posed: two assembly modes merge at a fold.
[[nodiscard]] Eigen::Matrix3d slider_position_jacobian(const LegParameters& p, const PoseCoordinates& q);

/// The home pose as the paper states it (Section 4.1):
///  I:   platform parallel to the base (alpha = beta = 0) and both PrRS strokes zero, so
///       zc = sqrt(l1^2 - (D0 - a/2)^2);
///  III: PR(P)S stroke maximal (Sd) and both PrRS strokes minimal in the end segment
///       (Sd1 + Sd2), solved by forward kinematics from alpha' = pi/6, gamma = 0.
[[nodiscard]] PoseCoordinates home_pose(const LegParameters& p, Configuration c);

}  // namespace pkm::geometry
