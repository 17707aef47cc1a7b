// 6x6 springs against hand solutions: a node on a grounded spring in a rotated frame, and
// two springs in series.
#include "fem/spring6.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "fem/error.hpp"
#include "fem/static_analysis.hpp"

namespace pkm::fem {
namespace {

Matrix6 full_local_stiffness() {
  // Symmetric positive definite with coupling terms (hand-made).
  Matrix6 k = Matrix6::Zero();
  k.diagonal() << 3e6, 5e6, 7e6, 2e3, 4e3, 6e3;
  k(0, 4) = k(4, 0) = 1e4;
  k(1, 5) = k(5, 1) = -2e4;
  return k;
}

Mat3 rotated_frame() {
  return Eigen::AngleAxisd(0.7, Vec3(0.2, -0.4, 1.0).normalized()).toRotationMatrix();
}

TEST(Spring6, GroundSpringInRotatedFrame) {
  Model m;
  const NodeId a = m.add_node(Vec3(0.1, 0.2, 0.3));
  m.add_spring(a, SpringElement::kGround, full_local_stiffness(), rotated_frame());
  Vector6 f;
  f << 10.0, -3.0, 4.0, 0.2, -0.1, 0.05;
  StaticAnalysis an(m);
  const auto s = an.solve(std::vector<LoadCase>{{"f", {{a, f}}}});
  // Hand solution: local load Q^T f, local displacement k^-1 Q^T f, back with Q.
  const Mat3 q = rotated_frame();
  Vector6 fl;
  fl << q.transpose() * f.head<3>(), q.transpose() * f.tail<3>();
  const Vector6 ul = full_local_stiffness().inverse() * fl;
  Vector6 want;
  want << q * ul.head<3>(), q * ul.tail<3>();
  EXPECT_LT((an.displacement(s, a, 0) - want).norm(), 1e-12 * want.norm());
  // Reaction at the grounded spring balances the load: K u - f = 0 at a free node.
  EXPECT_LT(an.reaction(s, a, 0).norm(), 1e-9 * f.norm());
}

TEST(Spring6, SeriesSpringsAddCompliances) {
  Model m;
  const NodeId g = m.add_node(Vec3::Zero());
  const NodeId b = m.add_node(Vec3::Zero());
  const NodeId c = m.add_node(Vec3::Zero());
  m.add_support(g, kAllDofs);
  const Matrix6 k1 = full_local_stiffness();
  const Matrix6 k2 = 2.5 * full_local_stiffness();
  m.add_spring(g, b, k1, rotated_frame());
  m.add_spring(b, c, k2, rotated_frame());
  StaticAnalysis an(m);
  const Condensation cond = an.condense(c);
  // Series: C = Q (k1^-1 + k2^-1) Q^T.
  Matrix6 p = Matrix6::Zero();
  p.topLeftCorner<3, 3>() = rotated_frame();
  p.bottomRightCorner<3, 3>() = rotated_frame();
  const Matrix6 want = p * (k1.inverse() + k2.inverse()) * p.transpose();
  EXPECT_LT((cond.compliance - want).norm(), 1e-10 * want.norm());
  EXPECT_LT(cond.symmetry_error, 1e-12);
}

TEST(Spring6, RejectsAsymmetricOrIndefiniteStiffness) {
  Model m;
  const NodeId a = m.add_node(Vec3::Zero());
  Matrix6 k = full_local_stiffness();
  k(0, 1) = 5.0;
  EXPECT_THROW(m.add_spring(a, SpringElement::kGround, k), InputError);
  k = full_local_stiffness();
  k(2, 2) = -1.0;
  EXPECT_THROW(m.add_spring(a, SpringElement::kGround, k), InputError);
}

}  // namespace
}  // namespace pkm::fem
