# pkm::casefile: case files and the joint stiffness file (TOML: toml++ appears only here,
# linked PRIVATE), validated on load and parsed into the option structs of the libraries
# that use them. SI units after load.
pkm_add_library(casefile SOURCES
  table_reader.cpp
  coordinate_box.cpp
  case_file.cpp
  case_stiffness.cpp
  physical_section.cpp
  printed_values.cpp
  fe_section.cpp
  joints_section.cpp
  study_section.cpp
  sensitivity_section.cpp
  joint_stiffness_file.cpp
  joint_stiffness_file_read.cpp)
target_link_libraries(pkm_casefile PUBLIC pkm::core pkm::geometry pkm::analytic pkm::mesh pkm::sensitivity
                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
