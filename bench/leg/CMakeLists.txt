add_executable(leg_bench leg_bench.cpp)
target_link_libraries(leg_bench PRIVATE pkm::pipeline pkm::casefile benchmark::benchmark pkm::compile_options)
target_compile_definitions(leg_bench PRIVATE PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The joint solids in the leg over the 37 x 73 map of Eq. 44, cold and warm cache:
# `cmake --build BUILD --target bench_joint_solids`.
add_custom_target(bench_joint_solids
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/joint_solids_bench.sh $<TARGET_FILE:pkmfem>
          ${PROJECT_SOURCE_DIR}/cases/config1_subworkspace.toml
  DEPENDS pkmfem USES_TERMINAL)
