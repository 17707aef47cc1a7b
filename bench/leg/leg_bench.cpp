// The leg's figures: one pose of the leg built with Gmsh, solved for the six unit load cases
// and condensed to the 6x6 at the reference node — the beam model, the solid model, and the
// solid model with its links as superelements (the build of the three link bodies of both
// configurations, then the cost of one pose).
#include <benchmark/benchmark.h>

#include <functional>

#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "mesh/superelement_cache.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"

namespace {

// Times evaluate_fe at the configuration-I home with the case's [fe] changed by `adjust`.
void run_leg(benchmark::State& state, const std::function<void(pkm::casefile::FeSpec&)>& adjust) {
  const auto c = pkm::casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  const auto st = pkm::geometry::inverse_kinematics(c.mechanism, pkm::casefile::resolve_pose(c));
  pkm::casefile::FeSpec fe = c.fe;
  adjust(fe);
  long long dofs = 0;
  for (auto _ : state) {
    auto r = pkm::pipeline::evaluate_fe(c, fe, st, pkm::analytic::StiffnessMatrix{});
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

// Building the superelements of both configurations (links of 280, 260 and 357 mm), tet10
// at `Arg` tenths of a mm, in memory (no disk cache): mesh, factorize, 6 solves per body.
void BM_ReducedLegBuildBothConfigurations(benchmark::State& state) {
  const auto c1 = pkm::casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  const auto props = pkm::pipeline::fe_properties(c1);
  pkm::mesh::LegSolidOptions o = c1.fe.solid;
  o.element_size_m = static_cast<double>(state.range(0)) * 1e-4;
  const auto& m = c1.mechanism;
  for (auto _ : state) {
    pkm::mesh::SuperelementCache cache;
    for (double l : {m.link_length_prrs_m, m.link_length_prps_config1_m, m.link_length_prps_config3_m})
      benchmark::DoNotOptimize(cache.link(pkm::mesh::link_body(l, props, o)));
    state.counters["bodies"] = cache.stats().built;
  }
}
BENCHMARK(BM_ReducedLegBuildBothConfigurations)->Arg(15)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// One pose of the reduced solid leg (tet10 1.5 mm links, superelements already built):
// the model of ~100 DOFs, assembly, factorization, six solves and the condensation.
void BM_ReducedLegPose(benchmark::State& state) {
  pkm::pipeline::use_superelement_folder("");
  auto reduced = [](pkm::casefile::FeSpec& fe) {
    fe.discretisation = pkm::casefile::FeDiscretisation::solid_reduced;
    fe.solid.element_size_m = 1.5e-3;
  };
  {  // build the bodies outside the timing
    const auto c = pkm::casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
    pkm::casefile::FeSpec fe = c.fe;
    reduced(fe);
    (void)pkm::pipeline::evaluate_fe(c, fe,
                                     pkm::geometry::inverse_kinematics(c.mechanism, pkm::casefile::resolve_pose(c)),
                                     pkm::analytic::StiffnessMatrix{});
  }
  run_leg(state, reduced);
}
BENCHMARK(BM_ReducedLegPose)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
