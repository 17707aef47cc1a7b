// The leg's figures: one pose of the leg built with Gmsh, solved for the six unit load cases
// and condensed to the 6x6 at the reference node — the beam model and the solid model.
#include <benchmark/benchmark.h>

#include <functional>

#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace {

// Times evaluate_fe at the configuration-I home with the case's [fe] changed by `adjust`.
void run_leg(benchmark::State& state, const std::function<void(pkm::casefile::FeSpec&)>& adjust) {
  const auto c = pkm::casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  const auto st = pkm::geometry::inverse_kinematics(c.mechanism, pkm::casefile::resolve_pose(c));
  pkm::casefile::FeSpec fe = c.fe;
  adjust(fe);
  long long dofs = 0;
  for (auto _ : state) {
    auto r = pkm::pipeline::evaluate_fe(c, fe, st, Eigen::Vector3d::Zero());
    dofs = r->analysis->dofs().size();
    benchmark::DoNotOptimize(r->condensation.stiffness);
  }
  state.counters["dofs"] = static_cast<double>(dofs);
}

// Arg: elements per link.
void BM_BeamLegBuildSolveCondense(benchmark::State& state) {
  run_leg(state, [&state](pkm::casefile::FeSpec& fe) { fe.elements_per_link = static_cast<int>(state.range(0)); });
}
BENCHMARK(BM_BeamLegBuildSolveCondense)->Arg(1)->Arg(8)->Arg(20)->Unit(benchmark::kMicrosecond);

// The solid leg (three tet10 tubes) of about 300k DOFs. Arg: element size in 0.1 mm.
void BM_SolidLegBuildSolveCondense(benchmark::State& state) {
  run_leg(state, [&state](pkm::casefile::FeSpec& fe) {
    fe.discretisation = pkm::casefile::FeDiscretisation::solid;
    fe.solid.element_size_m = static_cast<double>(state.range(0)) * 1e-4;
  });
}
BENCHMARK(BM_SolidLegBuildSolveCondense)->Arg(18)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
