#pragma once
// A link body of the solid leg, on its own: the 10/7 mm tube meshed with Gmsh (tube_mesher),
// its end faces tied by the rigid (RBE2-like) or distributing (RBE3-like) coupling to two
// 6-DOF nodes, root at (0, 0, 0) (the R joint, B side) and tip at (L, 0, 0) (the S joint).
// Body frame: x along the link from B to S, y along the R joint's axis (leg_solid_model.hpp
// places it by the rotation [k_i, s2_i, k_i x s2_i]). The per-pose solid leg and the
// superelement leg both build their links here, so they share the same meshes.
#include <memory>
#include <string>

#include "fem/model.hpp"
#include "fem/superelement.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/leg_solid_model.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {

/// Everything a link body's mesh and stiffness depend on, SI units.
struct LinkBody {
  double length_m = 0.280;
  double outer_diameter_m = 0.010;
  double inner_diameter_m = 0.007;
  fem::IsotropicMaterial material{2.03e11, 0.3};
  fem::SolidType element = fem::SolidType::Tet10;
  double element_size_m = 1.5e-3;
  int radial_divisions = 2;
  int circumferential_divisions = 16;
  int axial_divisions = 140;
  FaceCoupling coupling = FaceCoupling::rigid;
};

/// The body of a link of `length_m` in the leg built from `properties` and `options`.
[[nodiscard]] LinkBody link_body(double length_m, const LegFeProperties& properties, const LegSolidOptions& options);

/// The tube mesher's options for the body.
[[nodiscard]] TubeMeshOptions tube_options(const LinkBody& body);

/// The canonical text of every input of the body, the Gmsh version and the superelement
/// format: what keys the on-disk cache and must match when a cached body is reused.
[[nodiscard]] std::string identity(const LinkBody& body);
/// "link 280 mm, tet10 1.5 mm, rigid faces" for messages.
[[nodiscard]] std::string describe(const LinkBody& body);

struct LinkBodyModel {
  TubeMesh tube;
  fem::Model model;
  std::vector<fem::NodeId> mesh_nodes;  ///< model id of each tube mesh node
  fem::NodeId root = -1, tip = -1;      ///< the 6-DOF end nodes
};

/// Meshes the body with Gmsh and builds its free model (no supports). Throws GmshError or
/// fem::InputError.
[[nodiscard]] LinkBodyModel build_link_body_model(const LinkBody& body);

/// The body's model condensed onto {root, tip}: a free 12-DOF superelement.
[[nodiscard]] fem::Superelement condense_link_body(const LinkBody& body, fem::SuperelementReport* report = nullptr);

}  // namespace pkm::mesh
