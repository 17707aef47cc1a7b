#pragma once
// `pkmfem batch --ranks N`: pkmfem starts mpirun itself, so that Ctrl-C ends an MPI batch as
// it ends a single process (results.csv written, exit status 4). Under a plain `mpirun`,
// Ctrl-C reaches mpirun, which kills the job and exits 1 (OpenMPI's rule); here mpirun runs
// in its own process group, out of the terminal's reach, and pkmfem turns the first SIGINT,
// SIGTERM or SIGUSR1 into a SIGUSR1 to mpirun, which OpenMPI forwards to every rank as a stop request
// (batch/stop_request.hpp). A second SIGINT is passed on as SIGINT: mpirun ends the job at once.
#include <string>
#include <vector>

namespace pkm::apps {

/// Runs `mpirun -np ranks <this program> <args>` (args: the batch command line without
/// --ranks) and returns its exit status; 128 + signal when mpirun is killed by one. Throws
/// core::Error (input) when no mpirun is on PATH.
[[nodiscard]] int run_under_mpirun(int ranks, const std::vector<std::string>& args);

}  // namespace pkm::apps
