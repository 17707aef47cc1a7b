#pragma once
// Test geometry for the contact solver against Hertz (issue 6): a quarter (x >= 0, y >= 0)
// of the lower hemisphere of a sphere of radius R centred at (0, 0, R), resting at the
// origin on a quarter cylinder block of radius R_b, z in [-H, 0]. The two bodies are
// meshed independently with tet10 (no shared nodes), refined to contact_element_size_m
// within refine_radius_m of the origin, graded to element_size_m over grading_distance_m.
// Gmsh in mesh/ only.
#include <cstdint>
#include <vector>

#include "fem/contact.hpp"
#include "fem/model.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {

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

}  // namespace pkm::mesh
