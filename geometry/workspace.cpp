#include "geometry/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/error.hpp"
#include "core/non_finite.hpp"
#include "core/units.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::geometry {

namespace {
using core::kPi;
constexpr std::size_t kChunk = 8192;

// SplitMix64 (Steele, Lea, Flood 2014): a small, well-mixed generator whose state is one word.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform01() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

using core::kInf;

struct ChunkResult {
  std::size_t feasible = 0, unreachable = 0;
  std::array<std::size_t, 6> rejected_by{};
  // The feasible set's ranges, kept whether or not the points are.
  CoordinateBox q_range{{{kInf, -kInf}, {kInf, -kInf}, {kInf, -kInf}}};
  std::array<std::array<double, 2>, 3> tip_range{{{kInf, -kInf}, {kInf, -kInf}, {kInf, -kInf}}};
  std::vector<WorkspacePoint> points;
};

void widen(std::array<double, 2>& range, double v) noexcept {
  range = {std::min(range[0], v), std::max(range[1], v)};
}

void run_chunk(const LegParameters& p, const WorkspaceOptions& o, std::size_t chunk, ChunkResult& out) {
  SplitMix64 rng{o.seed * 0xD1B54A32D192ED03ULL + chunk + 1};
  rng.next();
  const std::size_t begin = chunk * kChunk;
  const std::size_t end = std::min(o.samples, begin + kChunk);
  PoseCoordinates pose{o.configuration, {}};
  for (std::size_t s = begin; s < end; ++s) {
    for (std::size_t k = 0; k < 3; ++k) {
      pose.q[k] = o.box[k][0] + (o.box[k][1] - o.box[k][0]) * rng.uniform01();
    }
    const auto st = try_inverse_kinematics(p, pose);
    if (!st) {
      ++out.unreachable;
      continue;
    }
    const LimitViolation v = first_violation(p, *st);
    if (v.limit != Limit::none) {
      ++out.rejected_by[static_cast<std::size_t>(v.limit)];
      continue;
    }
    ++out.feasible;
    for (std::size_t k = 0; k < 3; ++k) {
      widen(out.q_range[k], pose.q[k]);
      widen(out.tip_range[k], st->end_link_tip[static_cast<Eigen::Index>(k)]);
    }
    if (o.keep_points) out.points.push_back({pose.q, st->end_link_tip});
  }
}
}  // namespace

CoordinateBox default_workspace_box(const LegParameters& p, Configuration c) noexcept {
  if (c == Configuration::I) {
    return {{{-kPi / 4, kPi / 4}, {-kPi / 4, kPi / 4}, {0.0, p.link_length_prrs_m}}};
  }
  return {{{0.0, kPi / 2}, {-kPi / 4, kPi / 4}, {-p.link_length_prrs_m, p.link_length_prrs_m}}};
}

void validate(const WorkspaceOptions& o) {
  if (o.samples == 0) throw core::Error(core::ErrorKind::input, "workspace: samples must be at least 1, got 0");
  for (std::size_t k = 0; k < 3; ++k) {
    if (!(o.box[k][0] <= o.box[k][1]) || !std::isfinite(o.box[k][0]) || !std::isfinite(o.box[k][1])) {
      throw core::Error(core::ErrorKind::input, "workspace: sampling range of coordinate " + std::to_string(k + 1) +
                                                    " must be finite with min <= max, got [" +
                                                    std::to_string(o.box[k][0]) + ", " + std::to_string(o.box[k][1]) +
                                                    "]");
    }
  }
}

WorkspaceResult sample_workspace(const LegParameters& p, const WorkspaceOptions& o) {
  validate(o);
  const std::size_t chunks = (o.samples + kChunk - 1) / kChunk;
  std::vector<ChunkResult> results(chunks);
  unsigned threads = o.threads != 0 ? o.threads : std::max(1U, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, chunks));
  auto worker = [&](unsigned t) {
    for (std::size_t c = t; c < chunks; c += threads) run_chunk(p, o, c, results[c]);
  };
  if (threads <= 1) {
    worker(0);
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  }

  WorkspaceResult r;
  r.samples = o.samples;
  for (auto& range : r.feasible_q_range) range = {kInf, -kInf};
  for (auto& range : r.tip_range) range = {kInf, -kInf};
  std::size_t total_points = 0;
  for (const auto& c : results) total_points += c.points.size();
  r.points.reserve(total_points);
  for (auto& c : results) {
    r.feasible += c.feasible;
    r.unreachable += c.unreachable;
    for (std::size_t k = 0; k < r.rejected_by.size(); ++k) r.rejected_by[k] += c.rejected_by[k];
    for (std::size_t k = 0; k < 3; ++k) {
      r.feasible_q_range[k] = {std::min(r.feasible_q_range[k][0], c.q_range[k][0]),
                               std::max(r.feasible_q_range[k][1], c.q_range[k][1])};
      r.tip_range[k] = {std::min(r.tip_range[k][0], c.tip_range[k][0]), std::max(r.tip_range[k][1], c.tip_range[k][1])};
    }
    r.points.insert(r.points.end(), c.points.begin(), c.points.end());
  }
  return r;
}

}  // namespace pkm::geometry
