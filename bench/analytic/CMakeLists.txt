# Pose evaluations per second of the analytic model: IK, Jacobians and K on one core.
add_executable(bench_analytic analytic_bench.cpp)
target_link_libraries(bench_analytic PRIVATE pkm::analytic benchmark::benchmark pkm::compile_options)
