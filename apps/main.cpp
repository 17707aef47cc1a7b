// pkmfem: the command line. Thin over the libraries: parse, load the case, call, print.
// Exit codes: 0 success, 1 bad input (case file, pose, limits), 2 usage, 3 internal error.
#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/command_line.hpp"
#include "cases/case_error.hpp"
#include "fem/contact.hpp"
#include "geometry/errors.hpp"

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
  } catch (const pkm::cases::CaseError& e) {
    std::cerr << "pkmfem: case error: " << e.what() << '\n';
    return 1;
  } catch (const pkm::geometry::PoseError& e) {
    std::cerr << "pkmfem: pose error: " << e.what() << '\n';
    return 1;
  } catch (const pkm::geometry::ParameterError& e) {
    std::cerr << "pkmfem: parameter error: " << e.what() << '\n';
    return 1;
  } catch (const pkm::fem::ContactError& e) {
    std::cerr << "pkmfem: contact error: " << e.what() << '\n';
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "pkmfem: invalid argument: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pkmfem: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
