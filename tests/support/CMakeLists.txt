# pkm::test_support: fixtures the tests and benchmarks share: the Hertz contact models
# (sphere on a flat, cylinder in a bore; they mesh with Gmsh directly), the CalculiX deck
# writer and reader (ccx_deck), fresh temporary folders (temp_folder.hpp) and running the
# built program (pkmfem_run.hpp, header only: it needs GoogleTest and PKMFEM_BINARY).
add_library(pkm_test_support STATIC hertz_models.cpp ccx_deck.cpp)
add_library(pkm::test_support ALIAS pkm_test_support)
target_include_directories(pkm_test_support PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pkm_test_support PUBLIC pkm::mesh pkm::fem PRIVATE Gmsh::Gmsh fmt::fmt pkm::compile_options)
