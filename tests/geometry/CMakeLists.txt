pkm_add_test(NAME geometry_tests
  SOURCES kinematics_test.cpp joint_limits_test.cpp segment_distance_test.cpp workspace_test.cpp
          inverse_kinematics_tangent_test.cpp
  LIBS pkm::geometry)
