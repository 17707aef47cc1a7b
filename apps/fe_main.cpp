// pkmfem-fe: the finite-element commands of pkmfem (apps/fe_commands.hpp), which `pkmfem`
// hands over to; run by hand it behaves as `pkmfem` restricted to these commands.
#include <CLI/CLI.hpp>

#include "apps/command_line.hpp"
#include "apps/run_app.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  pkm::apps::configure_app(app);
  pkm::apps::register_compare_command(app);
  pkm::apps::register_convergence_command(app);
  pkm::apps::register_batch_command(app);
  pkm::apps::register_report_command(app);
  pkm::apps::register_joints_command(app);
  return pkm::apps::run_app(app, argc, argv);
}
