#pragma once
// The [joints] section of a case file: the solid models of the S and R joints whose bonded
// stiffness `pkmfem joints` extracts (docs/joints.md). Lengths in mm (key suffix
// _mm, as the rest of the case file), moduli in Pa; SI after load.
#include <string>
#include <vector>

#include "mesh/joint_models.hpp"
#include "mesh/joint_names.hpp"

namespace pkm::casefile {

/// Every key is optional; the defaults are the C++ defaults of mesh/joint_models.hpp.
///   [joints]            levels (1..6, 3), refinement ("remesh" | "split", "remesh"),
///                       refinement_ratio ((1, 4], 2^(1/3): the DOFs double per level; with
///                       "split" it is 2 and may only be given as 2), ksp_direction ("axial" | "radial", "axial"),
///                       krp_direction ("radial_along_link" | "radial_across_clevis" | "axial",
///                       "radial_along_link")
///   [joints.mesh]       element_size_mm, interface_element_size_mm,
///                       interface_refinement_distance_mm (both joints)
///   [joints.spherical]  ball_diameter_mm, neck_diameter_mm, stud_length_mm,
///                       housing_diameter_mm, housing_depth_mm, housing_top_mm (may be <= 0),
///                       stud_youngs_modulus_pa, stud_poisson_ratio,
///                       housing_youngs_modulus_pa, housing_poisson_ratio
///   [joints.revolute]   pin_diameter_mm, eye_outer_diameter_mm, eye_thickness_mm,
///                       arm_length_mm, lug_outer_diameter_mm, lug_thickness_mm,
///                       lug_height_mm, axial_gap_mm, clevis_angle_deg ([-90, 90], 0: the
///                       lugs opposite the arm), {pin,eye,clevis}_youngs_modulus_pa,
///                       {pin,eye,clevis}_poisson_ratio
///   [joints.contact]    interface ("bonded" | "contact", "bonded"), clearance_um (>= 0, 0),
///                       preload_n (> 0, 250), load_n (> preload_n, 1000), load_steps (1..50,
///                       2), stiffness ("secant" | "tangent", "secant"), penalty_factor
///                       ((0, 1e6], 100), level (0..5, 0), levels (1..4 with level + levels
///                       - 1 <= 5, 1)
/// Level i meshes with both element sizes divided by refinement_ratio^i (level 0 = the
/// [joints.mesh] sizes), a new Gmsh mesh per level ("remesh"); or ("split") level i is the
/// level-0 mesh split into 8 i times (nested meshes, ratio 2, DOFs x8 per level); the
/// refinement distance is geometry and is kept.
/// The contact interface of `pkmfem joints` (joints/joint_contact.hpp): with interface =
/// "contact" every contact direction is loaded at preload_n + (load_n - preload_n) i /
/// load_steps, i = 0..load_steps, on the meshes of refinement level, level + 1, ...,
/// level + levels - 1, and Ksp / Krp become the chosen measure at load_n (secant load_n /
/// deflection; tangent the last step's difference quotient), Richardson-extrapolated over the
/// three finest contact levels by the bonded levels' rule (monotone with a positive observed
/// order; else the finest level's measure).
struct JointsContactSpec {
  std::string interface_model = "bonded";
  double clearance_m = 0.0;
  double preload_n = 250.0;
  double load_n = 1000.0;
  int load_steps = 2;
  mesh::ContactMeasure stiffness = mesh::ContactMeasure::secant;
  double penalty_factor = 100.0;
  int level = 0;
  int levels = 1;  ///< contact mesh levels: level .. level + levels - 1
  [[nodiscard]] bool contact() const { return interface_model == "contact"; }
  /// The curve's loads, preload first, load_n last.
  [[nodiscard]] std::vector<double> loads_n() const;
};

/// With refinement = "split", level i is i uniform splits; mesh/ accepts at most this many.
inline constexpr int kMaxUniformSplits = 4;

struct JointsSpec {
  mesh::SphericalJointOptions spherical;
  mesh::RevoluteJointOptions revolute;
  int levels = 3;
  std::string refinement = "remesh";             ///< "remesh" | "split"
  double refinement_ratio = 1.2599210498948732;  // 2^(1/3); 2 with "split"
  mesh::JointDirection ksp_direction = mesh::JointDirection::spherical_axial;
  mesh::JointDirection krp_direction = mesh::JointDirection::revolute_radial_along_link;
  JointsContactSpec contact;
};

/// The options of refinement level `level` (0 = as given).
[[nodiscard]] mesh::SphericalJointOptions spherical_at_level(const JointsSpec& s, int level);
[[nodiscard]] mesh::RevoluteJointOptions revolute_at_level(const JointsSpec& s, int level);

}  // namespace pkm::casefile
