find_package(nlohmann_json 3.10 REQUIRED)
pkm_add_test(NAME cli_tests SOURCES cli_test.cpp LIBS pkm::core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>")
add_dependencies(cli_tests pkmfem)
