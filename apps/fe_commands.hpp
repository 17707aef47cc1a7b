#pragma once
// The finite-element commands and their one-line descriptions. They live in the program
// pkmfem-fe (apps/fe_main.cpp), which links Gmsh, VTK, SuiteSparse and MPI; `pkmfem` lists
// them and hands them over to pkmfem-fe by exec (apps/fe_handover.cpp), so that pose,
// analytic and workspace start without loading those libraries.
#include <array>
#include <string_view>

namespace pkm::apps {

struct FeCommand {
  std::string_view name;
  std::string_view description;
};

inline constexpr std::array<FeCommand, 6> kFeCommands{{
    {"compare",
     "the 6x6 stiffness from FE and from the analytic model, entry by entry, with where and why they differ"},
    {"convergence",
     "mesh convergence of the solid leg model: 6x6 entries per level, observed order, Richardson extrapolation, "
     "against the beam model"},
    {"batch",
     "run every pose of the case's [study] (FE and analytic), resumably, into a results store; under mpirun "
     "across the ranks"},
    {"report", "turn a results store into an HTML report with figures (PNG, SVG)"},
    {"joints",
     "bonded stiffness of the S and R joint solids over mesh levels (and, with [joints.contact] interface = "
     "\"contact\", the contact load-deflection curves); writes the joint stiffness file (Ksp, Krp) and compares "
     "with the paper and K10"},
    {"sensitivity",
     "derivatives and elasticities of the stiffness (entries, eigenvalues, indices) with respect to every physical "
     "input, for the analytic and FE beam models, ranked, with tornado charts"},
}};

/// The description of FE command `name` (empty for an unknown name).
[[nodiscard]] constexpr std::string_view fe_command_description(std::string_view name) noexcept {
  for (const auto& c : kFeCommands)
    if (c.name == name) return c.description;
  return {};
}

}  // namespace pkm::apps
