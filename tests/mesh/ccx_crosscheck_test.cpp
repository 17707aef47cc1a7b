// pkmfem against CalculiX 2.20 on the identical tet10 (C3D10) and hex20 (C3D20) tube
// meshes: same printed coordinates, same clamped root, same nodal tip loads. The tip
// displacements must agree to 1e-6 relative (measured: ~1e-9, the .dat print precision).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "fem/static_analysis.hpp"
#include "mesh/tube_mesher.hpp"
#include "tests/support/ccx_deck.hpp"
#include "tests/support/temp_folder.hpp"

namespace pkm::mesh {
namespace {

const fem::IsotropicMaterial kSteel{2.03e11, 0.3};

void cross_check(TubeMesh tube, const std::string& name) {
  for (fem::Vec3& p : tube.mesh.nodes)
    for (int k = 0; k < 3; ++k) p[k] = ccx::round_trip(p[k]);
  const std::vector<ccx::NodalForces> cases{ccx::tip_force(tube, fem::Vec3(0, 100.0, 0), "Fy"),
                                            ccx::tip_force(tube, fem::Vec3(1000.0, 0, 0), "Fx"),
                                            ccx::tip_torque(tube, 10.0, "Mx")};
  const std::filesystem::path dir = pkm::testing::fresh_temp_folder("ccx-" + name);
  const std::string base = (dir / "tube").string();
  ccx::write_deck(base, tube, kSteel, cases);
  ASSERT_EQ(ccx::run(base), 0) << "ccx failed; see " << base << ".log";
  const auto ccx_u = ccx::read_displacements(base);
  ASSERT_EQ(ccx_u.size(), cases.size());

  fem::Model m;
  const auto ids = add_to_model(tube.mesh, m, m.add_solid_material(kSteel));
  for (std::int32_t n : tube.root_nodes) m.add_support(ids[static_cast<std::size_t>(n)], fem::kTranslations);
  std::vector<fem::LoadCase> loads;
  for (const auto& c : cases) {
    fem::LoadCase lc{c.name, {}};
    for (const auto& [n, f] : c.forces) {
      core::Vector6 v = core::Vector6::Zero();
      v.head<3>() = f;
      lc.loads.push_back({ids[static_cast<std::size_t>(n)], v});
    }
    loads.push_back(lc);
  }
  fem::StaticAnalysis an(m);
  const auto s = an.solve(loads);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    // Tip quantity: the mean displacement along the load (Fx, Fy), the mean section
    // rotation (y u_z - z u_y) / r^2 under the torque.
    auto tip_quantity = [&](std::int32_t n, const fem::Vec3& u) {
      const fem::Vec3& p = tube.mesh.nodes[static_cast<std::size_t>(n)];
      if (c == 2) return (p.y() * u.z() - p.z() * u.y()) / (p.y() * p.y() + p.z() * p.z());
      return c == 0 ? u.y() : u.x();
    };
    double max_diff = 0.0, max_u = 0.0, mean_pkm = 0.0, mean_ccx = 0.0;
    ASSERT_EQ(ccx_u[c].size(), tube.tip_nodes.size());
    for (std::int32_t n : tube.tip_nodes) {
      const fem::Vec3 up = an.displacement(s, ids[static_cast<std::size_t>(n)], static_cast<Eigen::Index>(c)).head<3>();
      const fem::Vec3 uc = ccx_u[c].at(n);
      max_diff = std::max(max_diff, (up - uc).lpNorm<Eigen::Infinity>());
      max_u = std::max(max_u, uc.lpNorm<Eigen::Infinity>());
      mean_pkm += tip_quantity(n, up);
      mean_ccx += tip_quantity(n, uc);
    }
    const double mean_rel = std::abs(mean_pkm - mean_ccx) / std::abs(mean_ccx);
    std::cout << name << " " << cases[c].name << ": max |u_pkm - u_ccx| / max |u| = " << max_diff / max_u
              << ", mean tip quantity rel. diff = " << mean_rel << "\n";
    EXPECT_LT(max_diff / max_u, 1e-6) << cases[c].name;
    EXPECT_LT(mean_rel, 1e-6) << cases[c].name;
  }
}

TEST(CalculixCrossCheck, Tet10TubeTipDisplacementsAgree) {
  TubeMeshOptions o;
  o.element = fem::SolidType::Tet10;
  o.element_size_m = 2.5e-3;
  cross_check(mesh_tube(o), "tet10");
}

TEST(CalculixCrossCheck, Hex20TubeTipDisplacementsAgree) {
  TubeMeshOptions o;
  o.element = fem::SolidType::Hex20;
  o.circumferential_divisions = 16;
  o.radial_divisions = 2;
  o.axial_divisions = 60;
  cross_check(mesh_tube(o), "hex20");
}

}  // namespace
}  // namespace pkm::mesh
