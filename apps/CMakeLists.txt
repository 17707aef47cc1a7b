# The `pkmfem` command line (CLI11), thin over the libraries, as two programs:
#   pkmfem     pose, analytic, workspace; hands the finite-element commands over to pkmfem-fe
#              by exec, so it links neither Gmsh nor SuiteSparse nor MPI (--as-needed keeps
#              the libraries it does not call out of its start-up);
#   pkmfem-fe  compare, convergence, batch, report, joints.
# Building pkmfem builds both.
set(pkm_app_definitions
  PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PKMFEM_VERSION="${PROJECT_VERSION}"
  PKM_PRINTED_VALUES="${PROJECT_SOURCE_DIR}/data/paper/tian2019-printed-values.toml")

add_library(pkm_app_common STATIC command_line.cpp run_app.cpp pose_limits.cpp)
target_include_directories(pkm_app_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(pkm_app_common PRIVATE ${pkm_app_definitions})
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(pkm_app_common PUBLIC pkm::core pkm::geometry CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt pkm::compile_options)

# Command handlers that two programs share are compiled once, as object libraries:
# pose and analytic (pkmfem and the case fuzz test), compare (pkmfem-fe and the fuzz test).
add_library(pkm_app_light_commands OBJECT pose_command.cpp analytic_command.cpp)
target_compile_definitions(pkm_app_light_commands PRIVATE ${pkm_app_definitions})
target_link_libraries(pkm_app_light_commands PRIVATE pkm_app_common pkm::casefile pkm::postproc pkm::analytic
                      pkm::geometry fmt::fmt pkm::compile_options)
add_library(pkm_app_compare_command OBJECT compare_command.cpp superelement_option.cpp)
target_compile_definitions(pkm_app_compare_command PRIVATE ${pkm_app_definitions})
target_link_libraries(pkm_app_compare_command PRIVATE pkm_app_common pkm::pipeline pkm::casefile pkm::postproc
                      pkm::geometry fmt::fmt pkm::compile_options)

add_executable(pkmfem-fe fe_main.cpp convergence_command.cpp batch_command.cpp mpi_launch.cpp report_command.cpp
  joints_command.cpp joints_report.cpp joint_value_json.cpp sensitivity_command.cpp)
target_compile_definitions(pkmfem-fe PRIVATE ${pkm_app_definitions})
target_link_libraries(pkmfem-fe PRIVATE pkm_app_compare_command pkm_app_common pkm::batch pkm::joints pkm::pipeline pkm::casefile
                      pkm::postproc pkm::geometry fmt::fmt pkm::compile_options)

add_executable(pkmfem main.cpp fe_handover.cpp workspace_command.cpp)
target_compile_definitions(pkmfem PRIVATE ${pkm_app_definitions})
target_link_libraries(pkmfem PRIVATE pkm_app_light_commands pkm_app_common pkm::casefile pkm::postproc pkm::analytic pkm::geometry
                      fmt::fmt pkm::compile_options)
target_link_options(pkmfem PRIVATE -Wl,--as-needed)
add_dependencies(pkmfem pkmfem-fe)
