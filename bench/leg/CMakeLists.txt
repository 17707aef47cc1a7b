add_executable(leg_bench leg_bench.cpp)
target_link_libraries(leg_bench PRIVATE pkm::pipeline pkm::casefile benchmark::benchmark pkm::compile_options)
target_compile_definitions(leg_bench PRIVATE PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
