#include "sensitivity/joint_solid_derivatives.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.hpp"
#include "fem/error.hpp"
#include "fem/solid_energy.hpp"
#include "sensitivity/condensed_body.hpp"
#include "sensitivity/detail/per_body_cache.hpp"
#include "sensitivity/detail/spring_terms.hpp"

namespace pkm::sensitivity {

namespace {

using mesh::JointType;

[[noreturn]] void joint_sensitivity_bug(const std::string& what) {
  throw core::Error(core::ErrorKind::internal, "joint solid sensitivity: " + what);
}

// The dimensions, in the [joints] sections' order.
enum class Dimension {
  ball_diameter,
  neck_diameter,
  stud_length,
  housing_diameter,
  housing_depth,
  housing_top,
  pin_diameter,
  eye_outer_diameter,
  eye_thickness,
  arm_length,
  lug_outer_diameter,
  lug_thickness,
  lug_height,
  axial_gap,
};

struct DimensionInfo {
  Dimension dimension;
  const char* name;  // the case key's name without the section and the _mm
  const char* symbol;
  bool rim_field;  // one of the S rims' fields (has_velocity)
};

constexpr DimensionInfo kSphericalDimensions[] = {
    {Dimension::ball_diameter, "ball_diameter", "S d_ball", true},
    {Dimension::neck_diameter, "neck_diameter", "S d_neck", true},
    {Dimension::stud_length, "stud_length", "S l_stud", false},
    {Dimension::housing_diameter, "housing_diameter", "S D_hsg", false},
    {Dimension::housing_depth, "housing_depth", "S h_hsg", false},
    {Dimension::housing_top, "housing_top", "S top_hsg", true},
};
constexpr DimensionInfo kRevoluteDimensions[] = {
    {Dimension::pin_diameter, "pin_diameter", "R d_pin", false},
    {Dimension::eye_outer_diameter, "eye_outer_diameter", "R D_eye", false},
    {Dimension::eye_thickness, "eye_thickness", "R t_eye", false},
    {Dimension::arm_length, "arm_length", "R l_arm", false},
    {Dimension::lug_outer_diameter, "lug_outer_diameter", "R D_lug", false},
    {Dimension::lug_thickness, "lug_thickness", "R t_lug", false},
    {Dimension::lug_height, "lug_height", "R h_lug", false},
    {Dimension::axial_gap, "axial_gap", "R gap", false},
};

double dimension_value(const mesh::JointBody& b, Dimension d) {
  const auto& s = b.spherical;
  const auto& r = b.revolute;
  switch (d) {
    case Dimension::ball_diameter:
      return s.ball_diameter_m;
    case Dimension::neck_diameter:
      return s.neck_diameter_m;
    case Dimension::stud_length:
      return s.stud_length_m;
    case Dimension::housing_diameter:
      return s.housing_diameter_m;
    case Dimension::housing_depth:
      return s.housing_depth_m;
    case Dimension::housing_top:
      return s.housing_top_m;
    case Dimension::pin_diameter:
      return r.pin_diameter_m;
    case Dimension::eye_outer_diameter:
      return r.eye_outer_diameter_m;
    case Dimension::eye_thickness:
      return r.eye_thickness_m;
    case Dimension::arm_length:
      return r.arm_length_m;
    case Dimension::lug_outer_diameter:
      return r.lug_outer_diameter_m;
    case Dimension::lug_thickness:
      return r.lug_thickness_m;
    case Dimension::lug_height:
      return r.lug_height_m;
    case Dimension::axial_gap:
      return r.axial_gap_m;
  }
  return 0.0;
}

std::span<const DimensionInfo> joint_dimensions(JointType t) {
  if (t == JointType::spherical) return kSphericalDimensions;
  return kRevoluteDimensions;
}

// Whether the body's dimension has a design velocity (the header's maps): the S rims' need the
// housing along the stud and its top above the ball's centre (the socket wrapping past the
// equator, as the rims' fields blend from there).
bool has_velocity(const DimensionInfo& d, const mesh::JointBody& b) {
  return !d.rim_field || b.type != JointType::spherical ||
         (b.spherical.housing_tilt_rad == 0.0 && b.spherical.housing_top_m > 0.0);
}

const char* joint_section(JointType t) {
  return t == JointType::spherical ? "joints.spherical" : "joints.revolute";
}

// A part's material: its parts (bits of the part index, mesh::JointMesh::part_names) and the
// name its keys begin with.
struct PartMaterial {
  const char* name;
  const char* symbol;
  std::uint32_t parts;
  fem::IsotropicMaterial material;
};

std::vector<PartMaterial> part_materials(const mesh::JointBody& b) {
  if (b.type == JointType::spherical)
    return {{"stud", "stud", 1U, b.spherical.stud_material}, {"housing", "hsg", 2U, b.spherical.housing_material}};
  return {{"pin", "pin", 1U, b.revolute.pin_material},
          {"eye", "eye", 2U, b.revolute.eye_material},
          {"clevis", "clv", 4U | 8U, b.revolute.clevis_material}};
}

double sign_of(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// The y map of the revolute joint's thicknesses: V_y at y for the stations a = t_e/2,
// b = a + g, c = b + t_l (see the header).
double axial_velocity(Dimension d, const mesh::RevoluteJointOptions& o, double y) {
  const double a = 0.5 * o.eye_thickness_m, b = a + o.axial_gap_m, c = b + o.lug_thickness_m;
  const double ay = std::abs(y);
  switch (d) {
    case Dimension::eye_thickness:
      return ay <= a ? 0.5 * y / a : 0.5 * sign_of(y);
    case Dimension::axial_gap:
      return ay <= a ? 0.0 : (ay < b ? sign_of(y) * (ay - a) / (b - a) : sign_of(y));
    case Dimension::lug_thickness:
      return ay <= b ? 0.0 : (ay < c ? sign_of(y) * (ay - b) / (c - b) : sign_of(y));
    default:
      return 0.0;
  }
}

// The round-and-flat outer face of the eye (z_side = +1: the arm along +z) or of a lug in its own
// frame (z_side = -1: the post along -z): V for a change of its outer diameter 2 r_out.
fem::Vec3 outer_face_velocity(const fem::Vec3& x, double r_pin, double r_out, double z_side) {
  const double rho = std::hypot(x.x(), x.z());
  const double w = std::clamp((rho - r_pin) / (r_out - r_pin), 0.0, 1.0);
  if (x.z() * z_side <= 0.0) return 0.5 * w / r_out * fem::Vec3(x.x(), 0.0, x.z());  // the round side
  return 0.5 * w / r_out * fem::Vec3(x.x(), 0.0, 0.0);                               // the flat sides
}

fem::Vec3 revolute_velocity(Dimension d, const mesh::RevoluteJointOptions& o, const fem::Vec3& x, std::uint32_t parts) {
  const double rp = 0.5 * o.pin_diameter_m, re = 0.5 * o.eye_outer_diameter_m, rl = 0.5 * o.lug_outer_diameter_m;
  constexpr std::uint32_t eye = 2U, lugs = 4U | 8U;
  // The lugs' own frame: the clevis turned about y by its angle.
  const Eigen::Matrix3d q = Eigen::AngleAxisd(o.clevis_angle_rad, fem::Vec3::UnitY()).toRotationMatrix();
  const fem::Vec3 xl = q.transpose() * x;
  switch (d) {
    case Dimension::pin_diameter: {
      const double rho = std::hypot(x.x(), x.z()), rest = std::min(re, rl);
      if (rho == 0.0 || rho >= rest) return fem::Vec3::Zero();
      const fem::Vec3 e_rho(x.x() / rho, 0.0, x.z() / rho);
      return rho <= rp ? fem::Vec3(0.5 * rho / rp * e_rho) : fem::Vec3(0.5 * (rest - rho) / (rest - rp) * e_rho);
    }
    case Dimension::eye_thickness:
    case Dimension::axial_gap:
    case Dimension::lug_thickness:
      return {0.0, axial_velocity(d, o, x.y()), 0.0};
    case Dimension::arm_length:
      if ((parts & eye) == 0U || x.z() <= re) return fem::Vec3::Zero();
      return {0.0, 0.0, (x.z() - re) / (o.arm_length_m - re)};
    case Dimension::lug_height:
      if ((parts & lugs) == 0U || xl.z() >= -rl) return fem::Vec3::Zero();
      return q * fem::Vec3(0.0, 0.0, (xl.z() + rl) / (o.lug_height_m - rl));
    case Dimension::eye_outer_diameter:
      if ((parts & eye) == 0U) return fem::Vec3::Zero();
      return outer_face_velocity(x, rp, re, 1.0);
    case Dimension::lug_outer_diameter:
      if ((parts & lugs) == 0U) return fem::Vec3::Zero();
      return q * outer_face_velocity(xl, rp, rl, -1.0);
    default:
      joint_sensitivity_bug("no design velocity for this revolute joint dimension");
  }
}

// A velocity in the meridional plane of x about the z axis: v_rho e_rho + v_z e_z.
fem::Vec3 meridional(const fem::Vec3& x, double v_rho, double v_z) {
  const double rho = std::hypot(x.x(), x.y());
  if (rho == 0.0) return {0.0, 0.0, v_z};
  return {v_rho * x.x() / rho, v_rho * x.y() / rho, v_z};
}

double unit_ramp(double t) {
  return std::clamp(t, 0.0, 1.0);
}

// The untilted S joint's interface and rims, per unit radius (see the header's map; r_b the ball,
// r_n the neck, z_t the housing top, z_e = sqrt(r_b^2 - r_n^2) where the neck leaves the ball,
// rho_s(z) = sqrt(r_b^2 - z^2) the sphere's radius at height z).
//  - Ball radius. The housing, r >= r_b: g(r) [(rho/r)(1 + s z^2/rho^2), (z/r)(1 - s)], with
//    g = 1 at the socket falling to 0 at min(r_h, housing depth) and s = clamp(z/z_t): on the
//    socket V.e_r = g, on the top face V_z = 0. The ball, r <= r_b: (r/r_b) times the socket's
//    field at the point's radial projection (rho_s, z_s) below z_t, and above it
//    [(1 - s2) r_b/rho_s, s2 r_b/z_s], s2 = clamp((z_s - z_t)/(z_e - z_t)): still V.e_r = 1 on
//    the free sphere, horizontal at the top face's rim, axial where the neck leaves. The neck,
//    outside the sphere: V = (r_b / z_s(rho)) (L_s - z)/(L_s - z_s(rho)) e_z, z_s(rho) the
//    sphere's height under the point: the neck's face slides, its end stays.
//  - Neck radius. The ball above z_t: g(z) [rho/r_n, -rho^2/(r_n z)], g from 0 at z_t to 1 at
//    z_e (V.e_r = 0 on the sphere); the neck: [rho/r_n, -rho^2/(r_n z_e) (L_s - z)/(L_s - z_e)].
//  - Housing top. sigma(z) [e_z - (z/rho) c e_rho], sigma rising from 0 at z = 0 to 1 at z_t and
//    falling to 0 at z_e (in the ball), c = (rho/rho_s)^2 inside the sphere and
//    (r_h - rho)/(r_h - rho_s) outside it: V.e_r = 0 on the sphere, V_z = 1 on the top face,
//    V_rho = 0 on the housing's outer face.
fem::Vec3 spherical_rim_velocity(Dimension d, const mesh::SphericalJointOptions& o, const fem::Vec3& x,
                                 std::uint32_t parts) {
  const double rb = 0.5 * o.ball_diameter_m, rn = 0.5 * o.neck_diameter_m, rh = 0.5 * o.housing_diameter_m;
  const double zt = o.housing_top_m, ls = o.stud_length_m, ze = std::sqrt(rb * rb - rn * rn);
  const double rho = std::hypot(x.x(), x.y()), z = x.z(), r = x.norm();
  constexpr std::uint32_t stud = 1U;
  const bool in_stud = (parts & stud) != 0U;
  switch (d) {
    case Dimension::ball_diameter: {
      // The socket's field at (rho_s, z_s) on the sphere below the top face (rho_s > 0 where
      // s > 0), with the blend s.
      const auto socket = [&](double rho_s, double z_s, double s) {
        const double v_rho = rho_s / rb + (s > 0.0 ? s * z_s * z_s / (rb * rho_s) : 0.0);
        return std::pair{v_rho, z_s / rb * (1.0 - s)};
      };
      if (!in_stud) {  // the housing: the socket's field at the radial projection, s of the height
        const double r_out = std::min(rh, o.housing_depth_m);
        const double g = unit_ramp((r_out - r) / (r_out - rb));
        if (g == 0.0) return fem::Vec3::Zero();
        const auto [v_rho, v_z] = socket(rho * rb / r, z * rb / r, unit_ramp(z / zt));
        return 0.5 * g * meridional(x, v_rho, v_z);
      }
      if (r > rb && rho <= rn * (1.0 + 1e-12) && z > ze * (1.0 - 1e-12)) {  // the neck outside the ball
        const double zs = std::sqrt(std::max(rb * rb - rho * rho, 0.0));
        return {0.0, 0.0, 0.5 * rb / zs * (ls - z) / (ls - zs)};
      }
      if (r == 0.0) return fem::Vec3::Zero();
      const double rho_s = rho * rb / r, z_s = z * rb / r;
      if (z_s <= zt) {
        const auto [v_rho, v_z] = socket(rho_s, z_s, unit_ramp(z_s / zt));
        return 0.5 * r / rb * meridional(x, v_rho, v_z);
      }
      const double s2 = unit_ramp((z_s - zt) / (ze - zt));
      return 0.5 * r / rb * meridional(x, s2 < 1.0 ? (1.0 - s2) * rb / rho_s : 0.0, s2 * rb / z_s);
    }
    case Dimension::neck_diameter: {
      if (!in_stud || z <= zt) return fem::Vec3::Zero();
      if (z < ze) {
        const double g = (z - zt) / (ze - zt);
        return 0.5 * meridional(x, g * rho / rn, -rho * rho * g / (rn * z));
      }
      return 0.5 * meridional(x, rho / rn, -rho * rho / (rn * ze) * (ls - z) / (ls - ze));
    }
    case Dimension::housing_top: {
      const double sigma = z <= 0.0 ? 0.0 : (z <= zt ? z / zt : (z < ze ? (ze - z) / (ze - zt) : 0.0));
      if (sigma == 0.0) return fem::Vec3::Zero();
      const double rho_s = std::sqrt(std::max(rb * rb - z * z, 0.0));
      const double c = rho <= rho_s ? (rho / rho_s) * (rho / rho_s) : (rh - rho) / (rh - rho_s);
      const double v_rho = rho > 0.0 ? -(z / rho) * c : 0.0;
      return sigma * meridional(x, rho <= rho_s ? -z * rho / (rho_s * rho_s) : v_rho, 1.0);
    }
    default:
      joint_sensitivity_bug("no design velocity for this spherical joint dimension");
  }
}

fem::Vec3 spherical_velocity(Dimension d, const mesh::SphericalJointOptions& o, const fem::Vec3& x,
                             std::uint32_t parts) {
  if (d == Dimension::ball_diameter || d == Dimension::neck_diameter || d == Dimension::housing_top)
    return spherical_rim_velocity(d, o, x, parts);
  const double rb = 0.5 * o.ball_diameter_m, rn = 0.5 * o.neck_diameter_m, rh = 0.5 * o.housing_diameter_m;
  constexpr std::uint32_t stud = 1U, housing = 2U;
  // The housing's own frame: turned about x by its tilt.
  const Eigen::Matrix3d q = Eigen::AngleAxisd(o.housing_tilt_rad, fem::Vec3::UnitX()).toRotationMatrix();
  const fem::Vec3 xh = q.transpose() * x;
  switch (d) {
    case Dimension::stud_length: {
      const double exit = std::sqrt(rb * rb - rn * rn);
      if ((parts & stud) == 0U || x.z() <= exit) return fem::Vec3::Zero();
      return {0.0, 0.0, (x.z() - exit) / (o.stud_length_m - exit)};
    }
    case Dimension::housing_diameter: {
      const double rho = std::hypot(xh.x(), xh.y());
      if ((parts & housing) == 0U || rho <= rb) return fem::Vec3::Zero();
      return q *
             fem::Vec3(0.5 * (rho - rb) / (rh - rb) * xh.x() / rho, 0.5 * (rho - rb) / (rh - rb) * xh.y() / rho, 0.0);
    }
    case Dimension::housing_depth:
      if ((parts & housing) == 0U || xh.z() >= -rb) return fem::Vec3::Zero();
      return q * fem::Vec3(0.0, 0.0, (xh.z() + rb) / (o.housing_depth_m - rb));
    default:
      joint_sensitivity_bug("no design velocity for this spherical joint dimension");
  }
}

// The dimension's case key, "joints.revolute.pin_diameter_mm".
std::string dimension_key(JointType t, const DimensionInfo& d) {
  return fmt::format("{}.{}_mm", joint_section(t), d.name);
}

const DimensionInfo* find_dimension(JointType t, std::string_view key) {
  for (const DimensionInfo& d : joint_dimensions(t)) {
    if (dimension_key(t, d) == key) return &d;
  }
  return nullptr;
}

// The static modes: the solid's fields for a unit motion of each constrained direction of the
// link node, the freedoms at their released values (-K_ff^-1 K_fh), the mount held.
Eigen::MatrixXd static_modes(const fem::Superelement& joint, JointType type) {
  const core::Matrix6 k = joint.stiffness.block<6, 6>(6 * mesh::kJointLinkNode, 6 * mesh::kJointLinkNode);
  const fem::DofMask freedoms = mesh::joint_freedoms(type);
  std::vector<int> held, free;
  for (int i = 0; i < 6; ++i) ((freedoms >> i) & 1U ? free : held).push_back(i);
  const auto nf = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd kff(nf, nf), kfh(nf, 6);
  for (Eigen::Index a = 0; a < nf; ++a) {
    for (Eigen::Index b = 0; b < nf; ++b)
      kff(a, b) = k(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
    for (Eigen::Index b = 0; b < 6; ++b) kfh(a, b) = k(free[static_cast<std::size_t>(a)], b);
  }
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(6, 6);  // link-node motion of each column
  const Eigen::LLT<Eigen::MatrixXd> llt(kff);
  if (llt.info() != Eigen::Success) {
    throw fem::FemError(fmt::format("{}: the stiffness of the joint's freedoms is not positive definite", joint.name));
  }
  const Eigen::MatrixXd released = llt.solve(kfh);
  for (const int h : held) {
    t(h, h) = 1.0;
    for (Eigen::Index a = 0; a < nf; ++a) t(free[static_cast<std::size_t>(a)], h) = -released(a, h);
  }
  Eigen::MatrixXd ub = Eigen::MatrixXd::Zero(joint.num_boundary_dofs(), 6);
  ub.middleRows(joint.boundary_offset(mesh::kJointLinkNode), 6) = t;
  return fem::recover_interior(joint, ub);
}

// Bit i set for a node of a solid of material i (the parts' materials are added in part order).
std::vector<std::uint32_t> parts_of_nodes(const fem::Model& m) {
  std::vector<std::uint32_t> parts(m.nodes().size(), 0U);
  for (const fem::SolidElement& e : m.solids())
    for (int i = 0; i < fem::num_nodes(e.type); ++i)
      parts[static_cast<std::size_t>(e.nodes[static_cast<std::size_t>(i)])] |= 1U << e.material;
  return parts;
}

core::Matrix6 symmetric_part(const Eigen::MatrixXd& a) {
  return 0.5 * (a + a.transpose());
}

std::vector<core::Matrix6> condensed_joint_derivatives(const fem::Superelement& joint, const mesh::JointBody& b) {
  const std::vector<PartMaterial> materials = part_materials(b);
  const std::size_t parts = b.type == JointType::spherical ? 2 : 4;
  if (joint.boundary_num_dofs != std::vector<int>{6, 6} || joint.model_materials.size() != parts) {
    joint_sensitivity_bug(fmt::format("{} is not a {} superelement ({} materials)", joint.name, mesh::to_string(b.type),
                                      joint.model_materials.size()));
  }
  for (const PartMaterial& pm : materials) {
    for (std::size_t i = 0; i < parts; ++i) {
      const auto& mat = joint.model_materials[i];
      if (((pm.parts >> i) & 1U) != 0U &&
          (mat.youngs_modulus_pa != pm.material.youngs_modulus_pa || mat.poisson_ratio != pm.material.poisson_ratio)) {
        joint_sensitivity_bug(fmt::format("{}: the {}'s material is E = {} Pa, nu = {}, not the body's", joint.name,
                                          pm.name, mat.youngs_modulus_pa, mat.poisson_ratio));
      }
    }
  }
  const fem::Model m = condensed_body_model(joint);
  const fem::DofMap dofs(m);
  const Eigen::MatrixXd phi = static_modes(joint, b.type);
  std::vector<core::Matrix6> out;
  for (const PartMaterial& pm : materials) {
    const auto d = fem::solid_material_derivatives(m, dofs, phi, pm.parts);
    out.push_back(symmetric_part(d.youngs));
    out.push_back(symmetric_part(d.poisson));
  }
  // The loaded face: the solids' nodes on its plane (the stud's end z = stud_length, the arm's
  // end z = arm_length), rigidly coupled to the link node.
  const double face_z = b.type == JointType::spherical ? b.spherical.stud_length_m : b.revolute.arm_length_m;
  RigidFace face{joint.boundary_model_nodes[mesh::kJointLinkNode], {}};
  for (std::size_t n = 0; n < m.nodes().size(); ++n) {
    const fem::Node& node = m.nodes()[n];
    if (node.num_dofs == 3 && std::abs(node.position.z() - face_z) < 1e-9 * face_z)
      face.nodes.push_back(static_cast<fem::NodeId>(n));
  }
  if (face.nodes.empty())
    joint_sensitivity_bug(fmt::format("{} has no node on its loaded face z = {} m", joint.name, face_z));
  const Eigen::MatrixXd forces = fem::solid_nodal_forces(m, dofs, phi);
  const std::vector<std::uint32_t> parts_of_node = parts_of_nodes(m);
  std::vector<fem::Vec3> positions;
  positions.reserve(m.nodes().size());
  for (const fem::Node& n : m.nodes()) positions.push_back(n.position);
  for (const DimensionInfo& d : joint_dimensions(b.type)) {
    if (!has_velocity(d, b)) {
      out.push_back(core::Matrix6::Constant(std::numeric_limits<double>::quiet_NaN()));
      continue;
    }
    const auto v = joint_design_velocity(b, dimension_key(b.type, d), positions, parts_of_node);
    out.push_back(symmetric_part(condensed_shape_derivative(m, dofs, phi, forces, {&face, 1}, v)));
  }
  return out;
}

}  // namespace

std::vector<JointSolidInput> joint_solid_inputs(const mesh::JointBody& b) {
  std::vector<JointSolidInput> out;
  const char* joint = b.type == JointType::spherical ? "S" : "R";
  for (const PartMaterial& pm : part_materials(b)) {
    out.push_back({b.type, fmt::format("{}.{}_youngs_modulus_pa", joint_section(b.type), pm.name),
                   fmt::format("{} E_{}", joint, pm.symbol), "Pa", pm.material.youngs_modulus_pa, pm.parts, false,
                   true});
    out.push_back({b.type, fmt::format("{}.{}_poisson_ratio", joint_section(b.type), pm.name),
                   fmt::format("{} nu_{}", joint, pm.symbol), "1", pm.material.poisson_ratio, pm.parts, true, true});
  }
  for (const DimensionInfo& d : joint_dimensions(b.type)) {
    out.push_back({b.type, dimension_key(b.type, d), d.symbol, "m", dimension_value(b, d.dimension), 0U, false,
                   has_velocity(d, b)});
  }
  return out;
}

std::vector<fem::Vec3> joint_design_velocity(const mesh::JointBody& b, std::string_view key,
                                             std::span<const fem::Vec3> positions,
                                             std::span<const std::uint32_t> node_parts) {
  const DimensionInfo* d = find_dimension(b.type, key);
  if (d == nullptr || !has_velocity(*d, b)) joint_sensitivity_bug(fmt::format("no design velocity for \"{}\"", key));
  if (positions.size() != node_parts.size()) joint_sensitivity_bug("a design velocity needs the part of every node");
  std::vector<fem::Vec3> v(positions.size(), fem::Vec3::Zero());
  for (std::size_t n = 0; n < positions.size(); ++n) {
    if (node_parts[n] == 0U) continue;
    v[n] = b.type == JointType::spherical ? spherical_velocity(d->dimension, b.spherical, positions[n], node_parts[n])
                                          : revolute_velocity(d->dimension, b.revolute, positions[n], node_parts[n]);
  }
  return v;
}

std::vector<fem::Vec3> joint_mesh_design_velocity(const mesh::JointBody& body, std::string_view key,
                                                  const mesh::JointMesh& joint) {
  std::vector<std::uint32_t> parts(joint.mesh.nodes.size(), 0U);
  const int nodes_per_element = fem::num_nodes(joint.mesh.type);
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e)
    for (int a = 0; a < nodes_per_element; ++a)
      parts[static_cast<std::size_t>(joint.mesh.elements[e][static_cast<std::size_t>(a)])] |= 1U
                                                                                              << joint.element_part[e];
  return joint_design_velocity(body, key, joint.mesh.nodes, parts);
}

std::shared_ptr<const std::vector<core::Matrix6>> joint_matrix_derivatives(
    const std::shared_ptr<const fem::Superelement>& joint, const mesh::JointBody& body) {
  static detail::PerBodyCache<std::string, std::vector<core::Matrix6>> cache;
  return cache.get(joint, mesh::identity(body), [&] { return condensed_joint_derivatives(*joint, body); });
}

std::vector<core::Matrix6> leg_joint_solid_derivatives(const mesh::LegFeModel& leg,
                                                       const fem::StaticSolution& unit_loads,
                                                       const fem::Condensation& condensed, mesh::JointType type,
                                                       std::span<const core::Matrix6> dkj) {
  const fem::DofMap dofs(leg.model);
  std::vector<core::Matrix6> out = detail::joint_matrix_terms(leg, dofs, unit_loads.displacements, type, dkj);
  const core::Matrix6& k = condensed.stiffness;
  for (core::Matrix6& g : out) g = k * (0.5 * (g + g.transpose())) * k;
  return out;
}

}  // namespace pkm::sensitivity
