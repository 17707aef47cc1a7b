// The change of reference point (adjoint map) against a direct evaluation of the model
// about the other point, the invariance of the energy of a rigid displacement, and a physical
// stiffness put in a model's convention.
#include <gtest/gtest.h>

#include "analytic/stiffness_model.hpp"
#include "random_poses.hpp"

namespace pkm::analytic {
namespace {

ModelConstants constants(ModelKind kind, ReferencePoint rp, Homogenisation h) {
  ModelOptions o = default_options(kind);
  o.reference_point = rp;
  o.homogenisation = h;
  return resolve_constants(PhysicalParameters{}, o, 0.28);
}

TEST(ReferencePoint, AdjointMapEqualsDirectEvaluation) {
  for (auto c : {geometry::Configuration::I, geometry::Configuration::III}) {
    for (const auto& st : testing::random_states(c, 100, 3)) {
      for (auto kind : {ModelKind::paper, ModelKind::consistent}) {
        for (auto h : {Homogenisation::none, Homogenisation::divide}) {
          const StiffnessResult at_o = evaluate_stiffness(constants(kind, ReferencePoint::origin, h), st);
          for (auto rp : {ReferencePoint::platform_centre, ReferencePoint::end_link_tip}) {
            const StiffnessResult direct = evaluate_stiffness(constants(kind, rp, h), st);
            const StiffnessMatrix moved = moved_to(at_o.stiffness, rp, direct.stiffness.reference_point_m);
            const double scale = direct.stiffness.k.cwiseAbs().maxCoeff();
            EXPECT_LE((moved.k - direct.stiffness.k).cwiseAbs().maxCoeff(), 1e-12 * scale);
          }
        }
      }
    }
  }
}

TEST(ReferencePoint, EnergyOfARigidDisplacementIsInvariant) {
  const auto st = testing::random_states(geometry::Configuration::I, 1, 9).front();
  const Matrix6 ko =
      stiffness_matrix(constants(ModelKind::consistent, ReferencePoint::origin, Homogenisation::none), st);
  const Eigen::Vector3d q(0.1, -0.2, 0.3);
  const Matrix6 kq = change_reference_point(ko, Eigen::Vector3d::Zero(), q);
  Vector6 to;
  to << 1e-4, -2e-4, 3e-4, 1e-3, 2e-3, -1e-3;
  Vector6 tq = to;
  tq.head<3>() += to.tail<3>().cross(q);  // velocity of the platform point at q
  EXPECT_NEAR(to.dot(ko * to), tq.dot(kq * tq), 1e-12 * to.dot(ko * to));
}

TEST(ReferencePoint, HomogenisationRoundTrips) {
  Matrix6 k = Matrix6::Random();
  for (auto h : {Homogenisation::none, Homogenisation::divide, Homogenisation::multiply}) {
    EXPECT_LE((dehomogenise(homogenise(k, h, 0.28), h, 0.28) - k).cwiseAbs().maxCoeff(), 1e-14);
  }
  const Matrix6 d = homogenise(k, Homogenisation::divide, 0.5);
  EXPECT_DOUBLE_EQ(d(0, 0), k(0, 0));
  EXPECT_DOUBLE_EQ(d(0, 3), k(0, 3) * 2.0);
  EXPECT_DOUBLE_EQ(d(4, 5), k(4, 5) * 4.0);
}

TEST(ReferencePoint, APhysicalStiffnessTakesTheConventionOfTheModelEvaluatedInIt) {
  // The model evaluated in physical units about a point, then put in the convention of the same
  // model evaluated homogenised about that point, equals the latter (the FE leg's path).
  for (const auto& st : testing::random_states(geometry::Configuration::I, 20, 5)) {
    for (auto rp : {ReferencePoint::origin, ReferencePoint::platform_centre, ReferencePoint::end_link_tip}) {
      const StiffnessMatrix physical =
          evaluate_stiffness(constants(ModelKind::paper, rp, Homogenisation::none), st).stiffness;
      for (auto h : {Homogenisation::divide, Homogenisation::multiply}) {
        const StiffnessMatrix like = evaluate_stiffness(constants(ModelKind::paper, rp, h), st).stiffness;
        const StiffnessMatrix k = in_convention_of(physical.k, like);
        EXPECT_TRUE(same_convention(k, like));
        EXPECT_LE((k.k - like.k).cwiseAbs().maxCoeff(), 1e-12 * like.k.cwiseAbs().maxCoeff());
      }
    }
  }
}

TEST(ReferencePoint, TheConsistentCounterpartSharesThePapersConventionOnlyThere) {
  const auto st = testing::random_states(geometry::Configuration::I, 1, 11).front();
  ModelOptions o = default_options(ModelKind::paper);
  o.reference_point = ReferencePoint::platform_centre;
  const auto paper = evaluate_stiffness(resolve_constants(PhysicalParameters{}, o, 0.28), st).stiffness;
  const auto consistent =
      evaluate_stiffness(resolve_constants(PhysicalParameters{}, consistent_counterpart(o), 0.28), st).stiffness;
  EXPECT_TRUE(same_convention(paper, consistent));
  StiffnessMatrix other = consistent;
  other.homogenisation = Homogenisation::none;
  EXPECT_FALSE(same_convention(paper, other));
  other = consistent;
  other.reference_point_m.z() += 1e-9;
  EXPECT_FALSE(same_convention(paper, other));
  other = consistent;
  other.characteristic_length_m *= 2.0;
  EXPECT_FALSE(same_convention(paper, other));
}

}  // namespace
}  // namespace pkm::analytic
