// Benchmarks of geometry: the Monte-Carlo workspace (300000 samples, every limit, both cores)
// and one inverse kinematics with joint frames.
#include <benchmark/benchmark.h>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"
#include "geometry/workspace.hpp"

namespace {

using namespace pkm::geometry;

void BM_Workspace300k(benchmark::State& state) {
  const auto p = tian2019_parameters();
  WorkspaceOptions o;
  o.configuration = state.range(0) == 1 ? Configuration::I : Configuration::III;
  o.samples = 300000;
  o.box = default_workspace_box(p, o.configuration);
  o.threads = static_cast<unsigned>(state.range(1));
  o.keep_points = true;
  std::size_t feasible = 0;
  for (auto _ : state) {
    const auto r = sample_workspace(p, o);
    feasible = r.feasible;
    benchmark::DoNotOptimize(feasible);
  }
  state.counters["feasible"] = static_cast<double>(feasible);
  state.counters["samples_per_s"] = benchmark::Counter(300000.0, benchmark::Counter::kIsIterationInvariantRate);
}
// Args: configuration (1 = I, 3 = III), threads. Real time: the work is threaded.
BENCHMARK(BM_Workspace300k)->Args({1, 2})->Args({3, 2})->Args({1, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_InverseKinematicsWithJointFrames(benchmark::State& state) {
  const auto p = tian2019_parameters();
  PoseCoordinates q{Configuration::I, {0.01, -0.02, 0.24}};
  for (auto _ : state) {
    q.q[0] += 1e-12;  // defeat hoisting
    auto st = try_inverse_kinematics(p, q);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_InverseKinematicsWithJointFrames)->Unit(benchmark::kNanosecond);

// Every limit evaluated at a feasible pose (the worst case of a workspace sample: strokes,
// joint angles and the three CGAL segment distances).
void BM_AllLimitsAtAFeasiblePose(benchmark::State& state) {
  const auto p = tian2019_parameters();
  const auto st = *try_inverse_kinematics(p, PoseCoordinates{Configuration::I, {0.01, -0.02, 0.24}});
  for (auto _ : state) {
    auto v = first_violation(p, st);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_AllLimitsAtAFeasiblePose)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
