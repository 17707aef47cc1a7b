find_package(nlohmann_json 3.10 REQUIRED)
pkm_add_test(NAME cli_tests SOURCES cli_test.cpp LIBS pkm::core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>")
add_dependencies(cli_tests pkmfem)

# The light program keeps the finite-element rooms' libraries out of its start-up: no Gmsh,
# SuiteSparse or MPI among what it loads (the FE commands run in pkmfem-fe).
add_test(NAME pkmfem_loads_no_fe_library
         COMMAND bash -c "set -o pipefail; libs=$(ldd \"$1\") && ! grep -E 'libgmsh|libcholmod|libumfpack|libmpi|libTKernel' <<< \"$libs\"" _ $<TARGET_FILE:pkmfem>)
set_tests_properties(pkmfem_loads_no_fe_library PROPERTIES LABELS fast)
