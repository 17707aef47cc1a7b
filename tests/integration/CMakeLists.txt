# Integration tests: the built programs end to end (pkmfem and pkmfem-fe, mpirun), the
# command handlers fuzzed in process, and the outputs opened by the programs users open them
# with (ParaView, Chromium).
find_package(nlohmann_json 3.10 REQUIRED)

# The command line: exit codes and kinds, outputs of every light command and of compare.
pkm_add_test(NAME cli_tests SOURCES cli_test.cpp LIBS pkm::core nlohmann_json::nlohmann_json RUNS_PKMFEM)

# The light program keeps the finite-element rooms' libraries out of its start-up: no Gmsh,
# SuiteSparse or MPI among what it loads (the FE commands run in pkmfem-fe).
add_test(NAME pkmfem_loads_no_fe_library
         COMMAND bash -c "set -o pipefail; libs=$(ldd \"$1\") && ! grep -E 'libgmsh|libcholmod|libumfpack|libmpi|libTKernel' <<< \"$libs\"" _ $<TARGET_FILE:pkmfem>)
set_tests_properties(pkmfem_loads_no_fe_library PROPERTIES LABELS fast)

# Seeded mutation fuzzing of the shipped cases through the pose, analytic and compare
# handlers, in process (the same apps and exit-code mapping as the programs).
# The command handlers are the programs' own objects (apps/CMakeLists.txt).
pkm_add_test(NAME case_fuzz_tests SOURCES case_fuzz_test.cpp
  LIBS pkm_app_light_commands pkm_app_compare_command pkm_app_common pkm::pipeline pkm::casefile pkm::postproc
       pkm::analytic pkm::geometry fmt::fmt)

# slow: `pkmfem joints` end to end on the default joints
pkm_add_test(NAME joints_cli_test SOURCES joints_cli_test.cpp LIBS pkm::joints nlohmann_json::nlohmann_json
             LABELS slow RUNS_PKMFEM)
pkm_add_test(NAME sensitivity_cli_tests SOURCES sensitivity_cli_test.cpp LIBS nlohmann_json::nlohmann_json
             LABELS slow RUNS_PKMFEM)
# slow: Gmsh meshes the links (a failed mesh leaves libgmsh's leaks for LeakSanitizer)
pkm_add_test(NAME solid_cli_tests SOURCES solid_cli_test.cpp LABELS slow RUNS_PKMFEM)

# Batches through the program and mpirun: two ranks vs serial, a dying rank, report
# figures, interruption by signals, full and read-only file systems.
pkm_add_test(NAME batch_cli_tests SOURCES batch_cli_test.cpp LIBS pkm_batch_test_support LABELS slow RUNS_PKMFEM)
pkm_add_test(NAME batch_interrupt_tests SOURCES batch_interrupt_test.cpp LIBS pkm_batch_test_support
             LABELS slow SERIAL RUNS_PKMFEM)
pkm_add_test(NAME batch_io_tests SOURCES batch_io_test.cpp LIBS pkm_batch_test_support LABELS slow RUNS_PKMFEM)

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

# Headless Chromium opens the HTML pages pkmfem writes (comparison.html, report.html) and
# fails on any resource that does not load, console error or uncaught exception; screenshots
# stay in the build folder. Registered when Debian's chromium is installed (scripts/install-deps.sh).
find_program(PKM_CHROMIUM chromium PATHS /usr/bin)
if(PKM_CHROMIUM)
  add_test(NAME html_reports_load_in_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.sh $<TARGET_FILE:pkmfem> ${PROJECT_SOURCE_DIR}
                   ${PKM_CHROMIUM} ${CMAKE_CURRENT_BINARY_DIR}/browser_check)
  set_tests_properties(html_reports_load_in_chromium PROPERTIES LABELS "slow;browser" TIMEOUT 600)
  message(STATUS "Browser check: ${PKM_CHROMIUM}")
else()
  message(STATUS "Browser check: not registered (no chromium: apt-get install chromium, scripts/install-deps.sh)")
endif()
# slow: compare with the joints as their contact tangents (coarse joints), the tangents' cache
pkm_add_test(NAME contact_joints_cli_tests SOURCES contact_joints_cli_test.cpp LIBS nlohmann_json::nlohmann_json
             LABELS slow RUNS_PKMFEM)
