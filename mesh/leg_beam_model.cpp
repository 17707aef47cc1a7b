#include "mesh/leg_beam_model.hpp"

#include <gmsh.h>

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "fem/error.hpp"
#include "fem/spring6.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/joint_superelement.hpp"

namespace pkm::mesh {

void validate(const LegFeProperties& p) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw fem::InputError(fmt::format("leg FE properties: {} must be positive and finite, got {}", name, v));
    }
  };
  positive(p.youngs_modulus_pa, "youngs_modulus_pa");
  positive(p.tube_outer_diameter_m, "tube_outer_diameter_m");
  positive(p.s_joint_stiffness_n_per_m, "s_joint_stiffness_n_per_m");
  positive(p.r_joint_stiffness_n_per_m, "r_joint_stiffness_n_per_m");
  positive(p.drive_stiffness_n_per_m, "drive_stiffness_n_per_m");
  if (!(p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5)) {
    throw fem::InputError(
        fmt::format("leg FE properties: poisson_ratio must lie in (-1, 0.5), got {}", p.poisson_ratio));
  }
  if (!(p.tube_inner_diameter_m >= 0.0 && p.tube_inner_diameter_m < p.tube_outer_diameter_m)) {
    throw fem::InputError(fmt::format("leg FE properties: tube inner diameter {} m must lie in [0, outer = {} m)",
                                      p.tube_inner_diameter_m, p.tube_outer_diameter_m));
  }
}

void validate_joint_matrices(const LegFeProperties& p) {
  for (const auto& [type, k, rigid] : {std::tuple{JointType::spherical, &p.s_joint_matrix, p.s_joint_rigid},
                                       std::tuple{JointType::revolute, &p.r_joint_matrix, p.r_joint_rigid}}) {
    const fem::DofMask freedoms = joint_freedoms(type);
    for (int i = 0; i < 6; ++i) {
      const bool is_free = ((freedoms >> i) & 1U) != 0, is_rigid = ((rigid >> i) & 1U) != 0;
      const bool zero = k->row(i).isZero(0.0) && k->col(i).isZero(0.0);
      if ((is_free && is_rigid) || (is_free || is_rigid) != zero || (!zero && !((*k)(i, i) > 0.0))) {
        throw fem::InputError(fmt::format(
            "leg FE properties: the {} matrix must be zero exactly at the joint's freedoms and rigid directions "
            "(a freedom cannot be rigid) and have a positive diagonal elsewhere; DOF {} ({}{}) has diagonal {}",
            to_string(type), i, is_free ? "a freedom" : "constrained", is_rigid ? ", rigid" : "", (*k)(i, i)));
      }
    }
    fem::validate_spring(*k, fem::Mat3::Identity());
  }
}

void validate(const LegBeamOptions& o) {
  if (o.elements_per_link < 1 || o.elements_per_link > 10000) {
    throw fem::InputError(
        fmt::format("leg beam model: elements_per_link must lie in [1, 10000], got {}", o.elements_per_link));
  }
  if (!o.reference_point_m.allFinite()) throw fem::InputError("leg beam model: reference point is not finite");
}

namespace {

// Orthonormal frame (columns) with first axis x and second axis the part of `y` normal to x.
fem::Mat3 frame_from(const fem::Vec3& x, const fem::Vec3& y) {
  fem::Mat3 f;
  const fem::Vec3 ex = x.normalized();
  const fem::Vec3 ey = (y - y.dot(ex) * ex).normalized();
  f.col(0) = ex;
  f.col(1) = ey;
  f.col(2) = ex.cross(ey);
  return f;
}

constexpr fem::DofMask bit(int i) {
  return static_cast<fem::DofMask>(1U << i);
}

core::Matrix6 translational_spring(double kx, double ky, double kz) {
  core::Matrix6 k = core::Matrix6::Zero();
  k(0, 0) = kx;
  k(1, 1) = ky;
  k(2, 2) = kz;
  return k;
}

struct GmshLink {
  std::vector<fem::Vec3> nodes;  // ordered from B to S
};

// Meshes the three links as transfinite Gmsh curves with named physical groups.
std::array<GmshLink, 3> mesh_links(const geometry::LegState& st, const fem::Vec3& reference, int elements) {
  std::array<GmshLink, 3> out;
  gmsh_call("building the leg's line model", [&] {
    gmsh::model::add("pkmfem_leg_beam");
    std::array<int, 3> lines{};
    std::vector<int> platform_points;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& f = st.limbs[i];
      const int pb = gmsh::model::geo::addPoint(f.r_joint_centre.x(), f.r_joint_centre.y(), f.r_joint_centre.z());
      const int ps = gmsh::model::geo::addPoint(f.s_joint_centre.x(), f.s_joint_centre.y(), f.s_joint_centre.z());
      lines[i] = gmsh::model::geo::addLine(pb, ps);
      gmsh::model::geo::mesh::setTransfiniteCurve(lines[i], elements + 1);
      platform_points.push_back(ps);
      gmsh::model::geo::synchronize();
      const int limb = static_cast<int>(i) + 1;
      gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {lines[i]}), fmt::format("limb{}_link", limb));
      gmsh::model::setPhysicalName(0, gmsh::model::addPhysicalGroup(0, {pb}), fmt::format("limb{}_r_joint", limb));
      gmsh::model::setPhysicalName(0, gmsh::model::addPhysicalGroup(0, {ps}), fmt::format("limb{}_s_joint", limb));
    }
    platform_points.push_back(gmsh::model::geo::addPoint(reference.x(), reference.y(), reference.z()));
    gmsh::model::geo::synchronize();
    gmsh::model::setPhysicalName(0, gmsh::model::addPhysicalGroup(0, platform_points), "platform");
    gmsh::model::mesh::generate(1);
    for (std::size_t i = 0; i < 3; ++i) {
      std::vector<std::size_t> tags;
      std::vector<double> coord, param;
      gmsh::model::mesh::getNodes(tags, coord, param, 1, lines[i], true, true);
      // Order along the curve: Gmsh's parametric coordinate is only given for interior
      // nodes, so order by the distance from B.
      const fem::Vec3 b = st.limbs[i].r_joint_centre;
      std::vector<fem::Vec3> pts;
      for (std::size_t n = 0; n < tags.size(); ++n) pts.emplace_back(coord[3 * n], coord[3 * n + 1], coord[3 * n + 2]);
      std::sort(pts.begin(), pts.end(),
                [&b](const fem::Vec3& p, const fem::Vec3& q) { return (p - b).squaredNorm() < (q - b).squaredNorm(); });
      if (pts.size() != static_cast<std::size_t>(elements) + 1) {
        throw GmshError(fmt::format("Gmsh meshed link {} with {} nodes, expected {}", i + 1, pts.size(), elements + 1));
      }
      out[i].nodes = std::move(pts);
    }
    gmsh::model::remove();
  });
  return out;
}

}  // namespace

int add_limb_around_link(LegFeModel& leg, const geometry::LimbFrame& f, int limb, const LegFeProperties& props,
                         JointRepresentation joint_springs, fem::NodeId link_first, fem::NodeId link_last) {
  fem::Model& m = leg.model;
  const bool along_link = joint_springs == JointRepresentation::along_link;
  if (uses_joint_matrices(joint_springs) && limb == 0) validate_joint_matrices(props);
  leg.joints = joint_springs;
  const double ksp = props.s_joint_stiffness_n_per_m, krp = props.r_joint_stiffness_n_per_m;
  auto part = [&leg](const std::string& name) {
    leg.part_names.push_back(name);
    return static_cast<int>(leg.part_names.size()) - 1;
  };
  // A joint as its matrix (uses_joint_matrices) between `a` and the link's node `b`, in the joint frame
  // at the pose, with the directions it holds rigidly coupled.
  auto joint_matrix = [&](JointType type, fem::NodeId a, fem::NodeId b, const core::Matrix6& k, fem::DofMask rigid) {
    const fem::Mat3 frame = joint_frame_in_leg(type, f.link_axis, f.r_joint_axis);
    if (rigid != 0) m.add_joint(a, b, frame, rigid);
    m.add_spring(a, b, k, frame);
  };
  const int drive_part = part(fmt::format("limb{}_drive", limb + 1));
  const int r_part = part(fmt::format("limb{}_r_joint", limb + 1));
  const int link_part = part(fmt::format("limb{}_link", limb + 1));
  const int s_part = part(fmt::format("limb{}_s_joint", limb + 1));
  auto& L = leg.limbs[static_cast<std::size_t>(limb)];
  L.link_first = link_first;
  L.link_last = link_last;

  // Actuator: ground, slider on a prismatic joint, drive spring along s1.
  L.ground = m.add_node(f.r_joint_centre);
  m.add_support(L.ground, fem::kAllDofs);
  L.slider = m.add_node(f.r_joint_centre);
  const fem::Mat3 actuator_frame = frame_from(f.actuator_axis, f.r_joint_axis);
  m.add_joint(L.ground, L.slider, actuator_frame, fem::JointKind::Prismatic);
  m.add_spring(L.slider, fem::SpringElement::kGround, translational_spring(props.drive_stiffness_n_per_m, 0, 0),
               actuator_frame);
  leg.spring_part.push_back(drive_part);

  // R joint at B: frame (s2, k, s2 x k); rotation about s2 free.
  if (uses_joint_matrices(joint_springs)) {
    joint_matrix(JointType::revolute, L.slider, link_first, props.r_joint_matrix, props.r_joint_rigid);
  } else {
    const fem::Mat3 r_frame = frame_from(f.r_joint_axis, f.link_axis);
    const fem::DofMask r_rot = bit(4) | bit(5);
    m.add_joint(L.slider, link_first, r_frame, along_link ? fem::DofMask(bit(0) | bit(2) | r_rot) : r_rot);
    m.add_spring(L.slider, link_first,
                 along_link ? translational_spring(0, krp, 0) : translational_spring(krp, krp, krp), r_frame);
  }
  leg.spring_part.push_back(r_part);

  // Platform node at S, a rigid link of the reference node; S joint to the link end.
  L.platform = m.add_node(f.s_joint_centre);
  m.add_rigid_link(leg.reference_node, L.platform);
  leg.rigid_segments.push_back({leg.reference_node, L.platform});
  if (uses_joint_matrices(joint_springs)) {
    joint_matrix(JointType::spherical, L.platform, link_last, props.s_joint_matrix, props.s_joint_rigid);
  } else {
    const fem::Mat3 s_frame = frame_from(f.link_axis, f.r_joint_axis);
    if (along_link) m.add_joint(L.platform, link_last, s_frame, fem::DofMask(bit(1) | bit(2)));
    m.add_spring(L.platform, link_last,
                 along_link ? translational_spring(ksp, 0, 0) : translational_spring(ksp, ksp, ksp), s_frame);
  }
  leg.spring_part.push_back(s_part);
  return link_part;
}

LegFeModel build_leg_beam_model(const geometry::LegState& st, const LegFeProperties& props,
                                const LegBeamOptions& options) {
  validate(props);
  validate(options);
  std::array<GmshLink, 3> links;
  {
    GmshSession session(false);
    links = mesh_links(st, options.reference_point_m, options.elements_per_link);
  }
  LinkNodes nodes;
  for (std::size_t i = 0; i < 3; ++i) nodes[i] = std::move(links[i].nodes);
  return assemble_leg_beam_model(st, props, options, nodes);
}

LegFeModel assemble_leg_beam_model(const geometry::LegState& st, const LegFeProperties& props,
                                   const LegBeamOptions& options, const LinkNodes& link_nodes) {
  LegFeModel leg;
  fem::Model& m = leg.model;
  const fem::IsotropicMaterial material{props.youngs_modulus_pa, props.poisson_ratio};
  const fem::BeamSection section =
      fem::BeamSection::circular_tube(props.tube_outer_diameter_m, props.tube_inner_diameter_m, props.poisson_ratio);
  leg.reference_node = m.add_node(options.reference_point_m);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = st.limbs[i];
    // The link nodes, beams between consecutive ones.
    std::vector<fem::NodeId> nodes;
    for (const auto& p : link_nodes[i]) nodes.push_back(m.add_node(p));
    const int link_part =
        add_limb_around_link(leg, f, static_cast<int>(i), props, options.joint_springs, nodes.front(), nodes.back());
    leg.limbs[i].link_nodes = nodes;
    for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
      m.add_beam(nodes[e], nodes[e + 1], section, material, f.r_joint_axis, options.theory);
      leg.beam_part.push_back(link_part);
    }
  }
  leg.part_names.emplace_back("platform");
  leg.rigid_part = static_cast<int>(leg.part_names.size()) - 1;
  return leg;
}

}  // namespace pkm::mesh
