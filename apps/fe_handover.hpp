#pragma once

namespace pkm::apps {

/// Replaces this process by pkmfem-fe (the program of that name in the folder of the running
/// executable) with the same arguments, environment, process id and signals: under mpirun
/// each rank becomes a pkmfem-fe rank. Returns only on failure, after printing why (exit 3:
/// an installation without pkmfem-fe is pkmfem's fault, not the user's).
[[nodiscard]] int hand_over_to_fe_program(int argc, char** argv);

}  // namespace pkm::apps
