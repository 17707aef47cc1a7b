#pragma once
// The sub-workspaces of Section 4.2 (Eqs. 44 and 45) on a grid, the six diagonal
// stiffnesses at each pose, and the paper's qualitative claims checked on them.
#include <array>
#include <string>
#include <vector>

#include "analytic/component_stiffness.hpp"
#include "geometry/leg_parameters.hpp"
#include "geometry/pose.hpp"

namespace pkm::analytic {

/// Grid: n1 values of the first angle (alpha, alpha') by n2 of the second (beta, gamma),
/// both including the interval ends. The paper's figures suggest 37 x 73.
struct SubworkspaceGrid {
  int n1 = 37;
  int n2 = 73;
};

/// The pose of the sub-workspace at the normalised grid coordinates u1, u2 in [0, 1]:
///  I   (Eq. 44): alpha in [-0.018 pi, 0.018 pi], beta in [-0.09 pi, 0.09 pi],
///                zc = 195 mm + b - b cos(beta);
///  III (Eq. 45): alpha' in pi/6 + [-0.0058 pi, 0.0058 pi], gamma in [-0.0175 pi, 0.0175 pi],
///                yc = (sqrt3/6) a cos(alpha') - sqrt(l1^2 - (Sd0 + Sd1 + Sd2 + dc/2 + Sd3/2 - a/2)^2)
///                     - b sin(alpha') + b sin(alpha') cos(gamma).
[[nodiscard]] geometry::PoseCoordinates subworkspace_pose(const geometry::LegParameters& p, geometry::Configuration c,
                                                          double u1, double u2) noexcept;

struct SweepPoint {
  int i1 = 0, i2 = 0;  ///< grid indices
  geometry::PoseCoordinates pose;
  bool feasible = false;             ///< inverse kinematics solved (joint limits not imposed)
  std::array<double, 6> diagonal{};  ///< kx, ky, kz, ku, kv, kw in the model's convention
};

/// Evaluates the model on the grid (row-major: i1 outer). Throws OptionsError for a grid
/// smaller than 2 x 2.
[[nodiscard]] std::vector<SweepPoint> sweep_subworkspace(const geometry::LegParameters& p, const ModelConstants& model,
                                                         geometry::Configuration c, const SubworkspaceGrid& grid);

/// One qualitative claim of Section 4.2, made quantitative: `measure` (what is computed),
/// `value`, the `threshold` it is held against, and whether it holds.
struct ClaimCheck {
  std::string claim;
  std::string measure;
  double value = 0.0;
  double threshold = 0.0;
  bool holds = false;
};

/// The claims of Section 4.2 for configuration c, over the feasible points:
///  "A >> B" / "much lower": min over the grid of the ratio >= 5;
///  "symmetric about beta = 0 (gamma = 0)": max |k(q1, q2) - k(q1, -q2)| / max |k| <= 1e-9;
///  "similar variation tendencies": Pearson correlation over the grid >= 0.7 (antipodal: <= -0.7);
///  "little change": (max - min) / mean <= 0.2.
[[nodiscard]] std::vector<ClaimCheck> check_section42_claims(geometry::Configuration c,
                                                             const std::vector<SweepPoint>& points,
                                                             const SubworkspaceGrid& grid);

}  // namespace pkm::analytic
