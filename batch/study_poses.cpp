#include "batch/study_poses.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "analytic/subworkspace.hpp"
#include "casefile/case_error.hpp"
#include "core/hash.hpp"
#include "core/units.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"
#include "geometry/workspace.hpp"

namespace pkm::batch {

namespace {

using core::kPi;

bool feasible(const geometry::LegParameters& p, const geometry::PoseCoordinates& q) {
  const auto st = geometry::try_inverse_kinematics(p, q);
  return st && geometry::first_violation(p, *st).limit == geometry::Limit::none;
}

void add_random(const casefile::CaseFile& c, const casefile::PoseSet& s, std::vector<StudyPose>& out, std::size_t set) {
  geometry::WorkspaceOptions o;
  o.configuration = s.configuration;
  o.seed = s.seed;
  o.box = s.box.value_or(geometry::default_workspace_box(c.mechanism, s.configuration));
  o.keep_points = true;
  for (std::size_t draws = std::max<std::size_t>(1000, 4 * s.count);; draws *= 4) {
    o.samples = draws;
    const auto ws = geometry::sample_workspace(c.mechanism, o);
    if (ws.points.size() >= s.count) {
      for (std::size_t i = 0; i < s.count; ++i) {
        StudyPose sp;
        sp.set = set;
        sp.index = i;
        sp.pose = {s.configuration, ws.points[i].q};
        out.push_back(sp);
      }
      return;
    }
    if (draws > 100'000'000) {
      throw casefile::CaseError(
          fmt::format("{}: [study] pose set \"{}\": only {} feasible poses in {} draws, {} asked for", c.path, s.name,
                      ws.points.size(), draws, s.count));
    }
  }
}

// `count` poses on the boundary of the (q1, q2) slice through `home` (see casefile::PoseSet).
void add_boundary_slice(const casefile::CaseFile& c, const casefile::PoseSet& s, const geometry::PoseCoordinates& home,
                        const geometry::CoordinateBox& box, std::size_t first_index, std::vector<StudyPose>& out,
                        std::size_t set) {
  if (!feasible(c.mechanism, home)) {
    throw casefile::CaseError(
        fmt::format("{}: [study] pose set \"{}\": the centre ({}, {}, {}) is infeasible; no boundary around it", c.path,
                    s.name, home.q[0], home.q[1], home.q[2]));
  }
  for (std::size_t k = 0; k < s.count; ++k) {
    const double theta = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(s.count);
    const double d1 = std::cos(theta), d2 = std::sin(theta);
    // Largest t keeping home + t d inside the box's (q1, q2) rectangle.
    double t_max = 1e300;
    const std::array<double, 2> d{d1, d2};
    for (std::size_t i = 0; i < 2; ++i) {
      if (std::abs(d[i]) < 1e-15) continue;
      const double bound = d[i] > 0 ? box[i][1] : box[i][0];
      t_max = std::min(t_max, std::max(0.0, (bound - home.q[i]) / d[i]));
    }
    auto at = [&](double t) {
      geometry::PoseCoordinates q = home;
      q.q[0] += t * d1;
      q.q[1] += t * d2;
      return q;
    };
    double lo = 0.0, hi = -1.0;
    constexpr int kScan = 256;
    for (int j = 1; j <= kScan; ++j) {
      const double t = t_max * j / kScan;
      if (!feasible(c.mechanism, at(t))) {
        hi = t;
        break;
      }
      lo = t;
    }
    if (hi > 0.0) {
      while (hi - lo > 1e-9) {
        const double mid = 0.5 * (lo + hi);
        (feasible(c.mechanism, at(mid)) ? lo : hi) = mid;
      }
    }
    StudyPose sp;
    sp.set = set;
    sp.index = first_index + k;
    sp.pose = at(lo);
    out.push_back(sp);
  }
}

// The longest run of feasible q3 at the home (q1, q2), scanned in kQ3Steps steps over the
// box: (first step, number of steps) of the run; nullopt when no q3 is feasible.
constexpr int kQ3Steps = 1024;
std::optional<std::pair<int, int>> longest_feasible_q3_run(const casefile::CaseFile& c,
                                                           const geometry::PoseCoordinates& home,
                                                           const geometry::CoordinateBox& box) {
  constexpr int kSteps = kQ3Steps;
  int best_lo = -1, best_len = 0, run_lo = -1;
  for (int j = 0; j <= kSteps + 1; ++j) {
    geometry::PoseCoordinates q = home;
    q.q[2] = box[2][0] + (box[2][1] - box[2][0]) * j / kSteps;
    const bool ok = j <= kSteps && feasible(c.mechanism, q);
    if (ok && run_lo < 0) run_lo = j;
    if (!ok && run_lo >= 0) {
      if (j - run_lo > best_len) best_len = j - run_lo, best_lo = run_lo;
      run_lo = -1;
    }
  }
  if (best_lo < 0) return std::nullopt;
  return std::make_pair(best_lo, best_len);
}

void add_boundary(const casefile::CaseFile& c, const casefile::PoseSet& s, std::vector<StudyPose>& out,
                  std::size_t set) {
  const auto box = s.box.value_or(geometry::default_workspace_box(c.mechanism, s.configuration));
  const auto home0 = geometry::home_pose(c.mechanism, s.configuration);
  // The slices' q3: the given one, or `slices` values at the middles of equal parts of the
  // longest feasible run of q3 at the home (q1, q2) (one slice: the run's middle; the home
  // itself sits on a stroke bound, so a slice through it would have a degenerate boundary).
  std::vector<double> q3s;
  if (s.centre_q3) {
    q3s.push_back(*s.centre_q3);
  } else {
    const auto run = longest_feasible_q3_run(c, home0, box);
    if (!run) {
      throw casefile::CaseError(
          fmt::format("{}: [study] pose set \"{}\": no feasible q3 at the home (q1, q2) = ({}, {})", c.path, s.name,
                      home0.q[0], home0.q[1]));
    }
    const auto [lo, len] = *run;
    for (std::size_t k = 0; k < s.slices; ++k) {
      const double step = lo + (len - 1) * (static_cast<double>(k) + 0.5) / static_cast<double>(s.slices);
      q3s.push_back(box[2][0] + (box[2][1] - box[2][0]) * step / kQ3Steps);
    }
  }
  for (std::size_t slice = 0; slice < q3s.size(); ++slice) {
    auto home = home0;
    home.q[2] = q3s[slice];
    add_boundary_slice(c, s, home, box, slice * s.count, out, set);
  }
}

}  // namespace

std::string pose_key(std::uint64_t content_hash, const geometry::PoseCoordinates& pose) {
  std::string bytes = hex64(content_hash);
  bytes += pose.configuration == geometry::Configuration::I ? "|I|" : "|III|";
  for (const double v : pose.q) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    bytes += hex64(bits);
  }
  return hex64(core::fnv1a64(bytes));
}

std::vector<StudyPose> study_poses(const casefile::CaseFile& c) {
  if (!c.study)
    throw casefile::CaseError(fmt::format("{}: no [study] section: a batch needs one (docs/batch.md)", c.path));
  std::vector<StudyPose> out;
  for (std::size_t si = 0; si < c.study->pose_sets.size(); ++si) {
    const casefile::PoseSet& s = c.study->pose_sets[si];
    switch (s.kind) {
      case casefile::PoseSet::Kind::subworkspace: {
        std::size_t index = 0;
        for (int i = 0; i < s.grid[0]; ++i) {
          for (int j = 0; j < s.grid[1]; ++j) {
            StudyPose sp;
            sp.set = si;
            sp.index = index++;
            sp.i1 = i;
            sp.i2 = j;
            sp.pose =
                analytic::subworkspace_pose(c.mechanism, s.configuration, static_cast<double>(i) / (s.grid[0] - 1),
                                            static_cast<double>(j) / (s.grid[1] - 1));
            out.push_back(sp);
          }
        }
        break;
      }
      case casefile::PoseSet::Kind::list: {
        const auto home = geometry::home_pose(c.mechanism, s.configuration);
        for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
          StudyPose sp;
          sp.set = si;
          sp.index = i;
          sp.pose = home;
          for (std::size_t k = 0; k < 3; ++k) {
            if (s.coordinates[i][k]) sp.pose.q[k] = *s.coordinates[i][k];
          }
          out.push_back(sp);
        }
        break;
      }
      case casefile::PoseSet::Kind::random:
        add_random(c, s, out, si);
        break;
      case casefile::PoseSet::Kind::boundary:
        add_boundary(c, s, out, si);
        break;
    }
  }
  for (auto& p : out) p.key = pose_key(c.study->content_hash, p.pose);
  return out;
}

}  // namespace pkm::batch
