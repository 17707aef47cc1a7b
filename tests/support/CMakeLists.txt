# pkm::test_support: fixtures the tests and benchmarks share. The Hertz contact models
# (sphere on a flat, cylinder in a bore) mesh with Gmsh directly.
add_library(pkm_test_support STATIC hertz_models.cpp)
add_library(pkm::test_support ALIAS pkm_test_support)
target_include_directories(pkm_test_support PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pkm_test_support PUBLIC pkm::mesh pkm::fem PRIVATE Gmsh::Gmsh fmt::fmt pkm::compile_options)
