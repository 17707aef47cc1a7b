// The paper's model against the printed K10 and K30, entry by entry, at half a unit of the
// last printed digit. The poses are inputs (the homes found by `pkmfem analytic fit`,
// docs/analytic.md), the reference values are the printed ones.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "analytic/fit.hpp"
#include "analytic/sign_slip.hpp"
#include "analytic/stiffness_model.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "printed_reference.hpp"

namespace pkm::analytic {
namespace {

using testing::printed;

ModelConstants paper_constants(const geometry::LegParameters& p, ModelOptions o = default_options()) {
  PhysicalParameters ph;  // Table 2, checked against the printed file below
  return resolve_constants(ph, o, p.platform_side_m);
}

// The reading D0 = Sd0 + dc/2 = 270 mm for every limb (Eq. 45's slider offset), from
// which the fits start; the library's defaults are the fitted values (265 / 310 mm).
geometry::LegParameters stated_reading() {
  geometry::LegParameters p = geometry::tian2019_parameters();
  p.zero_stroke_position_prrs_m = 0.270;
  p.zero_stroke_position_prps_m = 0.270;
  return p;
}

// Configuration I home with both PrRS sliders at D = 265 mm (alpha = beta = 0).
geometry::LegState config1_home_265() {
  geometry::LegParameters p = geometry::tian2019_parameters();
  p.zero_stroke_position_prrs_m = 0.265;
  return geometry::inverse_kinematics(p, geometry::home_pose(p, geometry::Configuration::I));
}

// Configuration III home: PrRS sliders at 390 mm, PR(P)S slider at 460 mm (forward kinematics).
geometry::LegState config3_home_fitted() {
  const geometry::LegParameters p = stated_reading();  // D0 = 270 mm
  const auto guess = geometry::home_pose(p, geometry::Configuration::III);
  return geometry::forward_kinematics(p, geometry::Configuration::III, {0.120, 0.120, 0.190}, guess).state;
}

TEST(PrintedValues, Table2MatchesTheLibraryDefaults) {
  const PhysicalParameters ph;
  EXPECT_EQ(ph.youngs_modulus_pa, testing::table2("E"));
  EXPECT_EQ(ph.link_area_m2, testing::table2("A"));
  EXPECT_EQ(ph.link_bending_inertia_m4, testing::table2("Iz"));
  EXPECT_EQ(ph.s_joint_stiffness_n_per_m, testing::table2("Ksp"));
  EXPECT_EQ(ph.r_joint_stiffness_n_per_m, testing::table2("Krp"));
  EXPECT_EQ(ph.servo_torsional_stiffness_n_m_per_rad, testing::table2("Ksmi"));
  EXPECT_EQ(ph.screw_friction_coefficient, testing::table2("mu_c"));
  EXPECT_EQ(ph.screw_pitch_diameter_m, testing::table2("ds"));
  EXPECT_EQ(ph.screw_lead_m, testing::table2("p"));
  const TubeSection t = tube_section(ph.link_outer_diameter_m, ph.link_inner_diameter_m);
  EXPECT_NEAR(t.area_m2, 4.0055e-5, 5e-10);              // the file's comment: 4.0055e-5
  EXPECT_NEAR(t.bending_inertia_m4, 3.7302e-10, 5e-15);  // and 3.7302e-10
}

TEST(PrintedValues, PrintedMatricesAreSymmetricAndPositiveDefinite) {
  for (const char* name : {"K10", "K30"}) {
    const PrintedMatrix m = printed(name);
    EXPECT_EQ((m.values - m.values.transpose()).cwiseAbs().maxCoeff(), 0.0) << name;
    const Eigen::SelfAdjointEigenSolver<Matrix6> eig(m.values);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << name;
  }
}

TEST(PaperModel, K10AllEntriesWithinHalfAPrintedUnit) {
  const PrintedMatrix target = printed("K10");
  const auto st = config1_home_265();
  const Matrix6 k = stiffness_matrix(paper_constants(geometry::tian2019_parameters()), st);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(k(i, j) - target.values(i, j)), target.half_unit())
          << fmt::format("K10({},{}) model {:.6e} printed {:.6e}", i + 1, j + 1, k(i, j), target.values(i, j));
    }
  }
}

TEST(PaperModel, K10FitFromTheStatedHomeReachesAll36Entries) {
  const geometry::LegParameters p = stated_reading();
  const auto c = paper_constants(p);
  FitOptions fo;
  fo.variables = FitVariables::d0;
  const auto f = fit_to_printed(p, c, printed("K10"), geometry::home_pose(p, geometry::Configuration::I), fo);
  EXPECT_EQ(f.comparison.entries_within, 36);
  EXPECT_NEAR(f.mechanism.zero_stroke_position_prrs_m, 0.265, 2e-6);
  // The stated reading D0 = Sd0 + dc/2 = 270 mm misses most of the coupling entries.
  const Matrix6 stated =
      stiffness_matrix(c, geometry::inverse_kinematics(p, geometry::home_pose(p, geometry::Configuration::I)));
  EXPECT_LT(compare_with_printed(stated, printed("K10")).entries_within, 30);
}

TEST(PaperModel, K10RejectsTheRoundedSectionAndTheUnsignedDriveTerm) {
  // Why the defaults are exact_tube and signed: at the best D0 the other readings miss.
  const geometry::LegParameters p = geometry::tian2019_parameters();
  FitOptions fo;
  fo.variables = FitVariables::d0;
  for (auto [section, sign] : {std::pair{LinkSection::table2_rounded, DriveComplianceSign::signed_projection},
                               std::pair{LinkSection::exact_tube, DriveComplianceSign::absolute_projection},
                               std::pair{LinkSection::exact_tube, DriveComplianceSign::omitted}}) {
    ModelOptions o = default_options();
    o.section = section;
    o.drive_compliance_sign = sign;
    const auto f = fit_to_printed(p, paper_constants(p, o), printed("K10"),
                                  geometry::home_pose(p, geometry::Configuration::I), fo);
    EXPECT_LT(f.comparison.entries_within, 36) << to_string(section) << " " << to_string(sign);
  }
}

TEST(PaperModel, K30AllButTheFourSignSlippedEntriesWithinHalfAUnit) {
  const PrintedMatrix target = printed("K30");
  const auto st = config3_home_fitted();
  const Matrix6 k = stiffness_matrix(paper_constants(geometry::tian2019_parameters()), st);
  auto slipped = [](int i, int j) {
    return (i == 0 && j == 5) || (i == 5 && j == 0) || (i == 2 && j == 3) || (i == 3 && j == 2);
  };
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double err = std::abs(k(i, j) - target.values(i, j));
      if (slipped(i, j)) {
        EXPECT_GT(err, 10.0 * target.half_unit()) << fmt::format("K30({},{})", i + 1, j + 1);
      } else {
        EXPECT_LE(err, target.half_unit())
            << fmt::format("K30({},{}) model {:.6e} printed {:.6e}", i + 1, j + 1, k(i, j), target.values(i, j));
      }
    }
  }
}

TEST(PaperModel, K30SignSlipHypothesisReproducesAll36Entries) {
  // Limbs 1, 2 mirrored across y = 0 flips exactly the limb-1/2 y moment arms: the
  // actuation part of K16 and the constraint part of K34. All 36 printed entries follow.
  const PrintedMatrix target = printed("K30");
  const auto st = mirror_prrs_limbs_across_xz(config3_home_fitted());
  const Matrix6 k = stiffness_matrix(paper_constants(geometry::tian2019_parameters()), st);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(k(i, j) - target.values(i, j)), target.half_unit())
          << fmt::format("K30({},{}) model {:.6e} printed {:.6e}", i + 1, j + 1, k(i, j), target.values(i, j));
    }
  }
}

TEST(PaperModel, K30PoseFitReachesTheStatedPrrsStrokes) {
  const geometry::LegParameters p = stated_reading();
  FitOptions fo;
  fo.excluded[0 + 6 * 5] = fo.excluded[5 + 6 * 0] = fo.excluded[2 + 6 * 3] = fo.excluded[3 + 6 * 2] = true;
  const auto f =
      fit_to_printed(p, paper_constants(p), printed("K30"), geometry::home_pose(p, geometry::Configuration::III), fo);
  EXPECT_EQ(f.comparison.entries_within, 32);
  // The stated PrRS strokes Sd1 + Sd2 = 120 mm come out of the fit (to 0.01 mm).
  EXPECT_NEAR(f.strokes_m[0], p.segment_initial_m + p.segment_middle_m, 1e-5);
  EXPECT_NEAR(f.strokes_m[1], p.segment_initial_m + p.segment_middle_m, 1e-5);
}

}  // namespace
}  // namespace pkm::analytic
