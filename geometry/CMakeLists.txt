# pkm::geometry — the leg's architecture, poses, kinematics, joint frames, limits and
# workspace sampling. Knows no FE. CGAL lives in segment_distance_cgal.cpp only.
pkm_add_library(geometry SOURCES
  leg_parameters.cpp
  inverse_kinematics.cpp
  inverse_kinematics_tangent.cpp
  forward_kinematics.cpp
  joint_limits.cpp
  segment_distance_cgal.cpp
  workspace.cpp)
target_link_libraries(pkm_geometry PUBLIC pkm::core Eigen3::Eigen PRIVATE fmt::fmt CGAL::CGAL Threads::Threads)
