// The joints pipeline on a coarse S joint (seconds; runs under ASan+UBSan): equilibrium of
// the bonded model, Maxwell-Betti symmetry, the unit-load fields against the condensed
// compliance (the loaded face moves rigidly with the reference node), the axial stress in
// the neck against F/A, and a ball pulled out of an open socket (fem::ContactError). The VTK
// writer is tested on a hand-made tet10 in joint_vtk_test.cpp: linking VTK into a test that
// meshes with Gmsh trips ASan inside libgmsh's own Eigen (a bad free in
// polynomialBasis/compute_inverse, an allocator mismatch between the two Eigen builds).
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "fem/static_analysis.hpp"
#include "joints/bonded_extraction.hpp"
#include "joints/joint_contact.hpp"
#include "mesh/joint_models.hpp"

// LeakSanitizer: Gmsh 4.8 leaks a few small objects in meshGFace (surface meshing of the
// OCC sphere patches; about 3 kB per mesh, third-party). Suppressed for libgmsh only, so
// that a leak of this project's code still fails the sanitizer run. Default visibility: the
// sanitizer runtime looks the hook up dynamically (the sanitizer build hides pkm symbols).
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions();
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions() {
  return "leak:libgmsh.so\n";
}

namespace pkm::joints {
namespace {

mesh::SphericalJointOptions coarse() {
  mesh::SphericalJointOptions o;
  o.mesh.element_size_m = 3.0e-3;
  o.mesh.interface_element_size_m = 1.5e-3;
  return o;
}

class CoarseSphericalJoint : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { joint_ = new mesh::JointMesh(mesh::mesh_spherical_joint(coarse())); }
  static void TearDownTestSuite() { delete joint_; }
  static inline mesh::JointMesh* joint_ = nullptr;
};

TEST_F(CoarseSphericalJoint, ReactionsBalanceTheLoadAndTheComplianceIsSymmetric) {
  const mesh::JointModel jm = mesh::make_bonded_joint_model(*joint_);
  fem::StaticAnalysis an(jm.model);
  core::Vector6 f;
  f << 30.0, -20.0, 100.0, 0.0, 0.0, 0.0;  // N, through the joint centre
  const std::vector<fem::LoadCase> cases{{"oblique", {{jm.reference, f}}}};
  const auto sol = an.solve(cases);
  fem::Vec3 force = fem::Vec3::Zero(), moment = fem::Vec3::Zero();
  for (std::int32_t n : joint_->mounting_nodes) {
    const fem::NodeId id = jm.mesh_nodes[static_cast<std::size_t>(n)];
    const fem::Vec3 r = an.reaction(sol, id, 0).head<3>();
    force += r;
    moment += jm.model.node(id).position.cross(r);
  }
  // Statics: the mounting reactions carry the load and its moment about the origin (the
  // load passes through the centre at the origin: zero moment).
  EXPECT_LT((force + f.head<3>()).norm(), 1e-8 * f.norm());
  EXPECT_LT(moment.norm(), 1e-8 * f.norm() * 0.01);
  const auto c = an.condense(jm.reference);
  EXPECT_LT(c.symmetry_error, 1e-8);
  EXPECT_GT(c.stiffness.diagonal().minCoeff(), 0.0);
}

TEST_F(CoarseSphericalJoint, FieldsAgreeWithTheCondensedComplianceAndTheNeckStress) {
  const joints::JointStiffness s = joints::extract_bonded_stiffness(*joint_, true);
  ASSERT_EQ(s.direction_ids.size(), 2u);
  const auto nn = static_cast<Eigen::Index>(joint_->mesh.nodes.size());
  ASSERT_EQ(s.displacement_m.rows(), 3 * nn);
  ASSERT_EQ(s.displacement_m.cols(), 2);
  for (Eigen::Index d = 0; d < 2; ++d) {
    const fem::Vec3 dir = s.directions[static_cast<std::size_t>(d)];
    EXPECT_NEAR(1.0 / s.stiffness_n_per_m[static_cast<std::size_t>(d)],
                dir.dot(s.condensation.compliance.topLeftCorner<3, 3>() * dir),
                1e-12 / s.stiffness_n_per_m[static_cast<std::size_t>(d)]);
    // The rigidly coupled face: u = u_t + theta x (x - c), (u_t, theta) = C [d; 0].
    core::Vector6 load = core::Vector6::Zero();
    load.head<3>() = dir;
    const core::Vector6 ref = s.condensation.compliance * load;
    double worst = 0.0;
    for (std::int32_t n : joint_->loaded_nodes) {
      const fem::Vec3 x = joint_->mesh.nodes[static_cast<std::size_t>(n)];
      const fem::Vec3 expected = ref.head<3>() + ref.tail<3>().cross(x - joint_->centre);
      worst = std::max(worst, (s.displacement_m.block<3, 1>(3 * n, d) - expected).norm());
    }
    EXPECT_LT(worst, 1e-9 * ref.head<3>().norm());
  }
  // Axial 1 N: the neck (z from sqrt(r_b^2 - r_n^2) = 4 mm to the loaded face at 12 mm)
  // carries sigma_zz = F / (pi r_n^2); at mid-neck, 4 mm (2/3 of a diameter) from both
  // ends, Saint-Venant leaves it uniform: median von Mises of the nodes at 7.5 < z < 8.5 mm.
  const double rn = 0.5 * coarse().neck_diameter_m;
  const double sigma = 1.0 / (std::numbers::pi * rn * rn);
  std::vector<double> vm;
  for (Eigen::Index i = 0; i < nn; ++i) {
    const double z = joint_->mesh.nodes[static_cast<std::size_t>(i)].z();
    if (z > 7.5e-3 && z < 8.5e-3) vm.push_back(s.von_mises_pa(i, 1));
  }
  ASSERT_GT(vm.size(), 5u);
  std::nth_element(vm.begin(), vm.begin() + static_cast<std::ptrdiff_t>(vm.size() / 2), vm.end());
  EXPECT_NEAR(vm[vm.size() / 2], sigma, 0.05 * sigma);
}

// A frictionless ball pulled out of an open socket (housing_top below the equator) has no
// contact to carry the load: the contact solve reports it.
TEST(SphericalContact, BallPulledOutOfAnOpenSocketCannotBeCarried) {
  mesh::SphericalJointOptions o = coarse();
  o.housing_top_m = -1.0e-3;  // the socket ends below the equator: nothing holds the ball up
  const mesh::JointMesh j = mesh::mesh_spherical_joint(o);
  try {
    (void)joint_contact_load_deflection(j, fem::Vec3(0, 0, 1), {1000.0}, JointContactOptions{});
    ADD_FAILURE() << "no fem::ContactError";
  } catch (const fem::ContactError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot carry the load"), std::string::npos) << e.what();
  }
}

// One uniform split (mesh.uniform_splits = 1) of the coarse S joint is the same mesh with every
// tet cut into 8: exactly 8x the elements per part, and every corner node of the unsplit mesh
// is a node of the split one at the same place (nested meshes; the split's new nodes on
// curved faces sit on the geometry, so the meshed part volumes get closer to the exact ones).
TEST(JointMeshing, AUniformSplitIsTheSameMeshCutIntoEight) {
  mesh::SphericalJointOptions o = coarse();
  const mesh::JointMesh a = mesh::mesh_spherical_joint(o);
  o.mesh.uniform_splits = 1;
  const mesh::JointMesh b = mesh::mesh_spherical_joint(o);
  EXPECT_DOUBLE_EQ(o.mesh.effective_element_size_m(), 0.5 * coarse().mesh.element_size_m);
  for (int part = 0; part < 2; ++part) {
    const auto na = std::count(a.element_part.begin(), a.element_part.end(), part);
    const auto nb = std::count(b.element_part.begin(), b.element_part.end(), part);
    EXPECT_EQ(nb, 8 * na) << a.part_names[static_cast<std::size_t>(part)];
  }
  auto key = [](const fem::Vec3& p) {
    return std::array<long long, 3>{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
  };
  std::set<std::array<long long, 3>> fine;
  for (const auto& p : b.mesh.nodes) fine.insert(key(p));
  std::size_t corners = 0, found = 0;
  std::set<std::int32_t> seen;
  for (const auto& el : a.mesh.elements) {
    for (std::size_t i = 0; i < 4; ++i) {
      if (!seen.insert(el[i]).second) continue;
      ++corners;
      found += fine.count(key(a.mesh.nodes[static_cast<std::size_t>(el[i])]));
    }
  }
  EXPECT_EQ(found, corners);
  // The meshed volume of the ball stud approaches the exact one.
  auto volume = [](const mesh::JointMesh& j, int part) {  // of the straight-sided corner tetrahedra
    double v = 0.0;
    for (std::size_t e = 0; e < j.mesh.elements.size(); ++e) {
      if (j.element_part[e] != part) continue;
      const auto& el = j.mesh.elements[e];
      auto x = [&](std::size_t i) -> const fem::Vec3& { return j.mesh.nodes[static_cast<std::size_t>(el[i])]; };
      v += std::abs((x(1) - x(0)).cross(x(2) - x(0)).dot(x(3) - x(0))) / 6.0;
    }
    return v;
  };
  const double exact = a.part_volumes_m3[0];
  const double va = volume(a, 0), vb = volume(b, 0);
  std::printf("stud volume of the straight-sided corner tets: %.6e (unsplit), %.6e (split), exact %.6e m^3\n", va, vb,
              exact);
  EXPECT_LT(std::abs(vb - exact), std::abs(va - exact));
}

}  // namespace
}  // namespace pkm::joints
