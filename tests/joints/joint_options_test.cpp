// Validation of the joint options (mesh/joint_models.hpp): bad dimensions and materials are
// refused with the offending values. Fast (no meshing).
#include <gtest/gtest.h>

#include <string>

#include "mesh/gmsh_session.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::mesh {
namespace {

TEST(JointOptions, InvalidDimensionsAreRefusedWithTheValues) {
  SphericalJointOptions s;
  s.housing_top_m = 4.5e-3;  // above sqrt(5^2 - 3^2) = 4 mm: the neck would touch the socket
  EXPECT_THROW(validate(s), GmshError);
  try {
    validate(s);
  } catch (const GmshError& e) {
    EXPECT_NE(std::string(e.what()).find("housing_top=0.0045"), std::string::npos) << e.what();
  }
  s = {};
  s.neck_diameter_m = 12e-3;
  EXPECT_THROW(validate(s), GmshError);
  s = {};
  s.stud_material.poisson_ratio = 0.5;
  EXPECT_THROW(validate(s), GmshError);
  s = {};
  s.mesh.interface_element_size_m = 2 * s.mesh.element_size_m;
  EXPECT_THROW(validate(s), GmshError);
  RevoluteJointOptions r;
  r.pin_diameter_m = 13e-3;
  EXPECT_THROW(validate(r), GmshError);
  r = {};
  r.axial_gap_m = 0.0;
  EXPECT_THROW(validate(r), GmshError);
  EXPECT_NO_THROW(validate(SphericalJointOptions{}));
  EXPECT_NO_THROW(validate(RevoluteJointOptions{}));
}

}  // namespace
}  // namespace pkm::mesh
