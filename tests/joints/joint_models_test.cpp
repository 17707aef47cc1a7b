// The parametric S and R joint solids (mesh/joint_models.hpp) and their bonded stiffness,
// against closed forms: the meshed volumes against the CSG volumes, global equilibrium of
// the reactions, Maxwell-Betti symmetry, the exact solution's mirror/axial symmetries, and
// complementary-energy bounds of the free neck.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/solid_shapes.hpp"
#include "fem/static_analysis.hpp"
#include "joints/bonded_extraction.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::mesh {
namespace {

using joints::extract_bonded_stiffness;
using joints::JointStiffness;

constexpr double kPi = std::numbers::pi;

// Sum over elements of the 4-point integral of det J (curved tet10).
double mesh_volume(const JointMesh& j, std::int32_t part) {
  double v = 0.0;
  for (std::size_t e = 0; e < j.mesh.elements.size(); ++e) {
    if (j.element_part[e] != part) continue;
    Eigen::Matrix<double, 3, 10> x;
    for (int a = 0; a < 10; ++a)
      x.col(a) = j.mesh.nodes[static_cast<std::size_t>(j.mesh.elements[e][static_cast<std::size_t>(a)])];
    for (const auto& q : fem::Tet10::quadrature)
      v += q.weight * (x * fem::Tet10::gradients(Eigen::Vector3d(q.xi, q.eta, q.zeta))).determinant();
  }
  return v;
}

// Volume of the sphere of radius r between heights a and b (|a|, |b| <= r).
double sphere_slab(double r, double a, double b) {
  return kPi * (r * r * (b - a) - (b * b * b - a * a * a) / 3.0);
}

// P-wave modulus: the least complementary energy density for a given sigma_zz is
// sigma_zz^2 / (2 M) (the other stresses free), M = E (1 - nu) / ((1 + nu)(1 - 2 nu)).
double p_wave_modulus(const fem::IsotropicMaterial& m) {
  const double nu = m.poisson_ratio;
  return m.youngs_modulus_pa * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
}

class SphericalJoint : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { joint_ = new JointMesh(mesh_spherical_joint(options_)); }
  static void TearDownTestSuite() { delete joint_; }
  static inline SphericalJointOptions options_{};
  static inline JointMesh* joint_ = nullptr;
};

TEST_F(SphericalJoint, MeshedPartVolumesEqualTheConstructiveGeometry) {
  const auto& o = options_;
  const double rb = o.ball_diameter_m / 2, rn = o.neck_diameter_m / 2, rh = o.housing_diameter_m / 2;
  const double ze = std::sqrt(rb * rb - rn * rn);
  const double stud = 4.0 / 3.0 * kPi * rb * rb * rb + kPi * rn * rn * (o.stud_length_m - ze) - sphere_slab(rb, ze, rb);
  const double housing = kPi * rh * rh * (o.housing_depth_m + o.housing_top_m) - sphere_slab(rb, -rb, o.housing_top_m);
  ASSERT_EQ(joint_->part_names.size(), 2u);
  EXPECT_NEAR(joint_->part_volumes_m3[0], stud, 1e-9 * stud);
  EXPECT_NEAR(joint_->part_volumes_m3[1], housing, 1e-9 * housing);
  // Isoparametric curved tets: the geometric error is O(h^3) relative, well under 1e-3 here.
  EXPECT_NEAR(mesh_volume(*joint_, 0), stud, 1e-3 * stud);
  EXPECT_NEAR(mesh_volume(*joint_, 1), housing, 1e-3 * housing);
  EXPECT_FALSE(joint_->interface_nodes.empty());
  // Every interface node lies on the ball's sphere and below the housing top.
  for (std::int32_t n : joint_->interface_nodes) {
    const fem::Vec3& p = joint_->mesh.nodes[static_cast<std::size_t>(n)];
    EXPECT_NEAR(p.norm(), rb, 1e-6 * rb);
    EXPECT_LE(p.z(), o.housing_top_m + 1e-9);
  }
  for (std::int32_t n : joint_->mounting_nodes)
    EXPECT_NEAR(joint_->mesh.nodes[static_cast<std::size_t>(n)].z(), -o.housing_depth_m, 1e-9);
  for (std::int32_t n : joint_->loaded_nodes)
    EXPECT_NEAR(joint_->mesh.nodes[static_cast<std::size_t>(n)].z(), o.stud_length_m, 1e-9);
}

TEST_F(SphericalJoint, BondedReactionsBalanceTheLoadAndTheStiffnessObeysTheNeckBounds) {
  const JointModel jm = make_bonded_joint_model(*joint_);
  fem::StaticAnalysis an(jm.model);
  const double f = 1000.0;
  std::vector<fem::LoadCase> cases{{"radial", {{jm.reference, (core::Vector6() << f, 0, 0, 0, 0, 0).finished()}}},
                                   {"axial", {{jm.reference, (core::Vector6() << 0, 0, f, 0, 0, 0).finished()}}}};
  const fem::StaticSolution s = an.solve(cases);
  for (Eigen::Index c = 0; c < 2; ++c) {
    fem::Vec3 sum = fem::Vec3::Zero();
    for (std::int32_t n : joint_->mounting_nodes)
      sum += an.reaction(s, jm.mesh_nodes[static_cast<std::size_t>(n)], c).head<3>();
    const fem::Vec3 load = cases[static_cast<std::size_t>(c)].loads[0].load.head<3>();
    EXPECT_LT((sum + load).norm(), 1e-8 * f) << "case " << c;
  }
  const JointStiffness k = extract_bonded_stiffness(*joint_);
  EXPECT_LT(k.condensation.symmetry_error, 1e-8);
  ASSERT_EQ(k.stiffness_n_per_m.size(), 2u);
  // Axisymmetry of the exact solution: y behaves as x.
  const double ky = 1.0 / k.condensation.compliance(1, 1);
  EXPECT_NEAR(ky, k.stiffness_n_per_m[0], 0.02 * k.stiffness_n_per_m[0]);
  // Complementary energy of the free neck z in [z_e, L] alone (each section carries the
  // resultant: axial F, or moment F z about the centre): C_axial >= (L - z_e) / (M A),
  // C_radial >= (L^3 - z_e^3) / (3 M I).
  const auto& o = options_;
  const double rb = o.ball_diameter_m / 2, rn = o.neck_diameter_m / 2, L = o.stud_length_m;
  const double ze = std::sqrt(rb * rb - rn * rn);
  const double a = kPi * rn * rn, i = kPi * std::pow(rn, 4) / 4, m = p_wave_modulus(o.stud_material);
  EXPECT_LT(k.stiffness_n_per_m[1], m * a / (L - ze));
  EXPECT_LT(k.stiffness_n_per_m[0], 3 * m * i / (L * L * L - ze * ze * ze));
  EXPECT_GT(k.stiffness_n_per_m[0], 0.0);
  std::printf("S joint bonded: %lld DOFs, k_radial = %.4e N/m, k_axial = %.4e N/m, %.2f s\n",
              static_cast<long long>(k.num_dofs), k.stiffness_n_per_m[0], k.stiffness_n_per_m[1], k.solve_seconds);
}

class RevoluteJoint : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { joint_ = new JointMesh(mesh_revolute_joint(options_)); }
  static void TearDownTestSuite() { delete joint_; }
  static inline RevoluteJointOptions options_{};
  static inline JointMesh* joint_ = nullptr;
};

TEST_F(RevoluteJoint, MeshedPartVolumesEqualTheConstructiveGeometry) {
  const auto& o = options_;
  const double rp = o.pin_diameter_m / 2, re = o.eye_outer_diameter_m / 2, rl = o.lug_outer_diameter_m / 2;
  const double pin = kPi * rp * rp * (o.eye_thickness_m + 2 * o.axial_gap_m + 2 * o.lug_thickness_m);
  // Half disc above (eye) or below (lug) the centre plus the box, minus the bore.
  const double eye = o.eye_thickness_m * (0.5 * kPi * re * re + 2 * re * o.arm_length_m - kPi * rp * rp);
  const double lug = o.lug_thickness_m * (0.5 * kPi * rl * rl + 2 * rl * o.lug_height_m - kPi * rp * rp);
  ASSERT_EQ(joint_->part_names.size(), 4u);
  const double expected[4] = {pin, eye, lug, lug};
  for (std::int32_t p = 0; p < 4; ++p) {
    EXPECT_NEAR(joint_->part_volumes_m3[static_cast<std::size_t>(p)], expected[p], 1e-9 * expected[p]) << p;
    EXPECT_NEAR(mesh_volume(*joint_, p), expected[p], 1e-3 * expected[p]) << p;
  }
  for (std::int32_t n : joint_->interface_nodes) {
    const fem::Vec3& p = joint_->mesh.nodes[static_cast<std::size_t>(n)];
    EXPECT_NEAR(std::hypot(p.x(), p.z()), rp, 1e-6 * rp);
    // Not in the axial gaps between the eye and the lugs.
    const double y = std::abs(p.y());
    EXPECT_FALSE(y > o.eye_thickness_m / 2 + 1e-9 && y < o.eye_thickness_m / 2 + o.axial_gap_m - 1e-9) << y;
  }
}

TEST_F(RevoluteJoint, BondedReactionsBalanceAndTheMirrorPlaneDecouplesTheAxis) {
  const JointModel jm = make_bonded_joint_model(*joint_);
  fem::StaticAnalysis an(jm.model);
  const double f = 1000.0;
  const char* names[3] = {"fx", "fy", "fz"};
  std::vector<fem::LoadCase> cases;
  for (int d = 0; d < 3; ++d) {
    core::Vector6 w = core::Vector6::Zero();
    w(d) = f;
    cases.push_back({names[d], {{jm.reference, w}}});
  }
  const fem::StaticSolution s = an.solve(cases);
  for (Eigen::Index c = 0; c < 3; ++c) {
    fem::Vec3 sum = fem::Vec3::Zero();
    for (std::int32_t n : joint_->mounting_nodes)
      sum += an.reaction(s, jm.mesh_nodes[static_cast<std::size_t>(n)], c).head<3>();
    EXPECT_LT((sum + cases[static_cast<std::size_t>(c)].loads[0].load.head<3>()).norm(), 1e-8 * f) << c;
  }
  const JointStiffness k = extract_bonded_stiffness(*joint_);
  EXPECT_LT(k.condensation.symmetry_error, 1e-8);
  ASSERT_EQ(k.stiffness_n_per_m.size(), 3u);
  for (double v : k.stiffness_n_per_m) EXPECT_GT(v, 0.0);
  // The geometry is symmetric about y = 0: an axial force moves the centre along y only
  // (to the mesh's asymmetry).
  const core::Matrix6& c = k.condensation.compliance;
  EXPECT_LT(std::abs(c(0, 1)), 0.02 * std::sqrt(c(0, 0) * c(1, 1)));
  EXPECT_LT(std::abs(c(2, 1)), 0.02 * std::sqrt(c(2, 2) * c(1, 1)));
  std::printf("R joint bonded: %lld DOFs, k_along = %.4e, k_across = %.4e, k_axial = %.4e N/m, %.2f s\n",
              static_cast<long long>(k.num_dofs), k.stiffness_n_per_m[0], k.stiffness_n_per_m[1],
              k.stiffness_n_per_m[2], k.solve_seconds);
}

}  // namespace
}  // namespace pkm::mesh
