// The beam model of the whole leg against the closed form of the mechanics it models: a
// rigid platform carried by, per limb, an axial spring along the link (drive mapped onto the
// link, link, joints in series) and a bending spring along the R axis at S_i. The closed form
// is computed here, independently of both the FE library and the analytic model.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/units.hpp"
#include "fem/error.hpp"
#include "fem/static_analysis.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::mesh {
namespace {

using core::Matrix6;
using core::Vector6;
using fem::Vec3;

using core::kPi;

Vector6 unit_wrench(const Vec3& direction, const Vec3& point, const Vec3& reference) {
  Vector6 w;
  w << direction, (point - reference).cross(direction);
  return w;
}

struct Springs {
  double bending_extra_compliance = 0.0;  // added in series to l^3/(3EI)
  double root_tilt_stiffness = 0.0;       // > 0: a rotational spring at the root adds l^2/k
  bool timoshenko = false;
};

// K = sum_i k_a,i w_a w_a^T + k_c,i w_c w_c^T about `reference`.
Matrix6 closed_form(const geometry::LegState& st, const LegFeProperties& p, const Vec3& reference, const Springs& s) {
  const double d = p.tube_outer_diameter_m, di = p.tube_inner_diameter_m;
  const double area = kPi * (d * d - di * di) / 4, inertia = kPi * (std::pow(d, 4) - std::pow(di, 4)) / 64;
  const double shear_modulus = p.youngs_modulus_pa / (2 * (1 + p.poisson_ratio));
  const double m = di / d, nu = p.poisson_ratio;  // Cowper's factor for a hollow circle
  const double kappa =
      6 * (1 + nu) * std::pow(1 + m * m, 2) / ((7 + 6 * nu) * std::pow(1 + m * m, 2) + (20 + 12 * nu) * m * m);
  Matrix6 k = Matrix6::Zero();
  for (const auto& f : st.limbs) {
    const double l = f.link_length_m;
    const double ks1 = f.link_axis.dot(f.actuator_axis);
    const double axial_compliance = ks1 * ks1 / p.drive_stiffness_n_per_m + l / (area * p.youngs_modulus_pa) +
                                    1 / p.s_joint_stiffness_n_per_m + 1 / p.r_joint_stiffness_n_per_m;
    double bending_compliance = l * l * l / (3 * p.youngs_modulus_pa * inertia) + s.bending_extra_compliance;
    if (s.timoshenko) bending_compliance += l / (kappa * shear_modulus * area);
    if (s.root_tilt_stiffness > 0.0) bending_compliance += l * l / s.root_tilt_stiffness;
    const Vector6 wa = unit_wrench(f.link_axis, f.s_joint_centre, reference);
    const Vector6 wc = unit_wrench(f.r_joint_axis, f.s_joint_centre, reference);
    k += wa * wa.transpose() / axial_compliance + wc * wc.transpose() / bending_compliance;
  }
  return k;
}

// Entry-wise relative agreement over the entries above 1e-6 of the largest, with rotations
// homogenised by a (so that force and moment entries are comparable).
double max_relative_difference(const Matrix6& a, const Matrix6& b, double length) {
  Vector6 h;
  h << 1, 1, 1, 1 / length, 1 / length, 1 / length;
  const Matrix6 ah = h.asDiagonal() * a * h.asDiagonal(), bh = h.asDiagonal() * b * h.asDiagonal();
  const double big = bh.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (std::abs(bh(i, j)) < 1e-6 * big) {
        EXPECT_LT(std::abs(ah(i, j) - bh(i, j)), 1e-9 * big) << "small entry (" << i << "," << j << ")";
        continue;
      }
      worst = std::max(worst, std::abs(ah(i, j) - bh(i, j)) / std::abs(bh(i, j)));
    }
  }
  return worst;
}

Matrix6 fe_stiffness(const LegFeModel& leg) {
  fem::StaticAnalysis analysis(leg.model);
  const auto c = analysis.condense(leg.reference_node);
  EXPECT_LT(c.symmetry_error, 1e-10);
  // The drive (1e11 N/m) and the link bending (1e4 N/m) put the condition number near 1e12,
  // so round-off leaves residuals of ~1e-10; 1e-8 is the analysis's own acceptance bound.
  EXPECT_LT(c.max_relative_residual, 1e-8);
  return c.stiffness;
}

struct PoseCase {
  geometry::Configuration configuration;
  std::array<double, 3> offset;  // from home: angles (rad), position (m)
};

class LegBeamModel : public ::testing::TestWithParam<PoseCase> {
 protected:
  geometry::LegState state() const {
    const auto p = geometry::tian2019_parameters();
    auto q = geometry::home_pose(p, GetParam().configuration);
    for (std::size_t k = 0; k < 3; ++k) q.q[k] += GetParam().offset[k];
    return geometry::inverse_kinematics(p, q);
  }
};

TEST_P(LegBeamModel, EulerBernoulliWithLinkSpringsIsTheTwoSpringsPerLimbMechanics) {
  const auto st = state();
  const LegFeProperties props;
  for (const Vec3& reference : {Vec3(Vec3::Zero()), Vec3(st.platform_centre), Vec3(st.end_link_tip)}) {
    LegBeamOptions o;
    o.reference_point_m = reference;
    o.elements_per_link = 4;
    const auto leg = build_leg_beam_model(st, props, o);
    const double diff = max_relative_difference(fe_stiffness(leg), closed_form(st, props, reference, {}), 0.28);
    EXPECT_LT(diff, 1e-6) << "reference (" << reference.transpose() << ")";
  }
}

TEST_P(LegBeamModel, TimoshenkoAddsTheShearCompliance) {
  const auto st = state();
  const LegFeProperties props;
  LegBeamOptions o;
  o.theory = fem::BeamTheory::Timoshenko;
  const auto leg = build_leg_beam_model(st, props, o);
  Springs s;
  s.timoshenko = true;
  EXPECT_LT(max_relative_difference(fe_stiffness(leg), closed_form(st, props, Vec3::Zero(), s), 0.28), 1e-6);
}

TEST_P(LegBeamModel, SpringsInAllCoupledDirectionsSoftenTheConstraint) {
  const auto st = state();
  const LegFeProperties props;
  LegBeamOptions o;
  o.joint_springs = JointRepresentation::all_coupled;
  const auto leg = build_leg_beam_model(st, props, o);
  Springs s;
  s.bending_extra_compliance = 1 / props.s_joint_stiffness_n_per_m + 1 / props.r_joint_stiffness_n_per_m;
  EXPECT_LT(max_relative_difference(fe_stiffness(leg), closed_form(st, props, Vec3::Zero(), s), 0.28), 1e-6);
}

// Joint matrices (joint frames of mesh/joint_superelement.hpp: R pin y, link z; S stud z = -k,
// x = s2) with distinct diagonal entries: the along-link ones act in series with the link's
// axial spring, the S x and R y translations and the R tilt rx (about s2 x k, the cantilever's
// clamp) in series with the bending spring, and the rest meet a freedom (the link swinging
// about the pin, its spin about k), so they move nothing.
TEST_P(LegBeamModel, JointMatricesActInTheirJointFrames) {
  const auto st = state();
  LegFeProperties props;
  const double s_along = 3.1e8, r_along = 0.9e8, s_bending = 4.3e8, r_bending = 2.2e8, tilt = 5.0e4;
  props.s_joint_stiffness_n_per_m = s_along;
  props.r_joint_stiffness_n_per_m = r_along;
  props.s_joint_matrix.diagonal() << s_bending, 7.7e8, s_along, 0, 0, 0;
  props.r_joint_matrix.diagonal() << 6.1e8, r_bending, r_along, tilt, 0, 3.3e3;
  LegBeamOptions o;
  o.joint_springs = JointRepresentation::bonded_solids;
  const auto leg = build_leg_beam_model(st, props, o);
  Springs s;
  s.bending_extra_compliance = 1 / s_bending + 1 / r_bending;
  s.root_tilt_stiffness = tilt;
  EXPECT_LT(max_relative_difference(fe_stiffness(leg), closed_form(st, props, Vec3::Zero(), s), 0.28), 1e-6);
}

// A joint matrix with only its along-link entry, every other constrained direction rigid, is
// the paper's scalar spring: the same leg as along_link, built through the other frames.
TEST_P(LegBeamModel, AJointMatrixWithOnlyItsAlongLinkEntryIsTheScalarSpring) {
  const auto st = state();
  LegFeProperties props;
  props.s_joint_matrix(2, 2) = props.s_joint_stiffness_n_per_m;
  props.s_joint_rigid = fem::DofMask(0b000011);
  props.r_joint_matrix(2, 2) = props.r_joint_stiffness_n_per_m;
  props.r_joint_rigid = fem::DofMask(0b101011);
  LegBeamOptions o;
  const Matrix6 springs = fe_stiffness(build_leg_beam_model(st, props, o));
  o.joint_springs = JointRepresentation::bonded_solids;
  const Matrix6 matrices = fe_stiffness(build_leg_beam_model(st, props, o));
  EXPECT_LT(max_relative_difference(matrices, springs, 0.28), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Poses, LegBeamModel,
                         ::testing::Values(PoseCase{geometry::Configuration::I, {0.0, 0.0, 0.0}},
                                           PoseCase{geometry::Configuration::I, {0.03, -0.12, -0.01}},
                                           PoseCase{geometry::Configuration::III, {0.0, 0.0, 0.0}},
                                           PoseCase{geometry::Configuration::III, {0.02, 0.04, 0.002}}));

TEST(LegBeamModelParts, EveryElementHasANamedPart) {
  const auto p = geometry::tian2019_parameters();
  const auto st = geometry::inverse_kinematics(p, geometry::home_pose(p, geometry::Configuration::I));
  LegBeamOptions o;
  o.elements_per_link = 6;
  const auto leg = build_leg_beam_model(st, LegFeProperties{}, o);
  EXPECT_EQ(leg.model.beams().size(), 18U);
  EXPECT_EQ(leg.beam_part.size(), leg.model.beams().size());
  EXPECT_EQ(leg.spring_part.size(), leg.model.springs().size());
  EXPECT_EQ(leg.part_names[static_cast<std::size_t>(leg.beam_part.front())], "limb1_link");
  EXPECT_EQ(leg.part_names.back(), "platform");
  // The Gmsh nodes of each link run from B to S, evenly spaced.
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& nodes = leg.limbs[i].link_nodes;
    ASSERT_EQ(nodes.size(), 7U);
    EXPECT_NEAR((leg.model.node(nodes.front()).position - st.limbs[i].r_joint_centre).norm(), 0.0, 1e-12);
    EXPECT_NEAR((leg.model.node(nodes.back()).position - st.limbs[i].s_joint_centre).norm(), 0.0, 1e-12);
    EXPECT_NEAR((leg.model.node(nodes[1]).position - leg.model.node(nodes[0]).position).norm(),
                st.limbs[i].link_length_m / 6, 1e-9);
  }
}

TEST(LegBeamModelParts, ConcurrentBuildsOnTwoThreadsAreSerialisedNotBroken) {
  // Gmsh is process-global and not thread-safe: GmshSession serialises its users. Two
  // threads building the same leg at once must both succeed with the same model.
  const auto p = geometry::tian2019_parameters();
  const auto st = geometry::inverse_kinematics(p, geometry::home_pose(p, geometry::Configuration::I));
  std::array<Matrix6, 2> k;
  auto work = [&](std::size_t t) {
    for (int rep = 0; rep < 20; ++rep)
      k[t] = fe_stiffness(build_leg_beam_model(st, LegFeProperties{}, LegBeamOptions{}));
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(k[0], k[1]);
  EXPECT_LT(max_relative_difference(k[0], closed_form(st, LegFeProperties{}, Vec3::Zero(), {}), 0.28), 1e-6);
}

TEST(LegBeamModelParts, BadOptionsAreNamed) {
  const auto p = geometry::tian2019_parameters();
  const auto st = geometry::inverse_kinematics(p, geometry::home_pose(p, geometry::Configuration::I));
  LegBeamOptions o;
  o.elements_per_link = 0;
  EXPECT_THROW((void)build_leg_beam_model(st, LegFeProperties{}, o), fem::InputError);
  LegFeProperties bad;
  bad.tube_inner_diameter_m = 0.012;
  EXPECT_THROW((void)build_leg_beam_model(st, bad, LegBeamOptions{}), fem::InputError);
  // Joint matrices: missing, stiff at a freedom, or a freedom held rigid.
  o = LegBeamOptions{};
  o.joint_springs = JointRepresentation::bonded_solids;
  EXPECT_THROW((void)build_leg_beam_model(st, LegFeProperties{}, o), fem::InputError);
  LegFeProperties joints;
  joints.s_joint_matrix.diagonal() << 1e8, 1e8, 1e8, 0, 0, 0;
  joints.r_joint_matrix.diagonal() << 1e8, 1e8, 1e8, 1e4, 0, 1e4;
  EXPECT_NO_THROW((void)build_leg_beam_model(st, joints, o));
  LegFeProperties stiff_freedom = joints;
  stiff_freedom.r_joint_matrix(4, 4) = 1e4;
  EXPECT_THROW((void)build_leg_beam_model(st, stiff_freedom, o), fem::InputError);
  LegFeProperties rigid_freedom = joints;
  rigid_freedom.s_joint_rigid = fem::kRotations;
  EXPECT_THROW((void)build_leg_beam_model(st, rigid_freedom, o), fem::InputError);
}

}  // namespace
}  // namespace pkm::mesh
