#pragma once
// Forward kinematics (strokes -> pose) by Newton's method on the inverse kinematics, and
// the home poses the paper states.
#include <array>

#include "geometry/pose.hpp"

namespace pkm::geometry {

struct ForwardKinematicsOptions {
  int max_iterations = 50;
  double tolerance_m = 1e-13;  ///< on max_i |Di(q) - Di*|
};

struct ForwardKinematicsResult {
  LegState state;
  int iterations = 0;
  double residual_m = 0.0;
};

/// Solves Di(q) = D0i + stroke_i (i = 1..3) for the independent coordinates q, by Newton's
/// method with a central-difference Jacobian, starting from `initial_guess`.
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

/// The home pose as the paper states it (Section 4.1):
///  I:   platform parallel to the base (alpha = beta = 0) and both PrRS strokes zero, so
///       zc = sqrt(l1^2 - (D0 - a/2)^2);
///  III: PR(P)S stroke maximal (Sd) and both PrRS strokes minimal in the end segment
///       (Sd1 + Sd2), solved by forward kinematics from alpha' = pi/6, gamma = 0.
[[nodiscard]] PoseCoordinates home_pose(const LegParameters& p, Configuration c);

}  // namespace pkm::geometry
