// Issue 6's performance bar: one bonded joint-stiffness extraction (Gmsh meshing, assembly,
// CHOLMOD factorization, condensation at the joint centre) at a few hundred thousand DOFs
// in under 2 minutes on this machine. Arg: refinement level of cases/joints_default.toml
// (element sizes 1.5 / 0.6 mm divided by 2^(level/3)); counters: DOFs, mesh and solve seconds.
#include <benchmark/benchmark.h>

#include <chrono>

#include "cases/case_file.hpp"
#include "cases/joints_section.hpp"
#include "mesh/joint_models.hpp"

namespace {

template <class Options, class Mesher>
void run_joint(benchmark::State& state, const Options& o, Mesher mesher) {
  long long dofs = 0;
  double mesh_s = 0.0, solve_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto joint = mesher(o);
    mesh_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto s = pkm::mesh::extract_bonded_stiffness(joint);
    dofs = s.num_dofs;
    solve_s = s.solve_seconds;
    benchmark::DoNotOptimize(s.stiffness_n_per_m);
  }
  state.counters["dofs"] = static_cast<double>(dofs);
  state.counters["mesh_s"] = mesh_s;
  state.counters["solve_s"] = solve_s;
}

pkm::cases::JointsSpec spec() {
  return pkm::cases::load_case(std::string(PKM_SOURCE_DIR) + "/cases/joints_default.toml").joints;
}

void BM_SphericalJointBondedExtraction(benchmark::State& state) {
  run_joint(state, pkm::cases::spherical_at_level(spec(), static_cast<int>(state.range(0))),
            pkm::mesh::mesh_spherical_joint);
}
void BM_RevoluteJointBondedExtraction(benchmark::State& state) {
  run_joint(state, pkm::cases::revolute_at_level(spec(), static_cast<int>(state.range(0))),
            pkm::mesh::mesh_revolute_joint);
}
BENCHMARK(BM_SphericalJointBondedExtraction)->Arg(2)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_RevoluteJointBondedExtraction)->Arg(2)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
