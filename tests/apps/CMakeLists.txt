find_package(nlohmann_json 3.10 REQUIRED)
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
