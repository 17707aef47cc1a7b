# pkm::postproc — reports (text, JSON) and VTK output. VTK lives here only.
pkm_add_library(postproc SOURCES
  atomic_file.cpp
  pose_report.cpp
  workspace_output.cpp
  point_cloud_vtk.cpp
  stiffness_report.cpp
  stiffness_comparison.cpp
  comparison_report.cpp
  leg_vtk.cpp
  richardson.cpp
  matrix_json.cpp)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(pkm_postproc
  PUBLIC pkm::geometry nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_link_libraries(pkm_postproc PUBLIC pkm::analytic)
target_link_libraries(pkm_postproc PUBLIC pkm::mesh pkm::fem)
# issue 7: the report of a batch's results store (pkmfem report)
target_sources(pkm_postproc PRIVATE report_builder.cpp report_html.cpp report_convergence.cpp)
# issue 6: VTK of the joint solids (pkmfem joints --vtk)
target_sources(pkm_postproc PRIVATE joint_vtk.cpp)
