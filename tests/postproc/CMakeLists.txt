pkm_add_test(NAME postproc_tests SOURCES point_cloud_vtk_test.cpp stiffness_comparison_test.cpp document_test.cpp
  report_figures_test.cpp
  LIBS pkm::postproc pkm::geometry VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
# The leg's VTK of an FE evaluation (pipeline::evaluate_fe builds the input).
pkm_add_test(NAME postproc_leg_vtk_test SOURCES leg_vtk_test.cpp
  LIBS pkm::postproc pkm::pipeline pkm::casefile pkm::mesh pkm::fem pkm::geometry
       VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
