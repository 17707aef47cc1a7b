#pragma once
// Solid meshes of a circular tube (the 10/7 mm x 280 mm link of the leg) with Gmsh's
// OpenCASCADE kernel, returned as plain node/element lists in pkmfem's node order and
// added to a fem::Model on request. The tube axis is global x, from x = 0 (root face) to
// x = length (tip face), centred on the x axis.
//   tet10: OCC cylinder minus cylinder, Delaunay tetrahedra of target size
//          element_size_m, second order with mid-edge nodes on the true geometry.
//   hex20: the annulus split into four quarter sectors, transfinite (structured) with
//          radial x circumferential divisions, extruded with axial layers, recombined,
//          serendipity second order (Mesh.SecondOrderIncomplete).
// Curving a thin wall occasionally inverts a tet10; such elements are made straight-edged
// (their count is reported). Gmsh's node orders are converted by matching its reference-element node coordinates
// (gmsh::model::mesh::getElementProperties) to pkm::fem's (solid_shapes.hpp).
#include <array>
#include <cstdint>
#include <vector>

#include "fem/model.hpp"

namespace pkm::mesh {

struct TubeMeshOptions {
  double outer_diameter_m = 0.010;
  double inner_diameter_m = 0.007;
  double length_m = 0.280;
  fem::SolidType element = fem::SolidType::Tet10;
  double element_size_m = 1.0e-3;      ///< tets: target edge length
  int radial_divisions = 2;            ///< hexes: elements through the wall
  int circumferential_divisions = 16;  ///< hexes: around the circumference (multiple of 4)
  int axial_divisions = 140;           ///< hexes: along the length
  bool curved = true;                  ///< quadratic: mid-edge nodes on the circles (else straight)
  bool verbose = false;
};
/// Throws GmshError (as an input error) unless 0 <= d_i < d_o, L > 0, sizes > 0, and the
/// circumferential divisions are a positive multiple of 4.
void validate(const TubeMeshOptions& options);

struct SolidMesh {
  fem::SolidType type = fem::SolidType::Tet10;
  std::vector<fem::Vec3> nodes;                        ///< positions [m]
  std::vector<std::array<std::int32_t, 20>> elements;  ///< first num_nodes(type) used, pkm order
};

struct TubeMesh {
  SolidMesh mesh;
  TubeMeshOptions options;
  std::vector<std::int32_t> root_nodes;  ///< nodes on x = 0
  std::vector<std::int32_t> tip_nodes;   ///< nodes on x = length
  /// tet10 elements whose curved mid-edge nodes gave det J <= 0.05 det J_straight at a
  /// quadrature point or node, and were therefore made straight-edged.
  int straightened_elements = 0;
};

/// Makes straight-edged every tet10 of `mesh` whose curved mid-edge nodes give
/// det J <= 0.05 det J_straight at a quadrature point or node (repeating while that spoils a
/// neighbour); returns how many were straightened. Other element types are left alone.
int straighten_invalid_tet10_elements(SolidMesh& mesh);

/// Meshes the tube. Opens its own GmshSession (so none may be active). Throws GmshError: an
/// input error, naming the tube and its sizes, when Gmsh cannot mesh it as asked.
TubeMesh mesh_tube(const TubeMeshOptions& options);

/// Permutation p with pkm_node[i] = gmsh_node[p[i]] for a Gmsh element type (4 tet4,
/// 11 tet10, 5 hex8, 17 hex20), derived from the reference coordinates. Needs an active
/// GmshSession.
std::vector<int> gmsh_to_pkm_order(int gmsh_element_type);

/// Adds the mesh's nodes (3 DOFs) and elements to a model; returns the model node id of
/// each mesh node (they are consecutive).
std::vector<fem::NodeId> add_to_model(const SolidMesh& mesh, fem::Model& model, std::int32_t material);

/// The meshed tube as a cantilever: root face nodes clamped (ux = uy = uz = 0), the tip
/// face tied to a 6-DOF reference node at (L, 0, 0) by a distributing (RBE3-like, default)
/// or rigid (RBE2-like) coupling. Loads at the reference node; its displacement is the
/// least-squares rigid motion of the tip face (RBE3) or the rigid face motion (RBE2).
struct TubeCantilever {
  fem::Model model;
  fem::NodeId reference = -1;
  std::vector<fem::NodeId> mesh_nodes;  ///< model id of each mesh node
};
enum class TipCoupling { Distributing, Rigid };
TubeCantilever make_tube_cantilever(const TubeMesh& tube, const fem::IsotropicMaterial& material,
                                    TipCoupling coupling = TipCoupling::Distributing);

}  // namespace pkm::mesh
