#include "mesh/joint_superelement.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <Eigen/Cholesky>
#include <array>
#include <vector>

#include "core/units.hpp"
#include "fem/error.hpp"
#include "fem/superelement_file.hpp"

namespace pkm::mesh {
namespace {

/// Raised whenever pkmfem's joint solids, their mesher or the couplings change what a joint
/// superelement is, so that the cache never reuses a body built by another pkmfem.
constexpr int kJointBodyRevision = 1;

std::string material_text(const char* part, const fem::IsotropicMaterial& m) {
  return fmt::format("{}_youngs_modulus_pa {:.17g}; {}_poisson_ratio {:.17g}", part, m.youngs_modulus_pa, part,
                     m.poisson_ratio);
}

std::string mesh_text(const JointMeshOptions& m) {
  return fmt::format(
      "element_size_m {:.17g}; interface_element_size_m {:.17g}; interface_refinement_distance_m {:.17g}; "
      "uniform_splits {}",
      m.element_size_m, m.interface_element_size_m, m.interface_refinement_distance_m, m.uniform_splits);
}

const JointMeshOptions& mesh_of(const JointBody& b) {
  return b.type == JointType::spherical ? b.spherical.mesh : b.revolute.mesh;
}

}  // namespace

std::string identity(const JointBody& b) {
  std::string geometry;
  if (b.type == JointType::spherical) {
    const SphericalJointOptions& s = b.spherical;
    geometry = fmt::format(
        "spherical; ball_diameter_m {:.17g}; neck_diameter_m {:.17g}; stud_length_m {:.17g}; housing_diameter_m "
        "{:.17g}; housing_depth_m {:.17g}; housing_top_m {:.17g}; housing_tilt_rad {:.17g}; {}; {}",
        s.ball_diameter_m, s.neck_diameter_m, s.stud_length_m, s.housing_diameter_m, s.housing_depth_m, s.housing_top_m,
        s.housing_tilt_rad, material_text("stud", s.stud_material), material_text("housing", s.housing_material));
  } else {
    const RevoluteJointOptions& r = b.revolute;
    geometry = fmt::format(
        "revolute; pin_diameter_m {:.17g}; eye_outer_diameter_m {:.17g}; eye_thickness_m {:.17g}; arm_length_m "
        "{:.17g}; lug_outer_diameter_m {:.17g}; lug_thickness_m {:.17g}; lug_height_m {:.17g}; axial_gap_m {:.17g}; "
        "clevis_angle_rad {:.17g}; {}; {}; {}",
        r.pin_diameter_m, r.eye_outer_diameter_m, r.eye_thickness_m, r.arm_length_m, r.lug_outer_diameter_m,
        r.lug_thickness_m, r.lug_height_m, r.axial_gap_m, r.clevis_angle_rad, material_text("pin", r.pin_material),
        material_text("eye", r.eye_material), material_text("clevis", r.clevis_material));
  }
  return fmt::format("pkmfem joint body revision {}; superelement format {}; Gmsh {}; {}; {}; bonded; tet10",
                     kJointBodyRevision, fem::kSuperelementFormatVersion, GMSH_API_VERSION, geometry,
                     mesh_text(mesh_of(b)));
}

std::string describe(const JointBody& b) {
  const JointMeshOptions& m = mesh_of(b);
  std::string angle;
  if (b.type == JointType::revolute && b.revolute.clevis_angle_rad != 0.0)
    angle = fmt::format(", clevis at {:+.3g} deg", b.revolute.clevis_angle_rad * 180.0 / core::kPi);
  if (b.type == JointType::spherical && b.spherical.housing_tilt_rad != 0.0)
    angle = fmt::format(", housing tilted {:+.3g} deg", b.spherical.housing_tilt_rad * 180.0 / core::kPi);
  return fmt::format("{}, tet10 {:.3g} / {:.3g} mm, bonded{}", to_string(b.type), m.effective_element_size_m() * 1e3,
                     m.effective_interface_element_size_m() * 1e3, angle);
}

fem::Superelement condense_joint_mesh(const JointMesh& joint, const std::string& name,
                                      fem::SuperelementReport* report) {
  fem::Model model;
  const std::vector<fem::NodeId> nodes = add_bonded_joint_solids(model, joint);
  auto coupled = [&](const std::vector<std::int32_t>& face) {
    const fem::NodeId reference = model.add_node(joint.centre, 6);
    std::vector<fem::NodeId> face_nodes;
    face_nodes.reserve(face.size());
    for (std::int32_t n : face) face_nodes.push_back(nodes[static_cast<std::size_t>(n)]);
    model.add_rigid_coupling(reference, face_nodes);
    return reference;
  };
  std::array<fem::NodeId, 2> boundary{};
  boundary[kJointMountNode] = coupled(joint.mounting_nodes);
  boundary[kJointLinkNode] = coupled(joint.loaded_nodes);
  return fem::condense_to_superelement(model, boundary, name, {}, report);
}

fem::Superelement condense_joint_body(const JointBody& b, fem::SuperelementReport* report) {
  const JointMesh mesh =
      b.type == JointType::spherical ? mesh_spherical_joint(b.spherical) : mesh_revolute_joint(b.revolute);
  return condense_joint_mesh(mesh, describe(b), report);
}

fem::DofMask joint_freedoms(JointType type) noexcept {
  return type == JointType::spherical ? fem::kRotations : fem::DofMask(1U << 4);
}

core::Matrix6 joint_stiffness_matrix(const fem::Superelement& joint, JointType type) {
  if (joint.boundary_num_dofs.size() != 2 || joint.boundary_num_dofs[0] != 6 || joint.boundary_num_dofs[1] != 6) {
    throw fem::InputError(fmt::format("{}: a joint superelement has two 6-DOF boundary nodes", joint.name));
  }
  const core::Matrix6 k = joint.stiffness.block<6, 6>(6 * kJointLinkNode, 6 * kJointLinkNode);
  const fem::DofMask freedoms = joint_freedoms(type);
  std::vector<int> held, free;
  for (int i = 0; i < 6; ++i) ((freedoms >> i) & 1U ? free : held).push_back(i);
  const auto nh = static_cast<Eigen::Index>(held.size()), nf = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd khh(nh, nh), khf(nh, nf), kff(nf, nf);
  for (Eigen::Index a = 0; a < nh; ++a) {
    for (Eigen::Index b = 0; b < nh; ++b)
      khh(a, b) = k(held[static_cast<std::size_t>(a)], held[static_cast<std::size_t>(b)]);
    for (Eigen::Index b = 0; b < nf; ++b)
      khf(a, b) = k(held[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
  }
  for (Eigen::Index a = 0; a < nf; ++a)
    for (Eigen::Index b = 0; b < nf; ++b)
      kff(a, b) = k(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
  const Eigen::LLT<Eigen::MatrixXd> llt_free(kff);
  if (llt_free.info() != Eigen::Success) {
    throw fem::FemError(fmt::format("{}: the stiffness of the joint's freedoms is not positive definite", joint.name));
  }
  Eigen::MatrixXd released = khh - khf * llt_free.solve(khf.transpose());
  released = 0.5 * (released + released.transpose()).eval();
  if (Eigen::LLT<Eigen::MatrixXd>(released).info() != Eigen::Success) {
    throw fem::FemError(
        fmt::format("{}: the joint's stiffness in its constrained directions is not positive definite", joint.name));
  }
  core::Matrix6 out = core::Matrix6::Zero();
  for (Eigen::Index a = 0; a < nh; ++a)
    for (Eigen::Index b = 0; b < nh; ++b)
      out(held[static_cast<std::size_t>(a)], held[static_cast<std::size_t>(b)]) = released(a, b);
  return out;
}

core::Matrix6 joint_compliance(const core::Matrix6& k, JointType type) {
  // The freedoms' rows and columns replaced by those of the identity: the matrix is then block
  // diagonal, so its inverse holds the constrained block's inverse; they are zeroed again after.
  const fem::DofMask freedoms = joint_freedoms(type);
  core::Matrix6 filled = k;
  for (int i = 0; i < 6; ++i) {
    if (((freedoms >> i) & 1U) == 0) continue;
    filled.row(i).setZero();
    filled.col(i).setZero();
    filled(i, i) = 1.0;
  }
  const Eigen::LLT<core::Matrix6> llt(filled);
  if (llt.info() != Eigen::Success) {
    throw fem::FemError(
        fmt::format("the {} matrix is not positive definite in its constrained directions", to_string(type)));
  }
  core::Matrix6 c = llt.solve(core::Matrix6::Identity());
  for (int i = 0; i < 6; ++i) {
    if (((freedoms >> i) & 1U) == 0) continue;
    c.row(i).setZero();
    c.col(i).setZero();
  }
  return 0.5 * (c + c.transpose());
}

fem::Mat3 joint_frame_in_leg(JointType type, const fem::Vec3& link_axis, const fem::Vec3& r_axis) {
  const fem::Vec3 k = link_axis.normalized();
  const fem::Vec3 s2 = (r_axis - r_axis.dot(k) * k).normalized();
  fem::Mat3 f;
  if (type == JointType::revolute) {
    f.col(1) = s2;
    f.col(2) = k;
    f.col(0) = s2.cross(k);
  } else {
    f.col(0) = s2;
    f.col(2) = -k;
    f.col(1) = f.col(2).cross(s2);
  }
  return f;
}

}  // namespace pkm::mesh
