add_executable(geometry_bench geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE pkm::geometry benchmark::benchmark pkm::compile_options)
