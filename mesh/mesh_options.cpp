// The option names and option validation of mesh/'s model builders, kept apart from the
// builders so that parsing a case file (casefile/) never pulls Gmsh into a program.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/name_table.hpp"
#include "core/units.hpp"
#include "fem/error.hpp"
#include "fem/material.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/joint_models.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/leg_solid_model.hpp"

namespace pkm::mesh {
namespace {

void check_material(const fem::IsotropicMaterial& m, const char* owner, const char* name) {
  try {
    fem::validate(m);
  } catch (const std::exception& e) {
    throw GmshError(fmt::format("{}: {}: {}", owner, name, e.what()));
  }
}

void check_mesh(const JointMeshOptions& m, const char* owner) {
  if (!(m.element_size_m > 0.0 && m.interface_element_size_m > 0.0 && m.interface_element_size_m <= m.element_size_m &&
        m.interface_refinement_distance_m >= 0.0 && m.uniform_splits >= 0 &&
        m.uniform_splits <= 4)) {  // casefile::kMaxUniformSplits
    throw GmshError(fmt::format(
        "{}: need 0 < interface_element_size <= element_size, refinement distance >= 0 and 0..4 uniform splits; got "
        "element_size={} interface_element_size={} distance={} splits={}",
        owner, m.element_size_m, m.interface_element_size_m, m.interface_refinement_distance_m, m.uniform_splits));
  }
}

}  // namespace

namespace {
constexpr core::NameTable<JointRepresentation, 4> kJointRepresentationNames{
    {{JointRepresentation::along_link, "along_link"},
     {JointRepresentation::all_coupled, "all_coupled"},
     {JointRepresentation::bonded_solids, "bonded_solids"},
     {JointRepresentation::contact_tangent_solids, "contact_tangent_solids"}}};
}  // namespace

const char* to_string(JointRepresentation d) noexcept {
  return core::name_in(kJointRepresentationNames, d);
}

std::optional<JointRepresentation> find_joint_representation(std::string_view name) noexcept {
  return core::find_in(kJointRepresentationNames, name);
}

std::vector<std::string> joint_representation_names() {
  return core::names_in(kJointRepresentationNames);
}

const char* to_string(FaceCoupling c) noexcept {
  return c == FaceCoupling::rigid ? "rigid" : "distributing";
}

void validate(const SphericalJointOptions& o) {
  const double rb = 0.5 * o.ball_diameter_m, rn = 0.5 * o.neck_diameter_m, rh = 0.5 * o.housing_diameter_m;
  const double neck_exit = rn < rb ? std::sqrt(rb * rb - rn * rn) : 0.0;
  const bool ok = rn > 0.0 && rn < rb && rb < rh && o.housing_top_m < neck_exit && o.housing_top_m > -rb &&
                  o.housing_depth_m > rb && o.stud_length_m > neck_exit;
  if (!ok) {
    throw GmshError(fmt::format(
        "SphericalJointOptions: need 0 < r_neck < r_ball < r_housing, -r_ball < housing_top < sqrt(r_ball^2 - "
        "r_neck^2) = {} (the neck clears the socket), housing_depth > r_ball and stud_length > {}; got d_ball={} "
        "d_neck={} d_housing={} housing_top={} housing_depth={} stud_length={} [m]",
        neck_exit, neck_exit, o.ball_diameter_m, o.neck_diameter_m, o.housing_diameter_m, o.housing_top_m,
        o.housing_depth_m, o.stud_length_m));
  }
  const double t = o.housing_tilt_rad, rim = std::sqrt(rb * rb - o.housing_top_m * o.housing_top_m);
  if (!(std::abs(t) < 0.5 * core::kPi && o.housing_top_m * std::tan(std::abs(t)) + rn / std::cos(t) < rim)) {
    throw GmshError(fmt::format(
        "SphericalJointOptions: the housing tilted by {:.4g} deg does not clear the neck: need housing_top tan|t| + "
        "r_neck / cos t = {:.4g} < sqrt(r_ball^2 - housing_top^2) = {:.4g} [m]",
        t * 180.0 / core::kPi,
        std::abs(t) < 0.5 * core::kPi ? o.housing_top_m * std::tan(std::abs(t)) + rn / std::cos(t)
                                      : std::numeric_limits<double>::infinity(),
        rim));
  }
  check_material(o.stud_material, "SphericalJointOptions", "stud_material");
  check_material(o.housing_material, "SphericalJointOptions", "housing_material");
  check_mesh(o.mesh, "SphericalJointOptions");
}

void validate(const RevoluteJointOptions& o) {
  const double rp = 0.5 * o.pin_diameter_m, re = 0.5 * o.eye_outer_diameter_m, rl = 0.5 * o.lug_outer_diameter_m;
  const bool ok = rp > 0.0 && rp < re && rp < rl && o.arm_length_m > re && o.lug_height_m > rl &&
                  o.eye_thickness_m > 0.0 && o.lug_thickness_m > 0.0 && o.axial_gap_m > 0.0;
  if (!ok) {
    throw GmshError(fmt::format(
        "RevoluteJointOptions: need 0 < d_pin < d_eye, d_pin < d_lug, arm_length > r_eye, lug_height > r_lug, "
        "thicknesses and axial gap > 0; got d_pin={} d_eye={} d_lug={} arm_length={} lug_height={} t_eye={} "
        "t_lug={} gap={} [m]",
        o.pin_diameter_m, o.eye_outer_diameter_m, o.lug_outer_diameter_m, o.arm_length_m, o.lug_height_m,
        o.eye_thickness_m, o.lug_thickness_m, o.axial_gap_m));
  }
  if (!(std::abs(o.clevis_angle_rad) <= 0.5 * core::kPi)) {
    throw GmshError(
        fmt::format("RevoluteJointOptions: clevis_angle must lie in [-90, 90] deg, got {} rad", o.clevis_angle_rad));
  }
  check_material(o.pin_material, "RevoluteJointOptions", "pin_material");
  check_material(o.eye_material, "RevoluteJointOptions", "eye_material");
  check_material(o.clevis_material, "RevoluteJointOptions", "clevis_material");
  check_mesh(o.mesh, "RevoluteJointOptions");
}

}  // namespace pkm::mesh
