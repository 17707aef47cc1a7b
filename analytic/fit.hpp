#pragma once
// Fitting the pose (or the zero-stroke offset D0) that best reproduces a printed stiffness.
#include <array>
#include <string>

#include "analytic/component_stiffness.hpp"
#include "analytic/printed_matrix.hpp"
#include "geometry/leg_parameters.hpp"
#include "geometry/pose.hpp"

namespace pkm::analytic {

/// What the fit may change.
///  pose:   the three independent coordinates q (starting from `start`);
///  height: q[2] only (zc in I, yc in III), the two angles kept at `start`;
///  d0:     the zero-stroke slider position D0 (the same for every limb), the pose then
///          being the paper's stated home for that D0 (geometry::home_pose).
enum class FitVariables { pose, height, d0 };
[[nodiscard]] const char* to_string(FitVariables v) noexcept;
[[nodiscard]] FitVariables parse_fit_variables(std::string_view s);

struct FitOptions {
  FitVariables variables = FitVariables::pose;
  int max_iterations = 200;
  double step_tolerance = 1e-14;  ///< stop when the relative decrease of the cost is below this
  /// Entries left out of the cost (both (i, j) and (j, i) are given by the caller), for
  /// testing which entries a consistent pose can reproduce. The comparison still reports all.
  std::array<bool, 36> excluded{};  ///< column-major index i + 6 j
};

struct FitResult {
  geometry::PoseCoordinates pose;     ///< the fitted pose
  geometry::LegParameters mechanism;  ///< with the fitted D0 when variables = d0
  std::array<double, 3> strokes_m{};  ///< strokes at the fitted pose (with the mechanism's D0)
  Matrix6 model = Matrix6::Zero();    ///< K at the fitted pose
  PrintedComparison comparison;       ///< against the target
  double cost = 0.0;                  ///< sum of squared normalised residuals
  int iterations = 0;
  bool converged = false;
};

/// Minimises sum_ij ((K(x)_ij - P_ij) / half_unit)^2 over the variables x by Levenberg-
/// Marquardt with central-difference derivatives, from `start` (pose, height) or from the
/// mechanism's D0 (d0). Infeasible trial points (inverse kinematics fails) are rejected
/// steps. Throws OptionsError for bad options and geometry::PoseError when the start
/// itself cannot be solved.
[[nodiscard]] FitResult fit_to_printed(const geometry::LegParameters& mechanism, const ModelConstants& model,
                                       const PrintedMatrix& target, const geometry::PoseCoordinates& start,
                                       const FitOptions& options = {});

}  // namespace pkm::analytic
