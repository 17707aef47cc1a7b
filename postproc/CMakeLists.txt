# pkm::postproc: comparisons, reports (text, JSON, Markdown, HTML, figures) and VTK output.
# VTK lives here only.
pkm_add_library(postproc SOURCES
  pose_report.cpp
  workspace_output.cpp
  point_cloud_vtk.cpp
  stiffness_report.cpp
  sensitivity_report.cpp
  sensitivity_document.cpp
  stiffness_comparison.cpp
  comparison_report.cpp
  comparison_document.cpp
  document.cpp
  document_render.cpp
  leg_vtk.cpp
  matrix_json.cpp
  report_builder.cpp
  report_document.cpp
  report_set_document.cpp
  report_convergence.cpp
  report_extrapolation_document.cpp
  joint_vtk.cpp)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(pkm_postproc
  PUBLIC pkm::core pkm::geometry pkm::analytic pkm::mesh pkm::fem pkm::joints pkm::sensitivity nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
# What `pkmfem` (the analytic commands) links of this room.
pkm_light_sources(matrix_json.cpp point_cloud_vtk.cpp pose_report.cpp stiffness_report.cpp workspace_output.cpp)
