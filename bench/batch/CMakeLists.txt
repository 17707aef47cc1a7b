# The 37 x 73 sub-workspace sweep (analytic + FE beam) with 1/2 threads and 1/2 MPI
# ranks: `cmake --build BUILD --target bench_batch` prints seconds, poses/s and speed-ups.
add_custom_target(bench_batch
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch_bench.sh $<TARGET_FILE:pkmfem>
          ${PROJECT_SOURCE_DIR}/cases/config1_subworkspace.toml
  DEPENDS pkmfem USES_TERMINAL)
