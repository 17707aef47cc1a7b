#pragma once
// CalculiX cross-check helpers (tests and benchmarks only): write a C3D10/C3D20 deck of a
// tube cantilever with nodal loads, run ccx, and read the nodal displacements back.
// Every number is printed with at most 20 characters (ccx truncates longer fields), and
// the pkmfem side is built from the very same printed numbers (round_trip), so that both
// codes solve the identical discrete problem.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "fem/types.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh::ccx {

/// "%.12e": at most 19 characters for any double (e.g. -1.234567890123e-03).
std::string number(double v);
/// The double ccx reads from number(v).
double round_trip(double v);

/// One load case: forces on mesh nodes (0-based mesh indices), global axes.
struct NodalForces {
  std::string name;
  std::vector<std::pair<std::int32_t, fem::Vec3>> forces;
};

/// Writes <path>.inp: nodes (rounded by number()), C3D10 or C3D20 elements, root nodes
/// fixed in 1-3, E and nu, one *STATIC step per load case (*CLOAD, OP=NEW), and *NODE PRINT
/// of U for the node set `print_nodes` (all tip nodes if empty).
void write_deck(const std::string& path_without_ext, const TubeMesh& tube, const fem::IsotropicMaterial& material,
                const std::vector<NodalForces>& cases, const std::vector<std::int32_t>& print_nodes = {});

/// Runs `ccx -i <path>` in the file's directory (OMP_NUM_THREADS as given); returns the exit
/// code. Output goes to <path>.log.
int run(const std::string& path_without_ext, int threads = 2);

/// Parses the displacement blocks of <path>.dat: one map (mesh index -> u) per step, in order.
std::vector<std::map<std::int32_t, fem::Vec3>> read_displacements(const std::string& path_without_ext);

/// Equal nodal forces F/n on the tip nodes (axial or transverse), and a torque T as
/// tangential forces T r_perp / sum |r|^2 (a rigid-rotation-conjugate distribution).
NodalForces tip_force(const TubeMesh& tube, const fem::Vec3& total_force, const std::string& name);
NodalForces tip_torque(const TubeMesh& tube, double torque_nm, const std::string& name);

}  // namespace pkm::mesh::ccx
