#include "mesh/link_body.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <cmath>

#include "fem/superelement_file.hpp"

namespace pkm::mesh {
namespace {

/// Raised whenever pkmfem's tube mesher, solid elements or face couplings change what a link
/// body's superelement is, so that the cache never reuses a body built by another pkmfem.
constexpr int kLinkBodyRevision = 2;

}  // namespace

LinkBody link_body(double length_m, const LegFeProperties& p, const LegSolidOptions& o) {
  LinkBody b;
  b.length_m = length_m;
  b.outer_diameter_m = p.tube_outer_diameter_m;
  b.inner_diameter_m = p.tube_inner_diameter_m;
  b.material = {p.youngs_modulus_pa, p.poisson_ratio};
  b.element = o.element;
  b.element_size_m = o.element_size_m;
  b.radial_divisions = o.radial_divisions;
  b.circumferential_divisions = o.circumferential_divisions;
  b.axial_divisions = std::max(1, static_cast<int>(std::lround(length_m / o.axial_element_length_m)));
  b.coupling = o.coupling;
  return b;
}

std::string identity(const LinkBody& b) {
  // Only what changes the mesh or the matrix: the hex20 divisions do not touch a tet10 mesh
  // and the tet10 size not a hex20 one.
  const bool tet = b.element == fem::SolidType::Tet10 || b.element == fem::SolidType::Tet4;
  return fmt::format(
      "pkmfem link body revision {}; superelement format {}; Gmsh {}; length_m {:.17g}; outer_diameter_m {:.17g}; "
      "inner_diameter_m {:.17g}; youngs_modulus_pa {:.17g}; poisson_ratio {:.17g}; element {}; {}; coupling {}",
      kLinkBodyRevision, fem::kSuperelementFormatVersion, GMSH_API_VERSION, b.length_m, b.outer_diameter_m,
      b.inner_diameter_m, b.material.youngs_modulus_pa, b.material.poisson_ratio, fem::solid_type_name(b.element),
      tet ? fmt::format("element_size_m {:.17g}", b.element_size_m)
          : fmt::format("divisions radial {} circumferential {} axial {}", b.radial_divisions,
                        b.circumferential_divisions, b.axial_divisions),
      to_string(b.coupling));
}

std::string describe(const LinkBody& b) {
  const bool tet = b.element == fem::SolidType::Tet10 || b.element == fem::SolidType::Tet4;
  return fmt::format("link {:.6g} mm, {} {}, {} faces", b.length_m * 1e3, fem::solid_type_name(b.element),
                     tet ? fmt::format("{:.3g} mm", b.element_size_m * 1e3)
                         : fmt::format("{}x{}x{}", b.radial_divisions, b.circumferential_divisions, b.axial_divisions),
                     to_string(b.coupling));
}

TubeMeshOptions tube_options(const LinkBody& b) {
  TubeMeshOptions t;
  t.outer_diameter_m = b.outer_diameter_m;
  t.inner_diameter_m = b.inner_diameter_m;
  t.length_m = b.length_m;
  t.element = b.element;
  t.element_size_m = b.element_size_m;
  t.radial_divisions = b.radial_divisions;
  t.circumferential_divisions = b.circumferential_divisions;
  t.axial_divisions = b.axial_divisions;
  return t;
}

LinkBodyModel build_link_body_model(const LinkBody& b) {
  LinkBodyModel out;
  out.tube = mesh_tube(tube_options(b));
  const std::int32_t material = out.model.add_solid_material(b.material);
  out.mesh_nodes = add_to_model(out.tube.mesh, out.model, material);
  out.root = out.model.add_node(fem::Vec3::Zero());
  out.tip = out.model.add_node(fem::Vec3(b.length_m, 0, 0));
  for (const auto& [reference, face] :
       {std::pair{out.root, &out.tube.root_nodes}, std::pair{out.tip, &out.tube.tip_nodes}}) {
    std::vector<fem::NodeId> nodes;
    nodes.reserve(face->size());
    for (auto n : *face) nodes.push_back(out.mesh_nodes[static_cast<std::size_t>(n)]);
    if (b.coupling == FaceCoupling::rigid) {
      out.model.add_rigid_coupling(reference, nodes);
    } else {
      out.model.add_distributing_coupling(reference, nodes);
    }
  }
  return out;
}

fem::Superelement condense_link_body(const LinkBody& b, fem::SuperelementReport* report) {
  const LinkBodyModel m = build_link_body_model(b);
  const std::array<fem::NodeId, 2> boundary{m.root, m.tip};
  return fem::condense_to_superelement(m.model, boundary, describe(b), {}, report);
}

}  // namespace pkm::mesh
