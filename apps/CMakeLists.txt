# The `pkmfem` command line (CLI11), thin over the libraries.
add_executable(pkmfem main.cpp command_line.cpp pose_command.cpp workspace_command.cpp analytic_command.cpp
  compare_command.cpp convergence_command.cpp batch_command.cpp report_command.cpp joints_command.cpp)
target_include_directories(pkmfem PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pkmfem PRIVATE
  PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PKMFEM_VERSION="${PROJECT_VERSION}"
  PKM_PRINTED_VALUES="${PROJECT_SOURCE_DIR}/data/paper/tian2019-printed-values.toml")
target_link_libraries(pkmfem PRIVATE pkm::batch pkm::joints pkm::pipeline pkm::casefile pkm::postproc
                      pkm::geometry CLI11::CLI11 fmt::fmt pkm::compile_options)
