// The tet10 tube pipeline (assembly + ordering + factorization + solve) and the
// factorization's GFLOP/s against the machine's dense GEMM rate (OpenBLAS dgemm).
// Arg = target element size in micrometres: 2000 -> ~80k DOFs, 800 -> ~700k DOFs.
#include <benchmark/benchmark.h>

#include <map>
#include <vector>

#include "fem/static_analysis.hpp"
#include "mesh/tube_mesher.hpp"

extern "C" void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const double* alpha,
                       const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace {

using namespace pkm;

void BM_DenseGemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> a(static_cast<std::size_t>(n) * n, 1.0), b(a), c(a.size(), 0.0);
  const double one = 1.0, zero = 0.0;
  for (auto _ : state) {
    dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n);
    benchmark::DoNotOptimize(c.data());
  }
  // GFLOP per iteration, turned into a rate by the framework.
  state.counters["GFLOP/s"] =
      benchmark::Counter(2e-9 * n * n * static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DenseGemm)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

const mesh::TubeMesh& tube(int size_um) {
  static std::map<int, mesh::TubeMesh> cache;
  auto it = cache.find(size_um);
  if (it == cache.end()) {
    mesh::TubeMeshOptions o;
    o.element = fem::SolidType::Tet10;
    o.element_size_m = size_um * 1e-6;
    it = cache.emplace(size_um, mesh::mesh_tube(o)).first;
  }
  return it->second;
}

void BM_TubeTet10Pipeline(benchmark::State& state) {
  const mesh::TubeMesh& t = tube(static_cast<int>(state.range(0)));
  const fem::IsotropicMaterial steel{2.03e11, 0.3};
  double factor_s = 0, flops = 0, nnz_l = 0, dofs = 0;
  for (auto _ : state) {
    mesh::TubeCantilever c = mesh::make_tube_cantilever(t, steel);
    fem::StaticAnalysis an(c.model);
    core::Vector6 f = core::Vector6::Zero();
    f[1] = 100.0;
    const auto s = an.solve(std::vector<fem::LoadCase>{{"Fy", {{c.reference, f}}}});
    benchmark::DoNotOptimize(s.displacements.data());
    factor_s = an.solver_stats().factor_seconds;
    flops = an.solver_stats().factor_flops;
    nnz_l = an.solver_stats().factor_nonzeros;
    dofs = static_cast<double>(an.solver_stats().n);
  }
  state.counters["dofs"] = dofs;
  state.counters["nnzL"] = nnz_l;
  state.counters["factor_s"] = factor_s;
  state.counters["factor_GFLOP/s"] = flops / factor_s * 1e-9;
}
BENCHMARK(BM_TubeTet10Pipeline)->Arg(2000)->Arg(800)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
