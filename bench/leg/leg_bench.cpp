// Issue 5's beam-model figure: one pose of the leg built (Gmsh line mesh), solved for the
// six unit load cases and condensed to the 6x6 at the reference node.
#include <benchmark/benchmark.h>

#include "cases/case_file.hpp"
#include "cases/leg_evaluation.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace {

void BM_BeamLegBuildSolveCondense(benchmark::State& state) {
  const auto c = pkm::cases::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  const auto st = pkm::geometry::inverse_kinematics(c.mechanism, pkm::cases::resolve_pose(c));
  pkm::cases::FeSpec fe = c.fe;
  fe.elements_per_link = static_cast<int>(state.range(0));
  long long dofs = 0;
  for (auto _ : state) {
    auto r = pkm::cases::evaluate_fe(c, fe, st, Eigen::Vector3d::Zero());
    dofs = r->analysis->dofs().size();
    benchmark::DoNotOptimize(r->condensation.stiffness);
  }
  state.counters["dofs"] = static_cast<double>(dofs);
}
BENCHMARK(BM_BeamLegBuildSolveCondense)->Arg(1)->Arg(8)->Arg(20)->Unit(benchmark::kMicrosecond);

// Issue 5's solid figure: the solid leg (three tet10 tubes) of about 300k DOFs, built with
// Gmsh, solved for the six unit load cases and condensed.
void BM_SolidLegBuildSolveCondense(benchmark::State& state) {
  const auto c = pkm::cases::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  const auto st = pkm::geometry::inverse_kinematics(c.mechanism, pkm::cases::resolve_pose(c));
  pkm::cases::FeSpec fe = c.fe;
  fe.discretisation = pkm::cases::FeDiscretisation::solid;
  fe.solid.element_size_m = static_cast<double>(state.range(0)) * 1e-4;
  long long dofs = 0;
  for (auto _ : state) {
    auto r = pkm::cases::evaluate_fe(c, fe, st, Eigen::Vector3d::Zero());
    dofs = r->analysis->dofs().size();
    benchmark::DoNotOptimize(r->condensation.stiffness);
  }
  state.counters["dofs"] = static_cast<double>(dofs);
}
// Arg: element size in 0.1 mm.
BENCHMARK(BM_SolidLegBuildSolveCondense)->Arg(18)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
