#include "casefile/joints_section.hpp"

#include <fmt/format.h>
#include <cmath>

#include "casefile/case_error.hpp"
#include "casefile/detail/sections.hpp"
#include "core/units.hpp"
#include "mesh/gmsh_session.hpp"

namespace pkm::casefile {

namespace {

// An optional length in mm, > 0 unless `allow_non_positive`, converted to metres.
void length(TableReader& r, const char* key, double& target_m, bool allow_non_positive = false) {
  if (auto v = r.optional_number(key)) {
    if (allow_non_positive) {
      r.require_range(key, *v, -1e4, 1e4, "mm");
    } else if (!(*v > 0.0 && *v <= 1e4)) {
      throw CaseError(fmt::format("{}: value {} mm out of range (0, 1e4] mm", r.where(key), *v));
    }
    target_m = core::mm_to_m(*v);
  }
}

// "<part>_youngs_modulus_pa" (> 0) and "<part>_poisson_ratio" (-1, 0.5).
void material(TableReader& r, const std::string& part, fem::IsotropicMaterial& m) {
  const std::string e_key = part + "_youngs_modulus_pa", nu_key = part + "_poisson_ratio";
  if (auto e = r.optional_number(e_key)) {
    if (!(*e > 0.0)) throw CaseError(fmt::format("{}: value {} Pa must be > 0", r.where(e_key), *e));
    m.youngs_modulus_pa = *e;
  }
  if (auto nu = r.optional_number(nu_key)) {
    if (!(*nu > -1.0 && *nu < 0.5)) {
      throw CaseError(fmt::format("{}: value {} out of range (-1, 0.5)", r.where(nu_key), *nu));
    }
    m.poisson_ratio = *nu;
  }
}

mesh::JointMeshOptions parse_mesh(TableReader r) {
  mesh::JointMeshOptions m;
  length(r, "element_size_mm", m.element_size_m);
  length(r, "interface_element_size_mm", m.interface_element_size_m);
  if (auto v = r.optional_number("interface_refinement_distance_mm")) {
    r.require_range("interface_refinement_distance_mm", *v, 0.0, 1e4, "mm");
    m.interface_refinement_distance_m = core::mm_to_m(*v);
  }
  if (m.interface_element_size_m > m.element_size_m) {
    throw CaseError(fmt::format("{}: value {} mm must not exceed element_size_mm = {} mm",
                                r.where("interface_element_size_mm"), m.interface_element_size_m * 1e3,
                                m.element_size_m * 1e3));
  }
  r.finish();
  return m;
}

mesh::SphericalJointOptions parse_spherical(TableReader r) {
  mesh::SphericalJointOptions o;
  length(r, "ball_diameter_mm", o.ball_diameter_m);
  length(r, "neck_diameter_mm", o.neck_diameter_m);
  length(r, "stud_length_mm", o.stud_length_m);
  length(r, "housing_diameter_mm", o.housing_diameter_m);
  length(r, "housing_depth_mm", o.housing_depth_m);
  length(r, "housing_top_mm", o.housing_top_m, true);
  if (auto v = r.optional_number("housing_tilt_deg")) {
    r.require_range("housing_tilt_deg", *v, -45.0, 45.0, "deg");
    o.housing_tilt_rad = core::deg_to_rad(*v);
  }
  material(r, "stud", o.stud_material);
  material(r, "housing", o.housing_material);
  r.finish();
  return o;
}

mesh::RevoluteJointOptions parse_revolute(TableReader r) {
  mesh::RevoluteJointOptions o;
  length(r, "pin_diameter_mm", o.pin_diameter_m);
  length(r, "eye_outer_diameter_mm", o.eye_outer_diameter_m);
  length(r, "eye_thickness_mm", o.eye_thickness_m);
  length(r, "arm_length_mm", o.arm_length_m);
  length(r, "lug_outer_diameter_mm", o.lug_outer_diameter_m);
  length(r, "lug_thickness_mm", o.lug_thickness_m);
  length(r, "lug_height_mm", o.lug_height_m);
  length(r, "axial_gap_mm", o.axial_gap_m);
  if (auto v = r.optional_number("clevis_angle_deg")) {
    r.require_range("clevis_angle_deg", *v, -90.0, 90.0, "deg");
    o.clevis_angle_rad = core::deg_to_rad(*v);
  }
  material(r, "pin", o.pin_material);
  material(r, "eye", o.eye_material);
  material(r, "clevis", o.clevis_material);
  r.finish();
  return o;
}

JointsContactSpec parse_contact(TableReader r) {
  JointsContactSpec c;
  if (auto v = r.optional_string("interface", {"bonded", "contact"})) c.interface_model = *v;
  if (auto v = r.optional_number("clearance_um")) {
    r.require_range("clearance_um", *v, 0.0, 1e3, "um");
    c.clearance_m = *v * 1e-6;
  }
  if (auto v = r.optional_number("preload_n")) {
    if (!(*v > 0.0 && *v <= 1e7))
      throw CaseError(fmt::format("{}: value {} N out of range (0, 1e7] N", r.where("preload_n"), *v));
    c.preload_n = *v;
  }
  if (auto v = r.optional_number("load_n")) {
    if (!(*v > 0.0 && *v <= 1e7))
      throw CaseError(fmt::format("{}: value {} N out of range (0, 1e7] N", r.where("load_n"), *v));
    c.load_n = *v;
  }
  if (!(c.load_n > c.preload_n)) {
    throw CaseError(
        fmt::format("{}: value {} N must exceed preload_n = {} N", r.where("load_n"), c.load_n, c.preload_n));
  }
  if (auto n = r.optional_integer("load_steps", 1, 50)) c.load_steps = static_cast<int>(*n);
  if (auto v = r.optional_string("stiffness", mesh::contact_measure_names()))
    c.stiffness = *mesh::find_contact_measure(*v);
  if (auto v = r.optional_number("penalty_factor")) {
    if (!(*v > 0.0 && *v <= 1e6))
      throw CaseError(fmt::format("{}: value {} out of range (0, 1e6]", r.where("penalty_factor"), *v));
    c.penalty_factor = *v;
  }
  if (auto n = r.optional_integer("level", 0, 5)) c.level = static_cast<int>(*n);
  if (auto n = r.optional_integer("levels", 1, 4)) c.levels = static_cast<int>(*n);
  if (c.level + c.levels - 1 > 5) {
    throw CaseError(fmt::format("{}: value {} with level = {} reaches level {} (the finest is 5)", r.where("levels"),
                                c.levels, c.level, c.level + c.levels - 1));
  }
  r.finish();
  return c;
}

// Runs mesh::validate on `o`, reporting its message under [section] of `file`.
template <class Options>
void validate_in(const Options& o, const std::string& file, const char* section) {
  try {
    mesh::validate(o);
  } catch (const mesh::GmshError& e) {
    throw CaseError(fmt::format("{}: [{}]: {}", file, section, e.what()));
  }
}

}  // namespace

JointsSpec parse_joints(TableReader r) {
  JointsSpec s;
  if (auto n = r.optional_integer("levels", 1, 6)) s.levels = static_cast<int>(*n);
  if (auto v = r.optional_string("refinement", {"remesh", "split"})) s.refinement = *v;
  if (s.refinement == "split") s.refinement_ratio = 2.0;
  if (auto v = r.optional_number("refinement_ratio")) {
    if (!(*v > 1.0 && *v <= 4.0)) {
      throw CaseError(fmt::format("{}: value {} out of range (1, 4]", r.where("refinement_ratio"), *v));
    }
    if (s.refinement == "split" && *v != 2.0) {
      throw CaseError(
          fmt::format("{}: value {} with refinement = \"split\" (each split halves the sizes: the ratio is 2)",
                      r.where("refinement_ratio"), *v));
    }
    s.refinement_ratio = *v;
  }
  using mesh::JointType;
  // Ksp's names with the default first, as the message lists them.
  if (auto d = r.optional_string("ksp_direction", {mesh::name(mesh::JointDirection::spherical_axial),
                                                   mesh::name(mesh::JointDirection::spherical_radial)}))
    s.ksp_direction = *mesh::find_direction(JointType::spherical, *d);
  if (auto d = r.optional_string("krp_direction", mesh::direction_names(JointType::revolute))) {
    s.krp_direction = *mesh::find_direction(JointType::revolute, *d);
  }
  mesh::JointMeshOptions m;
  if (auto t = r.table("mesh")) m = parse_mesh(*t);
  if (auto t = r.table("spherical")) s.spherical = parse_spherical(*t);
  if (auto t = r.table("revolute")) s.revolute = parse_revolute(*t);
  if (auto t = r.table("contact")) s.contact = parse_contact(*t);
  if (s.refinement == "split") {  // level i is i splits, each x8 elements; mesh/ takes at most 4
    if (s.levels - 1 > kMaxUniformSplits) {
      throw CaseError(
          fmt::format("{}: value {} with refinement = \"split\": at most {} levels ({} splits of x8 elements)",
                      r.where("levels"), s.levels, kMaxUniformSplits + 1, kMaxUniformSplits));
    }
    if (s.contact.level + s.contact.levels - 1 > kMaxUniformSplits) {
      throw CaseError(fmt::format(
          "{}: [joints.contact] level {} and levels {} reach level {} with refinement = \"split\": at most level {}",
          r.where("refinement"), s.contact.level, s.contact.levels, s.contact.level + s.contact.levels - 1,
          kMaxUniformSplits));
    }
  }
  r.finish();
  s.spherical.mesh = m;
  s.revolute.mesh = m;
  validate_in(s.spherical, r.file(), "joints.spherical");
  validate_in(s.revolute, r.file(), "joints.revolute");
  return s;
}

namespace {
mesh::JointMeshOptions refined(const mesh::JointMeshOptions& m, const JointsSpec& s, int level) {
  mesh::JointMeshOptions out = m;
  if (s.refinement == "split") {
    out.uniform_splits = level;
    return out;
  }
  const double f = std::pow(s.refinement_ratio, -level);
  out.element_size_m *= f;
  out.interface_element_size_m *= f;
  return out;
}
}  // namespace

std::vector<double> JointsContactSpec::loads_n() const {
  std::vector<double> l;
  for (int i = 0; i <= load_steps; ++i) l.push_back(preload_n + (load_n - preload_n) * i / load_steps);
  l.back() = load_n;
  return l;
}

mesh::SphericalJointOptions spherical_at_level(const JointsSpec& s, int level) {
  mesh::SphericalJointOptions o = s.spherical;
  o.mesh = refined(o.mesh, s, level);
  return o;
}

mesh::RevoluteJointOptions revolute_at_level(const JointsSpec& s, int level) {
  mesh::RevoluteJointOptions o = s.revolute;
  o.mesh = refined(o.mesh, s, level);
  return o;
}

}  // namespace pkm::casefile
