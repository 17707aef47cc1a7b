#pragma once
// VTK output of a meshed joint (mesh/joint_models.hpp) and its unit-load fields for
// ParaView (VTK 9.1 XML unstructured grid, binary, zlib-compressed, written atomically).
#include <string>

#include "joints/bonded_extraction.hpp"
#include "joints/joint_contact.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::postproc {

/// Points = the joint's mesh nodes; cells = its tet10 (VTK_QUADRATIC_TETRA, pkm::fem's node
/// order is VTK's). Cell data: part_id (index into the field data part_names). Point data
/// for each direction name n of `stiffness` (which must have been extracted with fields):
/// displacement_m_<n> (3 components, a 1 N force along the direction at the joint centre)
/// and von_mises_Pa_<n>; point data mounting (1 on held nodes) and loaded (1 on the coupled
/// face). Field data: part_names, direction_names, stiffness_n_per_m (per direction),
/// convention. Throws std::invalid_argument when the fields are missing or of the wrong
/// size, std::runtime_error when the file cannot be written.
void write_joint_vtu(const std::string& path, const mesh::JointMesh& joint, const joints::JointStiffness& stiffness,
                     const std::string& convention);

/// The contact solution of one direction at one load (joints/joint_contact.hpp): points = the
/// contact model's mesh nodes then the master-side copies of the interface nodes (so the two
/// sides of the interface are separate points), cells = its tet10, cell data part_id. Point
/// data: displacement_m (3), von_mises_Pa, and on the paired slave nodes contact_pressure_Pa,
/// gap_m (NaN on every other point), contact_active (1 in contact, else 0), contact_paired
/// (1 on the paired slave nodes). Field data: part_names, direction, load_direction (3),
/// load_n, convention. Throws std::invalid_argument for inconsistent fields.
void write_joint_contact_vtu(const std::string& path, const joints::JointContactFields& fields,
                             const std::vector<std::string>& part_names, const std::string& direction,
                             const std::string& convention);

/// A joint's contact tangent drawn on its contact model's mesh (points and cells as
/// write_joint_contact_vtu): per unit load `column_names[i]` (joints::FrozenSetTangent::fields),
/// point data displacement_m_<name> (3), von_mises_Pa_<name> and contact_pressure_Pa_<name>
/// (the response per unit load on the frozen active set); gap_m, contact_active and
/// contact_paired of the preload's state. Field data: part_names, unit_loads, convention.
/// Throws std::invalid_argument for inconsistent fields or fields of different models.
void write_joint_tangent_vtu(const std::string& path, const std::vector<joints::JointContactFields>& columns,
                             const std::vector<std::string>& column_names, const std::vector<std::string>& part_names,
                             const std::string& convention);

}  // namespace pkm::postproc
