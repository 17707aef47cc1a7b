# Benchmarks of pkm::fem (and of the meshed tube, which needs pkm::mesh).
add_executable(fem_beam_model_bench beam_model_bench.cpp)
target_link_libraries(fem_beam_model_bench PRIVATE pkm::fem benchmark::benchmark pkm::compile_options)

# Driver of compare_ccx.sh (the tube mesh needs pkm::mesh; the deck writer is tests/support's).
add_executable(fem_tube_tool tube_tool.cpp)
target_link_libraries(fem_tube_tool PRIVATE pkm::test_support pkm::mesh pkm::fem OpenBLAS::OpenBLAS fmt::fmt
                      pkm::compile_options)

add_executable(fem_tube_factor_bench tube_factor_bench.cpp)
target_link_libraries(fem_tube_factor_bench PRIVATE pkm::mesh pkm::fem OpenBLAS::OpenBLAS benchmark::benchmark
                      pkm::compile_options)
