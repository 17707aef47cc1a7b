cmake_minimum_required(VERSION 3.25)
project(pkmfem VERSION 0.1.0 LANGUAGES C CXX)

# pkmfem: finite-element verification of parallel-mechanism leg stiffness.
# One library target per folder (pkm::geometry, pkm::analytic, pkm::fem, ...);
# every third-party dependency is linked PRIVATE to the one folder that owns it.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PKM_WERROR "Treat compiler warnings as errors" OFF)
option(PKM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PKM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PKM_BUILD_BENCH "Build the benchmarks" ON)
option(PKM_UNITY_BUILD "Compile the libraries' and programs' sources in batches (unity build): a clean build in about half the time; an edit recompiles its batch" ON)
option(PKM_FAST_TESTS_ONLY "Build only the test programs labelled fast (the sanitizer build's set)" OFF)

include(PkmCompileOptions)

# ---- dependencies, each found for real -------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(SuiteSparse REQUIRED COMPONENTS CHOLMOD UMFPACK)
find_package(OpenBLAS REQUIRED)
find_package(Gmsh 4.8 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(MPI REQUIRED COMPONENTS CXX)

# A unity batch compiles up to 8 sources of one target as one translation unit, so each header
# (Eigen, fmt, nlohmann, CLI11) is compiled once per batch instead of once per file. It asks of
# the sources that no two files of a folder define the same file-local name: a helper two files
# need lives once, in core/ or the folder's detail/.
set(CMAKE_UNITY_BUILD ${PKM_UNITY_BUILD})
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(analytic)
add_subdirectory(fem)
add_subdirectory(mesh)
add_subdirectory(sensitivity)
add_subdirectory(casefile)
add_subdirectory(joints)
add_subdirectory(pipeline)
add_subdirectory(postproc)
add_subdirectory(batch)
add_subdirectory(apps)
# The tests and benchmarks are one program per file, mostly, with file-local fixtures of the
# same names: they build file by file.
set(CMAKE_UNITY_BUILD OFF)

# The fixtures the tests and the benchmarks share (tests/support/).
if(PKM_BUILD_TESTS OR PKM_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(PKM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PKM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

message(STATUS "pkmfem: Eigen ${Eigen3_VERSION}, SuiteSparse ${SuiteSparse_VERSION}, "
               "Gmsh ${Gmsh_VERSION}, CGAL ${CGAL_VERSION}, VTK ${VTK_VERSION}, "
               "OpenBLAS ${OpenBLAS_LIBRARY}")
