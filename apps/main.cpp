// pkmfem: the command line. Thin over the libraries: parse, load the case, call, print.
// Exit codes: 0 success, 1 the user's error (core::Error of kind input, pose, numerical or io),
// 2 usage, 3 internal error, 4 a batch that stopped with poses left (interrupted, --max-poses).
#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/command_line.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pkmfem " PKMFEM_VERSION
               ": finite-element verification of the stiffness of parallel-mechanism legs "
               "(Tian et al. 2019, 2-PrRS+PR(P)S)"};
  app.set_version_flag("--version", "pkmfem " PKMFEM_VERSION);
  app.require_subcommand(1);
  pkm::apps::register_pose_command(app);
  pkm::apps::register_workspace_command(app);
  pkm::apps::register_analytic_command(app);
  pkm::apps::register_compare_command(app);
  pkm::apps::register_convergence_command(app);
  pkm::apps::register_batch_command(app);
  pkm::apps::register_report_command(app);
  pkm::apps::register_joints_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // A subcommand's own exit status (CLI11 derives RuntimeError from ParseError): batch
    // exits 4 when poses remain (interrupted, or --max-poses reached).
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error (bad option, missing file) exits 2.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const pkm::core::Error& e) {
    // Every error pkmfem throws on purpose: its kind alone decides the exit code.
    std::cerr << "pkmfem: " << pkm::core::to_string(e.kind()) << " error: " << e.what() << '\n';
    return pkm::core::exit_code(e.kind());
  } catch (const std::exception& e) {
    std::cerr << "pkmfem: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
