// Issue 6's performance bar: one bonded joint-stiffness extraction (Gmsh meshing, assembly,
// CHOLMOD factorization, condensation at the joint centre) at a few hundred thousand DOFs
// in under 2 minutes on this machine. Arg: refinement level of cases/joints_default.toml
// (element sizes 1.5 / 0.6 mm divided by 2^(level/3)); counters: DOFs, mesh and solve seconds.
#include <benchmark/benchmark.h>

#include <chrono>

#include "cases/case_file.hpp"
#include "cases/joints_section.hpp"
#include "mesh/joint_contact.hpp"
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

// Contact inside the S joint at a level (Arg 0) and a clearance (Arg 1, micrometres): the
// stud pressed into the socket (-z) at 250, 1000, 4000 N. Counters: the secant stiffness at
// each load, the tangent between 1000 and 4000 N, and the bonded stiffness with the same
// boundary conditions (reference rotations held).
void BM_SphericalJointContactLoadDeflection(benchmark::State& state) {
  const auto o = pkm::cases::spherical_at_level(spec(), static_cast<int>(state.range(0)));
  const auto joint = pkm::mesh::mesh_spherical_joint(o);
  pkm::mesh::JointContactOptions co;
  co.clearance_m = static_cast<double>(state.range(1)) * 1e-6;
  std::vector<pkm::mesh::ContactLoadStep> steps;
  for (auto _ : state) {
    steps = pkm::mesh::joint_contact_load_deflection(joint, pkm::fem::Vec3(0, 0, -1), {250.0, 1000.0, 4000.0}, co);
  }
  state.counters["dofs"] = static_cast<double>(3 * joint.mesh.nodes.size() + 3 * joint.interface_nodes.size() + 6);
  state.counters["k_sec_250N"] = steps[0].secant_n_per_m;
  state.counters["k_sec_1kN"] = steps[1].secant_n_per_m;
  state.counters["k_sec_4kN"] = steps[2].secant_n_per_m;
  state.counters["k_tan_4kN"] = steps[2].tangent_n_per_m;
  state.counters["active_4kN"] = static_cast<double>(steps[2].active_nodes);
  state.counters["paired"] = static_cast<double>(steps[2].paired_nodes);
  state.counters["iter_4kN"] = steps[2].iterations;
  state.counters["k_bonded"] = pkm::mesh::bonded_stiffness_same_bcs(joint, pkm::fem::Vec3(0, 0, -1));
}
BENCHMARK(BM_SphericalJointContactLoadDeflection)
    ->Args({0, 0})
    ->Args({0, 5})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
