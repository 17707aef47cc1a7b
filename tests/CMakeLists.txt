# GoogleTest suites, mirroring the source folders; integration/ runs the programs end to end. Labels: "fast" tests run in the
# ASan+UBSan CI build too; "slow" ones (large meshes, external codes) only in Release.
include(GoogleTest)

# pkm_add_test(NAME name SOURCES ... LIBS ... [LABELS fast|slow] [SERIAL] [RUNS_PKMFEM])
#   SERIAL: ctest runs the program's tests alone (tests that time the program itself, such as
#           the stop latency of an interrupted batch, and must not share the two cores).
#   RUNS_PKMFEM: the tests run the built programs (PKMFEM_BINARY) and mpirun (PKM_MPIRUN).
function(pkm_add_test)
  cmake_parse_arguments(ARG "SERIAL;RUNS_PKMFEM" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS fast)
  endif()
  if(PKM_FAST_TESTS_ONLY AND NOT "fast" IN_LIST ARG_LABELS)
    return()  # a build that runs only the fast set does not compile the slow programs
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
                        pkm::compile_options)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/*.hpp
  target_compile_definitions(${ARG_NAME} PRIVATE
    PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PKM_PRINTED_VALUES="${PROJECT_SOURCE_DIR}/data/paper/tian2019-printed-values.toml")
  if(ARG_RUNS_PKMFEM)
    target_compile_definitions(${ARG_NAME} PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>"
                               PKM_MPIRUN="${MPIEXEC_EXECUTABLE}")
    add_dependencies(${ARG_NAME} pkmfem)
    target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # pkmfem_run.hpp
  endif()
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" RUN_SERIAL ${serial} DISCOVERY_TIMEOUT 60)
endfunction()

# Style and layering of the whole tree (docs/architecture.md holds the layering rule).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering format PROPERTIES LABELS fast)
foreach(dir core geometry analytic fem mesh sensitivity casefile joints pipeline postproc batch integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
