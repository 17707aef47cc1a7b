// Pose evaluations of the analytic stiffness per second on one core: inverse kinematics,
// Jacobians and the 6x6 K (fixed-size Eigen, no allocation in the loop). The issue asks
// for at least 1e6 per second; items_per_second is that figure.
#include <benchmark/benchmark.h>

#include <cmath>

#include "analytic/stiffness_model.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace {

using namespace pkm;

void pose_evaluation(benchmark::State& state, geometry::Configuration c, analytic::ModelKind kind) {
  const auto p = geometry::tian2019_parameters();
  const auto mc =
      analytic::resolve_constants(analytic::PhysicalParameters{}, analytic::default_options(kind), p.platform_side_m);
  const bool one = c == geometry::Configuration::I;
  double phase = 0.0, sink = 0.0;
  for (auto _ : state) {
    phase += 1e-3;
    const double s = std::sin(phase);
    geometry::PoseCoordinates q{c, one ? std::array<double, 3>{0.05 * s, 0.2 * s, 0.22 + 0.02 * s}
                                       : std::array<double, 3>{0.52 + 0.05 * s, 0.05 * s, -0.05 + 0.01 * s}};
    const auto st = geometry::try_inverse_kinematics(p, q);
    if (!st) continue;
    const core::Matrix6 k = analytic::stiffness_matrix(mc, *st);
    sink += k(2, 2);
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PaperConfigI(benchmark::State& s) {
  pose_evaluation(s, geometry::Configuration::I, analytic::ModelKind::paper);
}
void BM_PaperConfigIII(benchmark::State& s) {
  pose_evaluation(s, geometry::Configuration::III, analytic::ModelKind::paper);
}
void BM_ConsistentConfigI(benchmark::State& s) {
  pose_evaluation(s, geometry::Configuration::I, analytic::ModelKind::consistent);
}
BENCHMARK(BM_PaperConfigI);
BENCHMARK(BM_PaperConfigIII);
BENCHMARK(BM_ConsistentConfigI);

}  // namespace

BENCHMARK_MAIN();
