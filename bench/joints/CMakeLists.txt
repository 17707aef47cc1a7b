add_executable(joints_bench joints_bench.cpp)
target_link_libraries(joints_bench PRIVATE pkm::joints benchmark::benchmark pkm::compile_options)
target_compile_definitions(joints_bench PRIVATE PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
