pkm_add_test(NAME postproc_tests SOURCES point_cloud_vtk_test.cpp stiffness_comparison_test.cpp text_table_test.cpp
  LIBS pkm::postproc pkm::geometry VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
