#pragma once
// Test geometry for the contact solver against Hertz: a quarter (x >= 0, y >= 0)
// of the lower hemisphere of a sphere of radius R centred at (0, 0, R), resting at the
// origin on a quarter cylinder block of radius R_b, z in [-H, 0]. The two bodies are
// meshed independently with tet10 (no shared nodes), refined to contact_element_size_m
// within refine_radius_m of the origin, graded to element_size_m over grading_distance_m.
// Gmsh in mesh/ only.
#include <cstdint>
#include <vector>

#include "fem/contact/contact.hpp"
#include "fem/model.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh::testing {

struct SphereOnBlockOptions {
  double sphere_radius_m = 10.0e-3;
  double block_radius_m = 10.0e-3;
  double block_height_m = 10.0e-3;
  double element_size_m = 2.0e-3;
  double contact_element_size_m = 0.1e-3;
  double refine_radius_m = 1.4e-3;
  double grading_distance_m = 2.0e-3;
  fem::IsotropicMaterial material{210.0e9, 0.3};
  bool verbose = false;
};
/// Throws GmshError unless all lengths > 0, contact size <= element size, refine radius <
/// min(R, R_b, H), and the material is valid.
void validate(const SphereOnBlockOptions& options);

/// The meshed pair as a model: block bottom held, symmetry planes x = 0 (ux) and y = 0 (uy)
/// on rollers, the sphere's flat top face (z = R) rigidly coupled to a reference node at
/// (0, 0, R) that moves along z only. Slave surface: the sphere's curved faces within
/// 2 refine radii of the origin; master: the block's top faces in the same radius.
struct SphereOnBlockModel {
  fem::Model model;
  fem::NodeId reference = -1;
  std::vector<fem::SurfaceFace> slave_faces;   ///< sphere
  std::vector<fem::SurfaceFace> master_faces;  ///< block top
  std::int64_t num_nodes = 0;
  int straightened_elements = 0;
};
SphereOnBlockModel make_sphere_on_block(const SphereOnBlockOptions& options);

// Plane strain: a pin of radius R1 in a conforming bore of radius R2 > R1 through a square
// plate (side 2W), half model x >= 0, as a slab of thickness t along z (one layer of tets
// from a structured extrusion of the 2D mesh; uz = 0 on every node makes it plane strain).
// Bore centre at the origin, pin centre at (0, -(R2 - R1)): the two touch along the line
// x = 0, y = -R2. Meshed independently (no shared nodes), refined to contact_element_size_m
// within refine_radius_m of the contact line. Hertz (Johnson, ch. 4, line contact):
// 1/R* = 1/R1 - 1/R2, b = sqrt(4 P' R* / (pi E*)), p0 = 2 P' / (pi b), P' the load per length.
struct PinInBoreOptions {
  double pin_radius_m = 5.0e-3;
  double bore_radius_m = 5.5e-3;
  double plate_half_width_m = 20.0e-3;
  double thickness_m = 0.05e-3;
  double element_size_m = 1.0e-3;
  double contact_element_size_m = 0.02e-3;
  double refine_radius_m = 0.8e-3;
  double grading_distance_m = 2.0e-3;
  fem::IsotropicMaterial material{210.0e9, 0.3};
  bool verbose = false;
};
/// Throws GmshError naming the values unless 0 < R1 < R2 < W, the sizes are positive,
/// contact size <= element size, refine radius < R2 - R1 + R1 (inside the pin) and the
/// material is valid.
void validate(const PinInBoreOptions& options);

/// The model: plate's bottom edge y = -W held in uy, x = 0 nodes held in ux, every node in
/// uz; the pin's upper half surface (y > pin centre) tied by a distributing (RBE3) coupling
/// to a reference node at the pin centre, where the load goes. Slave: the pin's lower
/// surface within 2 refine radii of the contact line; master: the bore's surface there.
struct PinInBoreModel {
  fem::Model model;
  fem::NodeId reference = -1;
  std::vector<fem::SurfaceFace> slave_faces;   ///< pin
  std::vector<fem::SurfaceFace> master_faces;  ///< bore
  std::vector<fem::NodeId> pin_pole_nodes;     ///< pin nodes on the contact line x = 0, y = -R2
  std::vector<fem::NodeId> bore_pole_nodes;    ///< bore nodes there
  int straightened_elements = 0;
};
PinInBoreModel make_pin_in_bore(const PinInBoreOptions& options);

}  // namespace pkm::mesh::testing
