// A beam model of 60 Timoshenko elements (three 20-element limbs from the ground to a
// platform node, each tied to it by a spherical joint, and a stiff 6x6 drive spring per
// limb) condensed onto the platform's 6 DOFs: six load cases. The bar: < 100 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "fem/static_analysis.hpp"

namespace {

using namespace pkm::fem;

struct Leg {
  Model model;
  NodeId platform;
};

Leg make_leg(int elements_per_limb) {
  Leg leg;
  Model& m = leg.model;
  const BeamSection tube = BeamSection::circular_tube(0.010, 0.007, 0.3);
  const IsotropicMaterial steel{2.03e11, 0.3};
  leg.platform = m.add_node(Vec3(0, 0, 0.30));
  for (int limb = 0; limb < 3; ++limb) {
    const double phi = 2.0 * std::numbers::pi * limb / 3.0;
    const Vec3 base(0.12 * std::cos(phi), 0.12 * std::sin(phi), 0.0);
    const Vec3 top(0.05 * std::cos(phi), 0.05 * std::sin(phi), 0.30);
    const NodeId ground = m.add_node(base);
    m.add_support(ground, kAllDofs);
    const NodeId slider = m.add_node(base);
    Matrix6 k = Matrix6::Identity() * 1e9;
    k(0, 0) = 2e7;  // drive compliance along the local x (the actuator axis)
    m.add_spring(ground, slider, k, Mat3::Identity());
    NodeId prev = slider;
    for (int i = 1; i <= elements_per_limb; ++i) {
      const NodeId next = m.add_node(base + (top - base) * (static_cast<double>(i) / elements_per_limb));
      m.add_beam(prev, next, tube, steel, Vec3(-std::sin(phi), std::cos(phi), 0.0), BeamTheory::Timoshenko);
      prev = next;
    }
    const NodeId joint = m.add_node(top);
    m.add_joint(joint, prev, Mat3::Identity(), JointKind::Spherical);  // limb end follows the joint node
    m.add_rigid_link(leg.platform, joint);
  }
  return leg;
}

// Everything: constraint elimination, pattern, assembly, ordering, factorization, six solves.
void BM_BeamLegBuildAndCondense(benchmark::State& state) {
  Leg leg = make_leg(20);
  AnalysisOptions o;
  o.solver.backend = static_cast<SolverBackend>(state.range(0));
  for (auto _ : state) {
    StaticAnalysis an(leg.model, o);
    const Condensation c = an.condense(leg.platform);
    benchmark::DoNotOptimize(c.stiffness.data());
  }
  state.SetLabel(backend_name(o.solver.backend));
  state.counters["beams"] = static_cast<double>(leg.model.beams().size());
}
BENCHMARK(BM_BeamLegBuildAndCondense)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The pose-sweep path: same topology, new values: reassembly on the fixed pattern,
// numeric refactorization, six solves.
void BM_BeamLegUpdateAndCondense(benchmark::State& state) {
  Leg leg = make_leg(20);
  AnalysisOptions o;
  o.solver.backend = static_cast<SolverBackend>(state.range(0));
  StaticAnalysis an(leg.model, o);
  for (auto _ : state) {
    an.update();
    const Condensation c = an.condense(leg.platform);
    benchmark::DoNotOptimize(c.stiffness.data());
  }
  state.SetLabel(backend_name(o.solver.backend));
}
BENCHMARK(BM_BeamLegUpdateAndCondense)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The solve itself: numeric factorization of the assembled reduced matrix (symbolic
// analysis reused) and the six right-hand sides, through the LinearSolver interface.
void BM_BeamLegFactorizeAndSolveSix(benchmark::State& state) {
  Leg leg = make_leg(20);
  AnalysisOptions o;
  o.solver.backend = static_cast<SolverBackend>(state.range(0));
  StaticAnalysis an(leg.model, o);
  const SparseMatrix& k = an.reduced_stiffness();
  auto solver = make_linear_solver(o.solver);
  solver->factorize(k);
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Identity(k.rows(), 6);
  for (auto _ : state) {
    solver->factorize(k);
    const Eigen::MatrixXd x = solver->solve(rhs);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetLabel(backend_name(o.solver.backend));
  state.counters["dofs"] = static_cast<double>(k.rows());
}
BENCHMARK(BM_BeamLegFactorizeAndSolveSix)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
