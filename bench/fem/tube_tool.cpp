// Side-by-side benchmark driver for pkmfem vs CalculiX on the tet10 tube (used by
// compare_ccx.sh; each phase runs in its own process so that peak memory is its own).
//   tube_tool prepare <element_size_m> <dir>   mesh with Gmsh, write <dir>/mesh.bin and
//                                              the C3D10 deck <dir>/tube.inp (one load case)
//   tube_tool solve <dir> [backend] [ordering] read mesh.bin, then time model build +
//                                              assembly + ordering + factorization + solve
//   tube_tool gemm [n]                         OpenBLAS dgemm rate (the machine's dense peak)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "fem/static_analysis.hpp"
#include "mesh/tube_mesher.hpp"
#include "tests/support/ccx_deck.hpp"

extern "C" void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const double* alpha,
                       const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace {

using namespace pkm;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

template <class T>
void put(std::ofstream& o, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  o.write(reinterpret_cast<const char*>(&n), sizeof n);
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
std::vector<T> get(std::ifstream& i) {
  std::uint64_t n = 0;
  i.read(reinterpret_cast<char*>(&n), sizeof n);
  std::vector<T> v(n);
  i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  return v;
}

const fem::IsotropicMaterial kSteel{2.03e11, 0.3};

int prepare(double h, const std::string& dir) {
  mesh::TubeMeshOptions o;
  o.element = fem::SolidType::Tet10;
  o.element_size_m = h;
  mesh::TubeMesh tube = mesh::mesh_tube(o);
  for (fem::Vec3& p : tube.mesh.nodes)
    for (int k = 0; k < 3; ++k) p[k] = mesh::ccx::round_trip(p[k]);
  const auto load = mesh::ccx::tip_force(tube, fem::Vec3(0, 100.0, 0), "Fy");
  mesh::ccx::write_deck(dir + "/tube", tube, kSteel, {load});
  std::ofstream out(dir + "/mesh.bin", std::ios::binary);
  std::vector<double> xyz;
  for (const auto& p : tube.mesh.nodes) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  std::vector<std::int32_t> conn;
  for (const auto& e : tube.mesh.elements) conn.insert(conn.end(), e.begin(), e.begin() + 10);
  std::vector<double> f;
  std::vector<std::int32_t> fn;
  for (const auto& [n, v] : load.forces) {
    fn.push_back(n);
    f.insert(f.end(), {v.x(), v.y(), v.z()});
  }
  put(out, xyz);
  put(out, conn);
  put(out, tube.root_nodes);
  put(out, fn);
  put(out, f);
  std::printf("prepared: %zu nodes, %zu tet10, %zu root nodes, %zu tip nodes\n", tube.mesh.nodes.size(),
              tube.mesh.elements.size(), tube.root_nodes.size(), tube.tip_nodes.size());
  return 0;
}

int solve(const std::string& dir, const std::string& backend, const std::string& ordering) {
  std::ifstream in(dir + "/mesh.bin", std::ios::binary);
  const auto xyz = get<double>(in);
  const auto conn = get<std::int32_t>(in);
  const auto root = get<std::int32_t>(in);
  const auto fn = get<std::int32_t>(in);
  const auto f = get<double>(in);
  fem::AnalysisOptions opt;
  if (backend == "cholmod-simplicial") opt.solver.backend = fem::SolverBackend::CholmodSimplicial;
  if (backend == "umfpack") opt.solver.backend = fem::SolverBackend::Umfpack;
  if (ordering == "metis") opt.solver.ordering = fem::Ordering::Metis;
  if (ordering == "amd") opt.solver.ordering = fem::Ordering::Amd;

  const auto t0 = Clock::now();
  fem::Model m;
  const int mat = m.add_solid_material(kSteel);
  for (std::size_t i = 0; i < xyz.size() / 3; ++i) m.add_node(fem::Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]), 3);
  for (std::size_t e = 0; e < conn.size() / 10; ++e)
    m.add_solid(fem::SolidType::Tet10, mat, std::span<const fem::NodeId>(conn.data() + 10 * e, 10));
  for (std::int32_t n : root) m.add_support(n, fem::kTranslations);
  fem::LoadCase lc{"Fy", {}};
  for (std::size_t i = 0; i < fn.size(); ++i) {
    core::Vector6 v = core::Vector6::Zero();
    v.head<3>() = fem::Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    lc.loads.push_back({fn[i], v});
  }
  const double t_model = since(t0);
  const auto t1 = Clock::now();
  fem::StaticAnalysis an(m, opt);
  const double t_setup = since(t1);
  const auto t2 = Clock::now();
  const auto s = an.solve(std::vector<fem::LoadCase>{lc});
  const double t_solve = since(t2);
  const double total = since(t0);
  double mean_uy = 0.0;
  for (std::int32_t n : fn) mean_uy += an.displacement(s, n, 0)[1];
  mean_uy /= static_cast<double>(fn.size());
  const auto& st = an.solver_stats();
  std::printf("pkmfem %s (ordering %s): dofs %lld, nnz(K upper) %lld, nnz(L) %.4g\n",
              fem::backend_name(opt.solver.backend), ordering.c_str(), static_cast<long long>(st.n),
              static_cast<long long>(st.matrix_nonzeros), st.factor_nonzeros);
  std::printf(
      "pkmfem time: model %.3f s, T+pattern+assembly+ordering+factorization %.3f s (ordering+symbolic %.3f, "
      "numeric factorization %.3f), solve %.3f s, total %.3f s\n",
      t_model, t_setup, st.analyze_seconds, st.factor_seconds, t_solve, total);
  std::printf("pkmfem factorization: %.4g flop, %.2f GFLOP/s\n", st.factor_flops,
              st.factor_flops / st.factor_seconds * 1e-9);
  std::printf("pkmfem backward error %.3e, relative residual %.3e\n", s.backward_error[0], s.relative_residual[0]);
  std::printf("pkmfem mean tip uy %.12e m\n", mean_uy);
  std::printf("pkmfem peak RSS %.1f MiB\n", peak_rss_mib());
  std::printf("PKM_TOTAL_SECONDS %.4f\nPKM_PEAK_MIB %.1f\nPKM_MEAN_TIP_UY %.12e\n", total, peak_rss_mib(), mean_uy);
  return 0;
}

int gemm(int n) {
  std::vector<double> a(static_cast<std::size_t>(n) * n, 1.0), b(a), c(a.size(), 0.0);
  const double one = 1.0, zero = 0.0;
  dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n);  // warm-up
  const auto t = Clock::now();
  const int reps = 3;
  for (int r = 0; r < reps; ++r) dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n);
  const double s = since(t) / reps;
  std::printf("OpenBLAS dgemm n=%d: %.2f GFLOP/s\nPKM_GEMM_GFLOPS %.2f\n", n, 2.0 * n * n * n / s * 1e-9,
              2.0 * n * n * n / s * 1e-9);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "prepare" && argc == 4) return prepare(std::stod(argv[2]), argv[3]);
    if (cmd == "solve" && argc >= 3) {
      return solve(argv[2], argc > 3 ? argv[3] : "cholmod-supernodal", argc > 4 ? argv[4] : "default");
    }
    if (cmd == "gemm") return gemm(argc > 2 ? std::stoi(argv[2]) : 3000);
    std::fprintf(stderr,
                 "usage: tube_tool prepare <h_m> <dir> | solve <dir> [backend] [default|metis|amd] | gemm [n]\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tube_tool: %s\n", e.what());
    return 1;
  }
}
