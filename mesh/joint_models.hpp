#pragma once
// Parametric solid models of the leg's two joints, built with Gmsh's OpenCASCADE kernel and
// meshed with tet10 (curved mid-edge nodes), refined near the interface between the parts,
// for the extraction of the joint stiffnesses Ksp (S joint) and Krp (R joint). SI units.
//
// Spherical joint (frame: joint centre at the origin, stud axis +z):
//   ball stud  = sphere of radius r_b at the origin  U  neck cylinder of radius r_n along +z
//                from z = 0 to z = stud_length (its end face is the loaded face);
//   housing    = cylinder of radius r_h about z from z = -housing_depth to z = housing_top
//                minus the ball (the socket). The neck leaves the ball at
//                z = sqrt(r_b^2 - r_n^2) > housing_top, so only the ball touches the housing.
//   interface  = the spherical cap z < housing_top shared by ball and socket;
//   mounting   = the housing's bottom face z = -housing_depth (held).
// Revolute joint (frame: joint centre at the origin, pin axis y, link along +z):
//   pin        = cylinder of radius r_p about y, y in [-L_p/2, L_p/2], L_p = t_e + 2 g + 2 t_l;
//   link eye   = (cylinder of radius r_e about y, |y| <= t_e/2)  U  (box |x| <= r_e,
//                |y| <= t_e/2, 0 <= z <= arm_length) minus the bore; its end face z =
//                arm_length is the loaded face;
//   clevis     = two lugs, each (cylinder of radius r_l about y over t_l)  U  (box |x| <= r_l,
//                -lug_height <= z <= 0) minus the bore, at |y| in [t_e/2 + g, t_e/2 + g + t_l],
//                turned about y by clevis_angle (0: the lugs straight opposite the arm);
//   interface  = the pin's surface inside the three bores;
//   mounting   = the lugs' bottom faces z = -lug_height (held).
// Gmsh is used in mesh/ only; the result is a plain mesh in pkm::fem's node order.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fem/model.hpp"
#include "mesh/joint_names.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {

/// Mesh density shared by both joints: tets of size element_size_m away from the interface,
/// interface_element_size_m within interface_refinement_distance_m of it, graded between.
/// With uniform_splits = k > 0 the mesh made at these sizes is then split k times (Gmsh's
/// refine: every tet into 8, the new boundary nodes placed on the geometry), so meshes with
/// k = 0, 1, 2 are nested (up to that boundary placement) and their sizes halve exactly.
struct JointMeshOptions {
  double element_size_m = 1.5e-3;
  double interface_element_size_m = 0.6e-3;
  double interface_refinement_distance_m = 2.0e-3;  ///< distance over which the size grades
  int uniform_splits = 0;
  bool verbose = false;
  /// The sizes of the final mesh (halved per split).
  [[nodiscard]] double effective_element_size_m() const { return element_size_m / (1 << uniform_splits); }
  [[nodiscard]] double effective_interface_element_size_m() const {
    return interface_element_size_m / (1 << uniform_splits);
  }
};

/// Spherical (S) joint; defaults sized for the paper's 10/7 mm links (a 10 mm ball stud).
struct SphericalJointOptions {
  double ball_diameter_m = 10.0e-3;
  double neck_diameter_m = 6.0e-3;
  double stud_length_m = 12.0e-3;  ///< ball centre to the stud's loaded end face
  double housing_diameter_m = 20.0e-3;
  double housing_depth_m = 9.0e-3;  ///< ball centre to the housing's mounting face
  double housing_top_m = 2.5e-3;    ///< ball centre to the housing's top face (>0: the socket wraps past the equator)
  /// The stud turned in its socket: the housing (with its mounting face) turned about the x axis
  /// through the ball centre, the stud staying along z, rad.
  double housing_tilt_rad = 0.0;
  fem::IsotropicMaterial stud_material{210.0e9, 0.3};     ///< steel
  fem::IsotropicMaterial housing_material{210.0e9, 0.3};  ///< steel
  JointMeshOptions mesh;
};
/// Throws GmshError naming the values unless 0 < r_n < r_b < r_h, sqrt(r_b^2 - r_n^2) >
/// housing_top > -r_b (the neck clears the socket and there is a socket), housing_depth > r_b,
/// stud_length > sqrt(r_b^2 - r_n^2), the materials are valid and the sizes positive; and, with
/// the housing tilted by t, unless the neck still clears the socket's rim:
/// housing_top tan|t| + r_n / cos t < sqrt(r_b^2 - housing_top^2).
void validate(const SphericalJointOptions& options);

/// Revolute (R) joint; defaults sized for the paper's 10 mm links (a 5 mm pin).
struct RevoluteJointOptions {
  double pin_diameter_m = 5.0e-3;
  double eye_outer_diameter_m = 12.0e-3;
  double eye_thickness_m = 8.0e-3;
  double arm_length_m = 12.0e-3;  ///< joint centre to the link's loaded end face
  double lug_outer_diameter_m = 12.0e-3;
  double lug_thickness_m = 4.0e-3;
  double lug_height_m = 10.0e-3;  ///< joint centre to the lugs' mounting faces
  double axial_gap_m = 0.5e-3;    ///< between the eye and each lug
  /// The relative angle of the parts: the clevis (both lugs) turned about the pin (+y) by this
  /// angle from straight opposite the eye's arm, in [-pi/2, pi/2]; the eye, the arm and the loaded
  /// face stay along +z. The leg's R joint turns so as it moves (joint_superelement.hpp).
  double clevis_angle_rad = 0.0;
  fem::IsotropicMaterial pin_material{210.0e9, 0.3};
  fem::IsotropicMaterial eye_material{210.0e9, 0.3};
  fem::IsotropicMaterial clevis_material{210.0e9, 0.3};
  JointMeshOptions mesh;
};
/// Throws GmshError naming the values unless 0 < d_p < d_e, 0 < d_p < d_l, arm_length > r_e,
/// lug_height > r_l, thicknesses and gap > 0, the materials valid and the sizes positive.
void validate(const RevoluteJointOptions& options);

/// A meshed joint: tet10 mesh, the part of every element, node sets, the centre.
struct JointMesh {
  SolidMesh mesh;
  std::vector<std::int32_t> element_part;  ///< index into part_names / part_materials
  std::vector<std::string> part_names;     ///< "stud", "housing" / "pin", "eye", "lug_neg_y", "lug_pos_y"
  std::vector<fem::IsotropicMaterial> part_materials;
  std::vector<double> part_volumes_m3;        ///< OCC volume of each part's geometry
  std::vector<std::int32_t> mounting_nodes;   ///< held
  std::vector<std::int32_t> loaded_nodes;     ///< rigidly coupled to the reference node
  std::vector<std::int32_t> interface_nodes;  ///< on the shared (bonded) interface
  fem::Vec3 centre = fem::Vec3::Zero();       ///< joint centre: the reference point
  /// Directions the mechanism loads the joint, unit vectors, with names: S joint
  /// {radial (x), axial (z)}; R joint {radial along the link (z), radial across the
  /// clevis (x), axial along the pin (y)}.
  std::vector<fem::Vec3> directions;
  std::vector<JointDirection> direction_ids;  ///< which direction each is (names: mesh::name)
  int straightened_elements = 0;
};

/// Meshes the joints (each opens its own GmshSession). Throws GmshError.
JointMesh mesh_spherical_joint(const SphericalJointOptions& options);
JointMesh mesh_revolute_joint(const RevoluteJointOptions& options);

/// The joint as a static model with a bonded interface (the parts share the interface
/// nodes: a conforming mesh): mounting nodes held in ux uy uz, loaded face rigidly
/// (RBE2-like) coupled to a 6-DOF reference node at the joint centre.
struct JointModel {
  fem::Model model;
  fem::NodeId reference = -1;
  std::vector<fem::NodeId> mesh_nodes;  ///< model node of each mesh node
};
JointModel make_bonded_joint_model(const JointMesh& joint);

/// The joint's tet10 solids, bonded (the parts share the interface nodes), added to `model`:
/// returns the model node of each mesh node (3-DOF nodes, added in mesh order).
std::vector<fem::NodeId> add_bonded_joint_solids(fem::Model& model, const JointMesh& joint);

}  // namespace pkm::mesh
