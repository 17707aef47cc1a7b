// pkmfem-fe: the finite-element commands of pkmfem (apps/fe_commands.hpp), which `pkmfem`
// hands over to; run by hand it behaves as `pkmfem` restricted to these commands.
#include <signal.h>
#include <CLI/CLI.hpp>

#include <cstring>

#include "apps/command_line.hpp"
#include "apps/run_app.hpp"
#include "batch/stop_request.hpp"
#include "core/stop_signals.hpp"

int main(int argc, char** argv) {
  // pkmfem hands a batch over with the stop signals blocked (apps/fe_handover.cpp): install
  // the batch's handlers first, then unblock, so a signal of the first moments is a stop.
  if (argc > 1 && std::strcmp(argv[1], "batch") == 0) pkm::batch::install_stop_handlers();
  const sigset_t stops = pkm::core::stop_signal_set();
  ::sigprocmask(SIG_UNBLOCK, &stops, nullptr);
  CLI::App app;
  pkm::apps::configure_app(app);
  pkm::apps::register_compare_command(app);
  pkm::apps::register_convergence_command(app);
  pkm::apps::register_batch_command(app);
  pkm::apps::register_report_command(app);
  pkm::apps::register_joints_command(app);
  pkm::apps::register_sensitivity_command(app);
  return pkm::apps::run_app(app, argc, argv);
}
