#pragma once
// VTK output of a leg FE model for ParaView (VTK 9.1 XML, binary, zlib-compressed).
#include <string>
#include <vector>

#include "fem/static_analysis.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::postproc {

/// The six unit load cases at the reference node, named as in the output arrays.
inline constexpr std::array<const char*, 6> kUnitLoadNames{"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

/// Writes the leg as an unstructured grid: points = model nodes; cells = beams (VTK_LINE),
/// springs (VTK_LINE between their nodes, VTK_VERTEX for springs to ground), the rigid
/// platform segments (VTK_LINE), solids (VTK_QUADRATIC_TETRA / _HEXAHEDRON). Cell data:
/// part_id, element_kind (0 beam, 1 spring, 2 rigid, 3 solid), section_outer_radius_m (beams; 0 otherwise); per load
/// case c in `case_names` (columns of `solution`): beam axial_force_N_c, shear_force_N_c, torsion_N_m_c,
/// bending_moment_N_m_c (largest magnitude over the two ends), spring_force_N_c. Point data per case: displacement_m_c,
/// rotation_rad_c, and for solids stress_Pa_c (nodal average, symmetric tensor) and von_mises_Pa_c. Field data:
/// part_names, load_case_names, convention. Atomic (temporary + rename).
void write_leg_vtu(const std::string& path, const mesh::LegFeModel& leg, const fem::StaticAnalysis& analysis,
                   const fem::StaticSolution& solution, const std::vector<std::string>& case_names,
                   const std::string& convention);

/// The same from a DOF map and displacements (full DOFs x cases) instead of an analysis: for a
/// model drawn but not solved (the reduced leg expanded to its solids, mesh/reduced_leg_expansion.hpp).
void write_leg_vtu(const std::string& path, const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                   const Eigen::MatrixXd& displacements, const std::vector<std::string>& case_names,
                   const std::string& convention);

/// The same for one load case (column `load_case` of `solution`), with the per-case arrays
/// under plain names (displacement_m, rotation_rad, axial_force_N, ...), so that a .pvd over
/// such files lets ParaView step through the load cases with one Warp By Vector.
void write_leg_vtu_single_case(const std::string& path, const mesh::LegFeModel& leg,
                               const fem::StaticAnalysis& analysis, const fem::StaticSolution& solution,
                               Eigen::Index load_case, const std::string& case_name, const std::string& convention);

void write_leg_vtu_single_case(const std::string& path, const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                               const Eigen::MatrixXd& displacements, Eigen::Index load_case,
                               const std::string& case_name, const std::string& convention);

/// One file of a ParaView collection.
struct PvdEntry {
  double timestep = 0.0;
  std::string file;  ///< relative to the .pvd
  std::string name;  ///< written as the dataset's name attribute
};
/// Writes a .pvd collection (VTK 9.1 has no writer for it), atomically.
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace pkm::postproc
