#pragma once
// Parsing and running a command line, with the exit codes of every pkmfem program in one
// place: 0 success; 1 the user's error (core::Error of kind input, pose, numerical or io);
// 2 usage; 3 internal error; a subcommand's own status (batch: 4 when poses remain).
#include <CLI/CLI.hpp>

namespace pkm::apps {

/// The top-level App of a pkmfem program: name, description, --version, one subcommand.
void configure_app(CLI::App& app);

/// Parses argv into `app` (running the chosen subcommand's callback) and maps what it throws
/// to an exit code, printing errors on stderr as "pkmfem: <kind> error: <message>".
[[nodiscard]] int run_app(CLI::App& app, int argc, char** argv);

}  // namespace pkm::apps
