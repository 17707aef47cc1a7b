// The joints' name tables: every direction belongs to one joint and is found again by its
// name there, the keys are the joint stiffness file's table names, and a name of the other
// joint or an unknown name is not found.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mesh/joint_names.hpp"

namespace pkm::mesh {
namespace {

TEST(JointNames, EveryDirectionIsFoundAgainByItsNameWithinItsJoint) {
  std::set<std::string> keys;
  for (const auto d : all_joint_directions()) {
    const JointType t = joint_of(d);
    EXPECT_EQ(find_direction(t, name(d)), d) << key(d);
    EXPECT_EQ(key(d), std::string(name(t)) + "_" + name(d));
    keys.insert(key(d));
  }
  EXPECT_EQ(keys, (std::set<std::string>{"spherical_radial", "spherical_axial", "revolute_radial_along_link",
                                         "revolute_radial_across_clevis", "revolute_axial"}));
  EXPECT_EQ(direction_names(JointType::spherical), (std::vector<std::string>{"radial", "axial"}));
  EXPECT_EQ(direction_names(JointType::revolute),
            (std::vector<std::string>{"radial_along_link", "radial_across_clevis", "axial"}));
}

TEST(JointNames, AnotherJointsDirectionOrAnUnknownNameIsNotFound) {
  EXPECT_FALSE(find_direction(JointType::spherical, "radial_along_link").has_value());
  EXPECT_FALSE(find_direction(JointType::revolute, "radial").has_value());
  EXPECT_FALSE(find_direction(JointType::revolute, "Axial").has_value());
  // "axial" names a direction of each joint: the joint decides which.
  EXPECT_EQ(find_direction(JointType::spherical, "axial"), JointDirection::spherical_axial);
  EXPECT_EQ(find_direction(JointType::revolute, "axial"), JointDirection::revolute_axial);
}

TEST(JointNames, JointsAndMeasuresRoundTripTheirNames) {
  for (const auto t : {JointType::spherical, JointType::revolute}) EXPECT_EQ(find_joint_type(name(t)), t);
  EXPECT_FALSE(find_joint_type("prismatic").has_value());
  EXPECT_EQ(contact_measure_names(), (std::vector<std::string>{"secant", "tangent"}));
  for (const auto m : {ContactMeasure::secant, ContactMeasure::tangent}) EXPECT_EQ(find_contact_measure(name(m)), m);
  EXPECT_FALSE(find_contact_measure("chord").has_value());
  EXPECT_STREQ(to_string(JointType::revolute), "R joint");
}

}  // namespace
}  // namespace pkm::mesh
