// pkmfem: the command line. The kinematic and analytic commands (pose, analytic, workspace)
// run here; the finite-element commands (apps/fe_commands.hpp) are handed over to the
// program pkmfem-fe beside this one, so that this program never loads Gmsh (with OpenCASCADE
// and FLTK), SuiteSparse or MPI. Exit codes: apps/run_app.hpp.
#include <CLI/CLI.hpp>
#include <string>

#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/fe_handover.hpp"
#include "apps/run_app.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && !pkm::apps::fe_command_description(argv[1]).empty()) {
    return pkm::apps::hand_over_to_fe_program(argc, argv);
  }
  CLI::App app;
  pkm::apps::configure_app(app);
  pkm::apps::register_pose_command(app);
  pkm::apps::register_workspace_command(app);
  pkm::apps::register_analytic_command(app);
  // Listed for --help; reached through hand_over_to_fe_program above.
  for (const auto& c : pkm::apps::kFeCommands) app.add_subcommand(std::string(c.name), std::string(c.description));
  return pkm::apps::run_app(app, argc, argv);
}
