#include "apps/run_app.hpp"

#include <iostream>

#include "core/error.hpp"

namespace pkm::apps {

void configure_app(CLI::App& app) {
  app.name("pkmfem");
  app.description("pkmfem " PKMFEM_VERSION
                  ": finite-element verification of the stiffness of parallel-mechanism legs "
                  "(Tian et al. 2019, 2-PrRS+PR(P)S)");
  app.set_version_flag("--version", "pkmfem " PKMFEM_VERSION);
  app.require_subcommand(1);
}

int run_app(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // A subcommand's own exit status (CLI11 derives RuntimeError from ParseError): batch
    // exits 4 when poses remain (interrupted, or --max-poses reached).
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error (bad option, missing file) exits 2.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const core::Error& e) {
    // Every error pkmfem throws on purpose: its kind alone decides the exit code.
    std::cerr << "pkmfem: " << core::to_string(e.kind()) << " error: " << e.what() << '\n';
    return core::exit_code(e.kind());
  } catch (const std::exception& e) {
    std::cerr << "pkmfem: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}

}  // namespace pkm::apps
