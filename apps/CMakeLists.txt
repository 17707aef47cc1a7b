# The `pkmfem` command line (CLI11), thin over the libraries.
add_executable(pkmfem main.cpp command_line.cpp pose_command.cpp workspace_command.cpp analytic_command.cpp
  compare_command.cpp convergence_command.cpp)
# issue 7: batch runs and their reports
target_sources(pkmfem PRIVATE batch_command.cpp report_command.cpp)
# issue 6: joint stiffness extraction
target_sources(pkmfem PRIVATE joints_command.cpp)
target_compile_definitions(pkmfem PRIVATE PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(pkmfem PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pkmfem PRIVATE PKMFEM_VERSION="${PROJECT_VERSION}")
target_link_libraries(pkmfem PRIVATE pkm::cases pkm::postproc pkm::geometry CLI11::CLI11 fmt::fmt
                      pkm::compile_options)
