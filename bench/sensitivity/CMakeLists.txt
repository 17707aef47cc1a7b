add_executable(sensitivity_bench sensitivity_bench.cpp)
target_link_libraries(sensitivity_bench PRIVATE pkm::pipeline pkm::sensitivity pkm::casefile fmt::fmt pkm::compile_options)
target_compile_definitions(sensitivity_bench PRIVATE PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
