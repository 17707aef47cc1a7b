#include "mesh/leg_solid_model.hpp"

#include <fmt/format.h>
#include <cmath>
#include <map>

#include "fem/error.hpp"
#include "mesh/link_body.hpp"

namespace pkm::mesh {

void validate(const LegSolidOptions& o) {
  if (o.element != fem::SolidType::Tet10 && o.element != fem::SolidType::Hex20) {
    throw fem::InputError(
        fmt::format("leg solid model: element must be tet10 or hex20, got {}", fem::solid_type_name(o.element)));
  }
  if (!(o.element_size_m > 0.0) || !(o.axial_element_length_m > 0.0)) {
    throw fem::InputError(fmt::format("leg solid model: element sizes must be positive, got {} m and {} m",
                                      o.element_size_m, o.axial_element_length_m));
  }
  if (o.radial_divisions < 1 || o.circumferential_divisions < 4 || o.circumferential_divisions % 4 != 0) {
    throw fem::InputError(
        fmt::format("leg solid model: radial divisions >= 1 and circumferential divisions a "
                    "positive multiple of 4 required, got {} and {}",
                    o.radial_divisions, o.circumferential_divisions));
  }
  if (!o.reference_point_m.allFinite()) throw fem::InputError("leg solid model: reference point is not finite");
}

namespace {

void couple_face(fem::Model& m, FaceCoupling kind, fem::NodeId reference, const std::vector<fem::NodeId>& nodes) {
  if (kind == FaceCoupling::rigid) {
    m.add_rigid_coupling(reference, nodes);
  } else {
    m.add_distributing_coupling(reference, nodes);
  }
}

}  // namespace

LegFeModel build_leg_solid_model(const geometry::LegState& st, const LegFeProperties& props,
                                 const LegSolidOptions& options) {
  validate(props);
  validate(options);
  // Links 1 and 2 have the same length: mesh each distinct length once.
  std::map<long long, TubeMesh> meshes;
  auto key = [](double l) { return std::llround(l * 1e9); };
  for (const auto& f : st.limbs) {
    if (!meshes.contains(key(f.link_length_m)))
      meshes.emplace(key(f.link_length_m), mesh_tube(tube_options(link_body(f.link_length_m, props, options))));
  }

  LegFeModel leg;
  fem::Model& m = leg.model;
  const std::int32_t material = m.add_solid_material({props.youngs_modulus_pa, props.poisson_ratio});
  leg.reference_node = m.add_node(options.reference_point_m);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = st.limbs[i];
    const TubeMesh& tube = meshes.at(key(f.link_length_m));
    // Tube frame: local x along the link from B, local y along the R axis.
    fem::Mat3 r;
    r.col(0) = f.link_axis;
    r.col(1) = f.r_joint_axis;
    r.col(2) = f.link_axis.cross(f.r_joint_axis);
    SolidMesh placed = tube.mesh;
    for (auto& p : placed.nodes) p = f.r_joint_centre + r * p;
    const std::vector<fem::NodeId> ids = add_to_model(placed, m, material);
    const fem::NodeId link_first = m.add_node(f.r_joint_centre);
    const fem::NodeId link_last = m.add_node(f.s_joint_centre);
    std::vector<fem::NodeId> root, tip;
    for (auto n : tube.root_nodes) root.push_back(ids[static_cast<std::size_t>(n)]);
    for (auto n : tube.tip_nodes) tip.push_back(ids[static_cast<std::size_t>(n)]);
    couple_face(m, options.coupling, link_first, root);
    couple_face(m, options.coupling, link_last, tip);
    const int link_part =
        add_limb_around_link(leg, f, static_cast<int>(i), props, options.joint_springs, link_first, link_last);
    leg.limbs[i].link_nodes = {link_first, link_last};
    leg.solid_part.resize(m.solids().size(), link_part);
  }
  leg.part_names.emplace_back("platform");
  leg.rigid_part = static_cast<int>(leg.part_names.size()) - 1;
  return leg;
}

}  // namespace pkm::mesh
