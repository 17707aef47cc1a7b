# pkm::batch: pose sets, per-pose evaluation for a study, the results store, progress, and
# the runners: threads (OpenMP) and MPI ranks, the only place either appears.
pkm_add_library(batch SOURCES
  study_poses.cpp
  pose_record.cpp
  pose_record_reader.cpp
  study_evaluation.cpp
  record_check.cpp
  record_sensitivity.cpp
  record_extrapolation.cpp
  result_store.cpp
  report_data.cpp
  report_sensitivity.cpp
  report_extrapolation.cpp
  report_fe_eigenvalues.cpp
  batch_progress.cpp
  batch_runner.cpp
  stop_request.cpp
  mpi_runner.cpp)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(pkm_batch PUBLIC pkm::pipeline pkm::casefile pkm::postproc pkm::sensitivity
                      PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX fmt::fmt)
target_compile_definitions(pkm_batch PRIVATE PKMFEM_VERSION="${PROJECT_VERSION}")
