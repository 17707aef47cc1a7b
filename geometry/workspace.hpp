#pragma once
// Monte-Carlo workspace of Section 2.3: uniform samples of the independent pose coordinates,
// each solved by inverse kinematics and checked against every limit of Section 2.2.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/joint_limits.hpp"
#include "geometry/pose.hpp"

namespace pkm::geometry {

/// Sampling box of the independent coordinates q (radians, metres), [min, max] each.
using CoordinateBox = std::array<std::array<double, 2>, 3>;

/// A box that contains the reachable set of a configuration with Table 1's parameters:
/// I: alpha, beta in [-45, 45] deg, zc in [0, l1]; III: alpha' in [0, 90] deg,
/// gamma in [-45, 45] deg, yc in [-l1, l1].
[[nodiscard]] CoordinateBox default_workspace_box(const LegParameters& p, Configuration c) noexcept;

struct WorkspaceOptions {
  Configuration configuration = Configuration::I;
  std::size_t samples = 300000;
  std::uint64_t seed = 1;
  CoordinateBox box{};
  unsigned threads = 0;     ///< 0: std::thread::hardware_concurrency()
  bool keep_points = true;  ///< keep the feasible points (the point cloud)
};

/// Throws std::invalid_argument naming the option and value when the options are unusable.
void validate(const WorkspaceOptions& o);

struct WorkspacePoint {
  std::array<double, 3> q;  ///< independent coordinates
  Eigen::Vector3d tip;      ///< end-link tip in O, metres (the paper's reference point)
};

struct WorkspaceResult {
  std::size_t samples = 0;
  std::size_t feasible = 0;
  std::size_t unreachable = 0;                       ///< no inverse-kinematics solution
  std::array<std::size_t, 6> rejected_by{};          ///< indexed by Limit (index 0 unused)
  CoordinateBox feasible_q_range{};                  ///< min/max of each q over the feasible set
  std::array<std::array<double, 2>, 3> tip_range{};  ///< min/max of tip x, y, z
  std::vector<WorkspacePoint> points;                ///< feasible points, in sample order
  [[nodiscard]] double feasible_fraction() const noexcept {
    return samples == 0 ? 0.0 : static_cast<double>(feasible) / static_cast<double>(samples);
  }
};

/// Samples uniformly in options.box. Deterministic for a given seed whatever the thread
/// count: the samples are drawn in fixed chunks, chunk k from its own generator seeded by
/// (seed, k), and the results are merged in chunk order.
[[nodiscard]] WorkspaceResult sample_workspace(const LegParameters& p, const WorkspaceOptions& options);

}  // namespace pkm::geometry
