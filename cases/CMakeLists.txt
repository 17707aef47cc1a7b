# pkm::cases — case files (TOML, only here), their validation, and later the batch runner.
pkm_add_library(cases SOURCES
  table_reader.cpp
  case_file.cpp
  physical_section.cpp
  printed_values.cpp
  fe_section.cpp
  leg_evaluation.cpp
  assumption_chain.cpp)
target_link_libraries(pkm_cases PUBLIC pkm::geometry PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
target_link_libraries(pkm_cases PUBLIC pkm::analytic)
target_link_libraries(pkm_cases PUBLIC pkm::mesh pkm::fem)
