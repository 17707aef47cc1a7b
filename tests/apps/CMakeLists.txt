find_package(nlohmann_json 3.10 REQUIRED)
pkm_add_test(NAME cli_tests SOURCES cli_test.cpp LIBS pkm::core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>")
add_dependencies(cli_tests pkmfem)

# The light program keeps the finite-element rooms' libraries out of its start-up: no Gmsh,
# SuiteSparse or MPI among what it loads (the FE commands run in pkmfem-fe).
add_test(NAME pkmfem_loads_no_fe_library
         COMMAND bash -c "set -o pipefail; libs=$(ldd \"$1\") && ! grep -E 'libgmsh|libcholmod|libumfpack|libmpi|libTKernel' <<< \"$libs\"" _ $<TARGET_FILE:pkmfem>)
set_tests_properties(pkmfem_loads_no_fe_library PROPERTIES LABELS fast)

# Seeded mutation fuzzing of the shipped cases through the pose, analytic and compare
# handlers, in process (the same apps and exit-code mapping as the programs).
pkm_add_test(NAME case_fuzz_tests
  SOURCES case_fuzz_test.cpp ${PROJECT_SOURCE_DIR}/apps/pose_command.cpp ${PROJECT_SOURCE_DIR}/apps/analytic_command.cpp
          ${PROJECT_SOURCE_DIR}/apps/compare_command.cpp ${PROJECT_SOURCE_DIR}/apps/superelement_option.cpp
  LIBS pkm_app_common pkm::pipeline pkm::casefile pkm::postproc pkm::analytic pkm::geometry fmt::fmt)
target_compile_definitions(case_fuzz_tests PRIVATE PKMFEM_VERSION="${PROJECT_VERSION}")
