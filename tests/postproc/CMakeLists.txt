pkm_add_test(NAME postproc_tests SOURCES point_cloud_vtk_test.cpp stiffness_comparison_test.cpp
  LIBS pkm::postproc pkm::geometry VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# ParaView itself opens and warps the VTK output: registered when the pvpython
# wrapper of scripts/fetch-paraview-python.sh exists (scripts/run-tests.sh runs it first).
find_program(PKM_PVPYTHON pvpython-pkmfem HINTS $ENV{PKMFEM_PARAVIEW_DIR} /opt/pkmfem/paraview-python
             NO_DEFAULT_PATH)
if(PKM_PVPYTHON)
  add_test(NAME paraview_opens_vtk
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview_check.sh $<TARGET_FILE:pkmfem> ${PROJECT_SOURCE_DIR}
                   ${PKM_PVPYTHON} ${CMAKE_CURRENT_BINARY_DIR}/paraview_check)
  set_tests_properties(paraview_opens_vtk PROPERTIES LABELS "slow;paraview" TIMEOUT 600)
  message(STATUS "ParaView check: ${PKM_PVPYTHON}")
else()
  message(STATUS "ParaView check: not registered (no pvpython-pkmfem: run scripts/fetch-paraview-python.sh)")
endif()
