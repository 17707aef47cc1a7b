// The joints' contact tangent matrices (joints/contact_tangent.hpp) on coarse meshes (slow:
// several contact solves per joint). Checked against two things the tangent code does not
// compute:
//   - the load-deflection curve's difference quotient (joint_contact_curves, the stabilising
//     spring's share subtracted there) between two close loads along the preload, with the
//     same held DOFs: the tangent along that direction, 1 / (d^T K^-1 d);
//   - the bonded joint with the same held DOFs (its condensed 6x6 at the reference, the held
//     rows and columns dropped): contact relaxes the bonded interface (unilateral, no
//     tangential tie, finite penalty), so bonded - tangent is positive semi-definite;
//   - for the R joint's bore-and-thrust model, which no curve has: two direct solves of that
//     model along its preload.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fem/contact/contact.hpp"
#include "fem/static_analysis.hpp"
#include "joints/contact_tangent.hpp"

namespace pkm::joints {
namespace {

mesh::SphericalJointOptions coarse_spherical() {
  mesh::SphericalJointOptions o;
  o.mesh.element_size_m = 3.0e-3;
  o.mesh.interface_element_size_m = 1.5e-3;
  return o;
}

mesh::RevoluteJointOptions coarse_revolute() {
  mesh::RevoluteJointOptions o;
  o.mesh.element_size_m = 3.0e-3;
  o.mesh.interface_element_size_m = 1.2e-3;
  return o;
}

core::Matrix6 bonded_condensed(const mesh::JointMesh& j) {
  const mesh::JointModel jm = mesh::make_bonded_joint_model(j);
  fem::StaticAnalysis an(jm.model);
  return core::Matrix6(an.condense(jm.reference).stiffness);
}

Eigen::MatrixXd sub(const core::Matrix6& k, const std::vector<int>& dofs) {
  const auto n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd s(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      s(a, b) = k(dofs[static_cast<std::size_t>(a)], dofs[static_cast<std::size_t>(b)]);
  return s;
}

// The smallest eigenvalue of bonded - tangent over the largest of bonded.
double relative_min_eigenvalue_of_difference(const Eigen::MatrixXd& bonded, const Eigen::MatrixXd& tangent) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> diff(bonded - tangent), b(bonded);
  return diff.eigenvalues().minCoeff() / b.eigenvalues().maxCoeff();
}

// The curve's tangent along d between two loads 1 % apart at the preload (the set kept).
double curve_tangent(const mesh::JointMesh& j, const fem::Vec3& d, double preload, const JointContactOptions& o) {
  const auto steps = joint_contact_load_deflection(j, d, {preload, 1.01 * preload}, o);
  EXPECT_EQ(steps[0].active_nodes, steps[1].active_nodes);
  return steps[1].tangent_n_per_m;
}

double along(const Eigen::MatrixXd& k, Eigen::Index i) {
  return 1.0 / k.ldlt().solve(Eigen::VectorXd::Unit(k.rows(), i))(i);
}

TEST(ContactTangent, SphericalIsTheCurvesTangentAlongTheLinkAndBelowTheBondedJoint) {
  const mesh::JointMesh j = mesh::mesh_spherical_joint(coarse_spherical());
  ContactTangentOptions o;
  o.preload_n = 500.0;
  const JointContactTangent t = joint_contact_tangent(j, mesh::JointType::spherical, o);
  ASSERT_EQ(t.parts.size(), 1u);
  std::printf("S tangent (link in compression, %g N, %zu of %zu active):\n", o.preload_n, t.parts[0].active_nodes,
              t.parts[0].paired_nodes);
  for (int i = 0; i < 3; ++i)
    std::printf("  %.6e %.6e %.6e\n", t.stiffness(i, 0), t.stiffness(i, 1), t.stiffness(i, 2));
  // Reciprocity on the kept set: the compliance's columns, each from its own increment, form a
  // symmetric matrix before it is symmetrised.
  std::printf("asymmetry of the compliance: %.3e\n", t.parts[0].asymmetry);
  EXPECT_LT(t.parts[0].asymmetry, 1e-8);
  const Eigen::Matrix3d ktt = t.stiffness.topLeftCorner<3, 3>();
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(ktt).eigenvalues().minCoeff(), 0.0);

  const double from_curve = curve_tangent(j, fem::Vec3(0, 0, -1), o.preload_n, o.contact);
  const double from_matrix = along(ktt, 2);
  std::printf("along -z: curve tangent %.9e N/m, matrix %.9e N/m\n", from_curve, from_matrix);
  EXPECT_NEAR(from_matrix, from_curve, 1e-6 * from_curve);

  const Eigen::MatrixXd bonded = sub(bonded_condensed(j), {0, 1, 2});  // rotations held
  const double m = relative_min_eigenvalue_of_difference(bonded, ktt);
  std::printf("min eig(bonded - tangent) / max eig(bonded) = %.3e\n", m);
  EXPECT_GT(m, -1e-9);
}

// The R tangent's model, the bore and the thrust face together: along its preload the matrix gives
// the difference quotient of two direct solves of that model (1.00 and 1.01 of the preload, the
// active set kept), to 1e-6; its compliance is reciprocal; the slide along the pin couples with
// the tilt about x with the sign of the bonded joint's coupling. The frozen-set machinery on the
// two one-interface models: along the link and along the pin the curves' difference quotients
// (the curves hold uy and ry, and ux, uz and the rotations), and the bore's model with its
// tilts free below the bonded joint with the same held DOFs (contact relaxes the bonded tie).
TEST(ContactTangent, RevoluteBoreAndThrustIsTheDirectQuotientAlongThePreloadAndItsPartsAreTheCurves) {
  const mesh::JointMesh j = mesh::mesh_revolute_joint(coarse_revolute());
  ContactTangentOptions o;
  o.preload_n = 500.0;
  const JointContactTangent t = joint_contact_tangent(j, mesh::JointType::revolute, o);
  ASSERT_EQ(t.parts.size(), 1u);
  const FrozenSetTangent& part = t.parts[0];
  ASSERT_EQ(part.dofs, (std::vector<int>{0, 1, 2, 3, 5}));
  std::printf("R tangent: %s\n", t.preload.c_str());
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 6; ++k) std::printf(" %+.4e", t.stiffness(i, k));
    std::printf("\n");
  }
  std::printf("asymmetry of the compliance over %zu DOFs: %.3e\n", part.dofs.size(), part.asymmetry);
  EXPECT_LT(part.asymmetry, 1e-8);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(part.stiffness).eigenvalues().minCoeff(), 0.0);
  const core::Matrix6 bonded_full = bonded_condensed(j);
  constexpr int uy = 1, rx = 3;
  std::printf("uy-rx coupling: contact %.4e, bonded %.4e N/rad\n", t.stiffness(uy, rx), bonded_full(uy, rx));
  EXPECT_LT(t.stiffness(uy, rx), 0.0);
  EXPECT_LT(bonded_full(uy, rx), 0.0);

  // Two direct solves of the same model along the preload (link in compression: -z, and +y).
  const fem::Vec3 p = o.preload_n * fem::Vec3(0, 1, -1);
  JointContactModel model = make_revolute_bore_and_thrust_model(j);
  // The tangent's own weak spring on the free tilts, k (10 mm)^2 (the model has k on the
  // translations), so that both sides solve the same model.
  const double spring = stabilising_spring(j)(0, 0), rotational_spring = spring * 1e-4;
  core::Matrix6 tilt_spring = core::Matrix6::Zero();
  tilt_spring(3, 3) = tilt_spring(5, 5) = rotational_spring;
  model.joint.model.add_spring(model.joint.reference, fem::SpringElement::kGround, tilt_spring);
  const auto problem = make_joint_contact_problem(j, model, o.contact);
  const fem::DofMap dofs(model.joint.model);
  auto solve = [&](double scale, std::span<const char> start) {
    core::Vector6 load = core::Vector6::Zero();
    load.head<3>() = scale * p;
    return problem->solve(fem::LoadCase{"preload", {{model.joint.reference, load}}}, start);
  };
  const fem::ContactSolution s1 = solve(1.0, {});
  std::vector<char> set1;
  for (const auto& n : s1.nodes) set1.push_back(n.active ? 1 : 0);
  const fem::ContactSolution s2 = solve(1.01, set1);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < s2.nodes.size(); ++i) changed += (s2.nodes[i].active ? 1 : 0) != set1[i] ? 1 : 0;
  ASSERT_EQ(changed, 0u);
  const fem::Vec3 d = p.normalized();
  double moved = 0.0;
  for (int c = 0; c < 3; ++c)
    moved += d(c) * (s2.displacement(dofs.dof(model.joint.reference, c)) -
                     s1.displacement(dofs.dof(model.joint.reference, c)));
  const double direct = 0.01 * p.norm() / moved;
  // The matrix with the stabilising springs back (the direct solves have them).
  Eigen::MatrixXd k = part.stiffness;
  for (Eigen::Index a = 0; a < k.rows(); ++a)
    k(a, a) += part.dofs[static_cast<std::size_t>(a)] < 3 ? spring : rotational_spring;
  Eigen::VectorXd dd = Eigen::VectorXd::Zero(k.rows());
  for (Eigen::Index a = 0; a < 3; ++a) dd(a) = d(part.dofs[static_cast<std::size_t>(a)]);
  const double matrix = 1.0 / dd.dot(k.ldlt().solve(dd));
  std::printf("along the preload: direct %.9e, matrix %.9e N/m\n", direct, matrix);
  EXPECT_NEAR(matrix, direct, 1e-9 * direct);
  // The eye bears on the +y lug face: the entries odd in y (a mirror y -> -y flips uy, rx, rz)
  // are the face's; the other face would give them with the other sign.
  for (const auto& [a, b] : {std::pair{0, 5}, std::pair{2, 3}, std::pair{0, 1}, std::pair{1, 2}})
    std::printf("odd in y: K(%d, %d) / sqrt(K_aa K_bb) = %+.3e\n", a, b,
                t.stiffness(a, b) / std::sqrt(t.stiffness(a, a) * t.stiffness(b, b)));

  // The one-interface models: the frozen tangent against the curves.
  const fem::DofMask radial_held = static_cast<fem::DofMask>(fem::kRotations | 0b010);
  const FrozenSetTangent held_tilts = frozen_set_tangent(j, fem::Vec3(0, 0, -1), o.preload_n, radial_held, o.contact);
  ASSERT_EQ(held_tilts.dofs, (std::vector<int>{0, 2}));
  const double radial_curve = curve_tangent(j, fem::Vec3(0, 0, -1), o.preload_n, o.contact);
  std::printf("radial along -z: curve %.9e, matrix %.9e N/m\n", radial_curve, along(held_tilts.stiffness, 1));
  EXPECT_NEAR(along(held_tilts.stiffness, 1), radial_curve, 1e-6 * radial_curve);
  const FrozenSetTangent thrust = frozen_set_tangent(j, fem::Vec3::UnitY(), o.preload_n,
                                                     static_cast<fem::DofMask>(fem::kRotations | 0b101), o.contact);
  const double thrust_curve = curve_tangent(j, fem::Vec3(0, 1, 0), o.preload_n, o.contact);
  std::printf("thrust along +y: curve %.9e, matrix %.9e N/m\n", thrust_curve, thrust.stiffness(0, 0));
  EXPECT_NEAR(thrust.stiffness(0, 0), thrust_curve, 1e-6 * thrust_curve);
  // The bore's model with its tilts free (uy and ry held in both): below the bonded joint.
  const FrozenSetTangent bore =
      frozen_set_tangent(j, fem::Vec3(0, 0, -1), o.preload_n, static_cast<fem::DofMask>(0b010010), o.contact);
  ASSERT_EQ(bore.dofs, (std::vector<int>{0, 2, 3, 5}));
  EXPECT_LT(bore.asymmetry, 1e-8);
  const double m = relative_min_eigenvalue_of_difference(sub(bonded_full, bore.dofs), bore.stiffness);
  std::printf("min eig(bonded - tangent) / max eig(bonded), the bore's model = %.3e\n", m);
  EXPECT_GT(m, -1e-9);
}

// The unit-load fields drawn for the tangent: the loaded face, rigidly coupled to the joint
// centre, moves under unit load i by column i of the compliance (K + the stabilising springs)^-1
// of the part's DOFs, which the tangent code reduced from the same solves separately (symmetrised,
// inverted, the springs subtracted). R joint: translations and tilts.
TEST(ContactTangent, TheDrawnUnitLoadFieldsMoveTheLoadedFaceByTheComplianceColumns) {
  const mesh::JointMesh j = mesh::mesh_revolute_joint(coarse_revolute());
  ContactTangentOptions o;
  o.preload_n = 500.0;
  o.with_fields = true;
  const JointContactTangent t = joint_contact_tangent(j, mesh::JointType::revolute, o);
  const double spring = stabilising_spring(j)(0, 0), rotational_spring = spring * 0.01 * 0.01;
  ASSERT_EQ(t.parts.size(), 1u);
  for (const auto& part : t.parts) {
    ASSERT_EQ(part.fields.size(), part.dofs.size());
    const auto n = static_cast<Eigen::Index>(part.dofs.size());
    Eigen::MatrixXd k = part.stiffness;
    for (Eigen::Index a = 0; a < n; ++a)
      k(a, a) += part.dofs[static_cast<std::size_t>(a)] < 3 ? spring : rotational_spring;
    const Eigen::MatrixXd c = k.inverse();
    for (Eigen::Index col = 0; col < n; ++col) {
      const auto& f = part.fields[static_cast<std::size_t>(col)];
      EXPECT_EQ(f.load_n, 1.0);
      double error = 0.0, size = 0.0;
      for (const std::int32_t node : j.loaded_nodes) {
        const fem::Vec3 arm = j.mesh.nodes[static_cast<std::size_t>(node)] - j.centre;
        fem::Vec3 predicted = fem::Vec3::Zero();
        for (Eigen::Index a = 0; a < n; ++a) {
          const int dof = part.dofs[static_cast<std::size_t>(a)];
          predicted += c(a, col) * (dof < 3 ? fem::Vec3::Unit(dof) : fem::Vec3::Unit(dof - 3).cross(arm).eval());
        }
        error = std::max(error, (f.displacement_m.col(node) - predicted).norm());
        size = std::max(size, predicted.norm());
      }
      std::printf("R tangent, unit load on DOF %d: loaded face vs compliance column %.2e\n",
                  part.dofs[static_cast<std::size_t>(col)], error / size);
      EXPECT_LT(error, 1e-6 * size);
    }
  }
}

TEST(ContactTangent, ABadPreloadIsRefused) {
  const mesh::JointMesh j = mesh::mesh_spherical_joint(coarse_spherical());
  for (double f : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    ContactTangentOptions o;
    o.preload_n = f;
    EXPECT_THROW((void)joint_contact_tangent(j, mesh::JointType::spherical, o), std::invalid_argument) << f;
  }
  EXPECT_THROW((void)joint_contact_tangent(j, mesh::JointType::revolute, ContactTangentOptions{}),
               std::invalid_argument);
}

// A ball pulled out of an open socket (its rim below the centre): no contact carries the
// preload, whatever holds the ball numerically.
TEST(ContactTangent, ABallPulledOutOfAnOpenSocketHasNoTangent) {
  mesh::SphericalJointOptions open = coarse_spherical();
  open.housing_top_m = -1.0e-3;
  const mesh::JointMesh j = mesh::mesh_spherical_joint(open);
  ContactTangentOptions o;
  o.link = mesh::LinkLoad::tension;
  try {
    (void)joint_contact_tangent(j, mesh::JointType::spherical, o);
    FAIL() << "a tangent for a ball pulled out of its socket";
  } catch (const fem::ContactError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot carry"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pkm::joints
