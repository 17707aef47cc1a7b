// Section constructors against textbook formulas and Cowper's limits.
#include "fem/section.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "fem/error.hpp"
#include "test_support.hpp"

namespace pkm::fem {
namespace {

TEST(Section, TubeTenBySevenMillimetres) {
  const BeamSection s = BeamSection::circular_tube(0.010, 0.007, 0.3);
  const double pi = std::numbers::pi;
  // A = pi/4 (D^2 - d^2), I = pi/64 (D^4 - d^4), J = 2I for a circular tube.
  EXPECT_NEAR(s.area_m2, pi / 4 * (1e-4 - 49e-6), 1e-18);
  EXPECT_NEAR(s.iy_m4, pi / 64 * (1e-8 - 2401e-12), 1e-22);
  EXPECT_DOUBLE_EQ(s.iz_m4, s.iy_m4);
  EXPECT_DOUBLE_EQ(s.torsion_constant_m4, 2 * s.iy_m4);
  EXPECT_GT(s.shear_area_y_m2, 0.0);
  EXPECT_LT(s.shear_area_y_m2, s.area_m2);
}

TEST(Section, CowperShearFactorLimits) {
  for (double nu : {0.0, 0.3, 0.45}) {
    EXPECT_NEAR(cowper_tube_shear_factor(0.0, nu), 6 * (1 + nu) / (7 + 6 * nu), 1e-15);
    EXPECT_NEAR(cowper_tube_shear_factor(1.0, nu), 2 * (1 + nu) / (4 + 3 * nu), 1e-15);
  }
  const BeamSection solid = BeamSection::solid_circle(0.01, 0.3);
  EXPECT_NEAR(solid.shear_area_z_m2 / solid.area_m2, 6 * 1.3 / (7 + 1.8), 1e-15);
}

TEST(Section, InvalidDiametersThrow) {
  EXPECT_THROW(BeamSection::circular_tube(0.007, 0.010, 0.3), InputError);
  EXPECT_THROW(BeamSection::circular_tube(0.0, 0.0, 0.3), InputError);
  EXPECT_THROW(validate(BeamSection{}), InputError);
}

}  // namespace
}  // namespace pkm::fem
