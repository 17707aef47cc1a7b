# pkm::cases — case files (TOML, only here), their validation, and later the batch runner.
pkm_add_library(cases SOURCES
  table_reader.cpp
  coordinate_box.cpp
  case_file.cpp
  physical_section.cpp
  printed_values.cpp
  fe_section.cpp
  joints_section.cpp
  joint_stiffness_file.cpp
  joint_extraction.cpp
  joint_k10_change.cpp
  leg_evaluation.cpp
  assumption_chain.cpp)
target_link_libraries(pkm_cases PUBLIC pkm::geometry PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
target_link_libraries(pkm_cases PUBLIC pkm::analytic)
target_link_libraries(pkm_cases PUBLIC pkm::mesh pkm::fem)
# The batch (issue 7): [study] section, pose sets, per-pose evaluation, results store,
# local threads and MPI ranks. MPI is used in mpi_runner.cpp only.
target_sources(pkm_cases PRIVATE
  study_section.cpp
  study_poses.cpp
  study_evaluation.cpp
  result_store.cpp
  batch_progress.cpp
  batch_runner.cpp
  mpi_runner.cpp)
target_link_libraries(pkm_cases PUBLIC pkm::postproc PRIVATE MPI::MPI_CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)  # batch_runner.cpp: one OpenMP thread per worker
target_link_libraries(pkm_cases PRIVATE OpenMP::OpenMP_CXX)
target_compile_definitions(pkm_cases PRIVATE PKMFEM_VERSION="${PROJECT_VERSION}")
