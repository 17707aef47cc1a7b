# Start-up of the light commands as whole processes (the bar: <= 30 ms):
# `cmake --build BUILD --target bench_startup`.
add_custom_target(bench_startup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/startup_bench.sh $<TARGET_FILE:pkmfem>
  DEPENDS pkmfem USES_TERMINAL)
