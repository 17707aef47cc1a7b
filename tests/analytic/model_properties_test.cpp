// Symmetry and definiteness of K at thousands of random feasible poses; the consistent
// model's energy against the spring elongations computed from the twist; option checks.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "analytic/errors.hpp"
#include "analytic/stiffness_model.hpp"
#include "random_poses.hpp"

namespace pkm::analytic {
namespace {

TEST(ModelProperties, SymmetricAndPositiveDefiniteAtRandomPoses) {
  int evaluated = 0;
  for (auto c : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto states = testing::random_states(c, 1100, 21);
    ASSERT_GT(states.size(), 1000u);
    for (auto kind : {ModelKind::paper, ModelKind::consistent}) {
      const auto mc = resolve_constants(PhysicalParameters{}, default_options(kind), 0.28);
      for (const auto& st : states) {
        const Matrix6 k = stiffness_matrix(mc, st);
        ASSERT_LE((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-15 * k.cwiseAbs().maxCoeff());
        const Eigen::SelfAdjointEigenSolver<Matrix6> eig(k, Eigen::EigenvaluesOnly);
        // Six springs with independent wrenches away from singularities: positive definite.
        ASSERT_GT(eig.eigenvalues()(0), 1e-12 * eig.eigenvalues()(5)) << "configuration " << geometry::to_string(c);
        ++evaluated;
      }
    }
  }
  EXPECT_GT(evaluated, 4000);
}

TEST(ConsistentModel, EnergyEqualsTheSumOverSpringsOfTheirElongations) {
  const auto mc = resolve_constants(PhysicalParameters{}, default_options(ModelKind::consistent), 0.28);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0.0, 1e-4);
  for (const auto& st : testing::random_states(geometry::Configuration::III, 50, 13)) {
    ModelOptions phys = default_options(ModelKind::consistent);
    phys.homogenisation = Homogenisation::none;
    const auto r = evaluate_stiffness(resolve_constants(PhysicalParameters{}, phys, 0.28), st);
    Vector6 t;
    for (int i = 0; i < 6; ++i) t(i) = n(rng);
    double energy = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& f = st.limbs[i];
      const Eigen::Vector3d ds = t.head<3>() + t.tail<3>().cross(f.s_joint_centre);  // about O
      const double proj = f.link_axis.dot(f.actuator_axis);
      const double ca = proj * proj * mc.drive_compliance_m_per_n + link_axial_compliance(mc, f.link_length_m) +
                        1.0 / 2.5e8 + 1.0 / 0.8e8;
      energy += f.link_axis.dot(ds) * f.link_axis.dot(ds) / ca;
      energy += constraint_stiffness(mc, f.link_length_m) * f.r_joint_axis.dot(ds) * f.r_joint_axis.dot(ds);
    }
    EXPECT_NEAR(t.dot(r.stiffness.k * t), energy, 1e-12 * energy);
  }
}

TEST(ConsistentModel, PaperRowScalingWeightsActuationByInverseSquaredProjection) {
  // The paper's actuation share is the consistent one times Ka/k_a/(k.s1)^2 per limb.
  const auto st = testing::random_states(geometry::Configuration::I, 1, 2).front();
  const auto paper =
      evaluate_stiffness(resolve_constants(PhysicalParameters{}, default_options(ModelKind::paper), 0.28), st);
  const auto cons =
      evaluate_stiffness(resolve_constants(PhysicalParameters{}, default_options(ModelKind::consistent), 0.28), st);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& lp = paper.limbs[i];
    const auto& lc = cons.limbs[i];
    const double factor = lp.actuation_stiffness_n_per_m / lc.actuation_stiffness_n_per_m /
                          (lp.actuator_projection * lp.actuator_projection);
    EXPECT_LE((lp.actuation_part - factor * lc.actuation_part).cwiseAbs().maxCoeff(),
              1e-12 * lp.actuation_part.cwiseAbs().maxCoeff());
    EXPECT_LE((lp.constraint_part - lc.constraint_part).cwiseAbs().maxCoeff(),
              1e-12 * lp.constraint_part.cwiseAbs().maxCoeff());
  }
}

TEST(Options, PaperOnlyReadingsAreRejectedForTheConsistentModel) {
  ModelOptions o = default_options(ModelKind::consistent);
  o.actuation_row_scaling = ActuationRowScaling::none;
  EXPECT_THROW(validate(o), OptionsError);
  o = default_options(ModelKind::consistent);
  o.characteristic_length_m = -1.0;
  EXPECT_THROW(validate(o), OptionsError);
  EXPECT_THROW((void)parse_homogenisation("halve"), OptionsError);
  for (const auto& name : reference_point_names()) EXPECT_STREQ(to_string(parse_reference_point(name)), name.c_str());
}

TEST(Options, ActuationSingularityIsATypedError) {
  auto st = testing::random_states(geometry::Configuration::I, 1, 2).front();
  st.limbs[1].link_axis = Eigen::Vector3d::UnitZ();  // perpendicular to s1 = -X
  const auto mc = resolve_constants(PhysicalParameters{}, default_options(), 0.28);
  try {
    (void)stiffness_matrix(mc, st);
    FAIL() << "expected StiffnessError";
  } catch (const StiffnessError& e) {
    EXPECT_EQ(e.limb(), 2);
  }
}

}  // namespace
}  // namespace pkm::analytic
