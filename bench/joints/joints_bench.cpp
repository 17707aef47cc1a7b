// The performance bar: one bonded joint-stiffness extraction (Gmsh meshing, assembly,
// CHOLMOD factorization, condensation at the joint centre) at a few hundred thousand DOFs
// in under 2 minutes on this machine. Arg: refinement level of cases/joints_default.toml
// (element sizes 1.5 / 0.6 mm divided by 2^(level/3)); counters: DOFs, mesh and solve seconds.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "casefile/case_file.hpp"
#include "casefile/joints_section.hpp"
#include "joints/bonded_extraction.hpp"
#include "joints/contact_tangent.hpp"
#include "joints/joint_contact.hpp"
#include "joints/joint_extraction.hpp"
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
    const auto s = pkm::joints::extract_bonded_stiffness(joint);
    dofs = s.num_dofs;
    solve_s = s.solve_seconds;
    benchmark::DoNotOptimize(s.stiffness_n_per_m);
  }
  state.counters["dofs"] = static_cast<double>(dofs);
  state.counters["mesh_s"] = mesh_s;
  state.counters["solve_s"] = solve_s;
}

pkm::casefile::JointsSpec spec() {
  return pkm::casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/joints_default.toml").joints;
}

void BM_SphericalJointBondedExtraction(benchmark::State& state) {
  run_joint(state, pkm::casefile::spherical_at_level(spec(), static_cast<int>(state.range(0))),
            pkm::mesh::mesh_spherical_joint);
}
void BM_RevoluteJointBondedExtraction(benchmark::State& state) {
  run_joint(state, pkm::casefile::revolute_at_level(spec(), static_cast<int>(state.range(0))),
            pkm::mesh::mesh_revolute_joint);
}
BENCHMARK(BM_SphericalJointBondedExtraction)->Arg(2)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_RevoluteJointBondedExtraction)->Arg(2)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// One contact extraction (the bar: < 2 min at the default mesh): a joint at a contact
// level of cases/joints_contact.toml (Arg 0; level 2 is ~210k DOFs) and a clearance (Arg 1,
// micrometres), all its contact directions as `pkmfem joints` loads them
// (joints::contact_load_direction), the curve at 250, 625, 1000 N (the joints_contact.toml
// loads), the active set warm-started from the previous load, plus the bonded comparison.
// Counters: DOFs, the secant and tangent at 1 kN and the seconds per direction, the bonded
// value with the same BCs; over all loads, the active-set iterations, factorizations,
// low-rank update rows and the seconds of each (fem::ActiveSetMatrix::Cost).
template <class Options, class Mesher>
void run_contact(benchmark::State& state, const Options& o, Mesher mesher) {
  const auto mesh = mesher(o);
  pkm::joints::JointContactOptions co;
  co.clearance_m = static_cast<double>(state.range(1)) * 1e-6;
  std::vector<pkm::fem::Vec3> dirs;
  std::vector<std::string> names;
  for (const auto d : mesh.direction_ids) {
    dirs.push_back(pkm::joints::contact_load_direction(d));
    names.emplace_back(pkm::mesh::name(d));
  }
  std::vector<pkm::joints::JointContactCurve> curves;
  for (auto _ : state) {
    try {
      curves = pkm::joints::joint_contact_curves(mesh, dirs, names, {250.0, 625.0, 1000.0}, co);
    } catch (const pkm::fem::ContactError& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  state.counters["dofs"] = static_cast<double>(curves.front().dofs);
  int iterations = 0, factorizations = 0;
  double update_rows = 0.0, factor_s = 0.0, update_s = 0.0, solve_s = 0.0;
  for (const auto& c : curves) {
    state.counters["k_sec_" + c.direction_name] = c.steps.back().secant_n_per_m;
    state.counters["k_tan_" + c.direction_name] = c.steps.back().tangent_n_per_m;
    state.counters["k_bond_" + c.direction_name] = c.bonded_n_per_m;
    state.counters["s_" + c.direction_name] = c.seconds;
    for (const auto& st : c.steps) {
      iterations += st.iterations;
      factorizations += st.factorizations;
      update_rows += static_cast<double>(st.update_rows);
      factor_s += st.factor_seconds;
      update_s += st.update_seconds;
      solve_s += st.solve_seconds;
    }
  }
  state.counters["iterations"] = iterations;
  state.counters["factorizations"] = factorizations;
  state.counters["update_rows"] = update_rows;
  state.counters["factor_s"] = factor_s;
  state.counters["update_s"] = update_s;
  state.counters["solve_s"] = solve_s;
}
pkm::casefile::JointsSpec contact_spec() {
  return pkm::casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/joints_contact.toml").joints;
}
void BM_SphericalJointContactExtraction(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  run_contact(state, pkm::casefile::spherical_at_level(contact_spec(), level), pkm::mesh::mesh_spherical_joint);
}
void BM_RevoluteJointContactExtraction(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  run_contact(state, pkm::casefile::revolute_at_level(contact_spec(), level), pkm::mesh::mesh_revolute_joint);
}
BENCHMARK(BM_SphericalJointContactExtraction)
    ->Args({0, 0})
    ->Args({0, 5})
    ->Args({2, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_RevoluteJointContactExtraction)
    ->Args({0, 0})
    ->Args({0, 5})
    ->Args({2, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// The contact tangents the leg's `contact_tangent_solids` joints take (joints/contact_tangent.hpp)
// at the default joint meshes (level 0 of cases/joints_default.toml), 250 N, the link in
// compression (Arg 0) or tension (Arg 1): the meshing and the contact solves (S: one model; R:
// radial and thrust models).
// Counters: mesh and tangent seconds, the active nodes, and the matrix's diagonal (ux uy uz in
// N/m; R also rx, rz in N m/rad).
template <class Options, class Mesher>
void run_tangent(benchmark::State& state, const Options& o, Mesher mesher, pkm::mesh::JointType type) {
  pkm::joints::JointContactTangent t;
  double mesh_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto mesh = mesher(o);
    mesh_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pkm::joints::ContactTangentOptions to;
    to.link = state.range(0) == 0 ? pkm::mesh::LinkLoad::compression : pkm::mesh::LinkLoad::tension;
    t = pkm::joints::joint_contact_tangent(mesh, type, to);
  }
  state.counters["mesh_s"] = mesh_s;
  double tangent_s = 0.0;
  for (std::size_t i = 0; i < t.parts.size(); ++i) {
    tangent_s += t.parts[i].seconds;
    state.counters["active_" + std::to_string(i)] = static_cast<double>(t.parts[i].active_nodes);
  }
  state.counters["tangent_s"] = tangent_s;
  const char* names[] = {"k_ux", "k_uy", "k_uz", "k_rx", "k_ry", "k_rz"};
  for (int i = 0; i < 6; ++i)
    if (t.stiffness(i, i) != 0.0) state.counters[names[i]] = t.stiffness(i, i);
}
void BM_SphericalJointContactTangent(benchmark::State& state) {
  run_tangent(state, pkm::casefile::spherical_at_level(spec(), 0), pkm::mesh::mesh_spherical_joint,
              pkm::mesh::JointType::spherical);
}
void BM_RevoluteJointContactTangent(benchmark::State& state) {
  run_tangent(state, pkm::casefile::revolute_at_level(spec(), 0), pkm::mesh::mesh_revolute_joint,
              pkm::mesh::JointType::revolute);
}
BENCHMARK(BM_SphericalJointContactTangent)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_RevoluteJointContactTangent)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
