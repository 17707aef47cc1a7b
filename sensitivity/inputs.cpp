#include "sensitivity/inputs.hpp"

#include <fmt/format.h>

#include "core/non_finite.hpp"
#include "geometry/inverse_kinematics_tangent.hpp"

namespace pkm::sensitivity {

namespace {
using core::kInf;
constexpr std::array<InputInfo, kInputCount> kInputs{{
    {Input::s_joint_stiffness, "physical.s_joint_stiffness_n_per_m", "Ksp", "N/m", 1.0, 0.0, kInf, false},
    {Input::r_joint_stiffness, "physical.r_joint_stiffness_n_per_m", "Krp", "N/m", 1.0, 0.0, kInf, false},
    {Input::servo_torsional_stiffness, "physical.servo_torsional_stiffness_n_m_per_rad", "Ksm", "N m/rad", 1.0, 0.0,
     kInf, false},
    {Input::screw_friction_coefficient, "physical.screw_friction_coefficient", "mu_c", "1", 1.0, 0.0, kInf, false},
    {Input::screw_pitch_diameter, "physical.screw_pitch_diameter_mm", "ds", "m", 1e-3, 0.0, kInf, false},
    {Input::screw_lead, "physical.screw_lead_mm", "p", "m", 1e-3, 0.0, kInf, false},
    {Input::youngs_modulus, "physical.youngs_modulus_pa", "E", "Pa", 1.0, 0.0, kInf, false},
    {Input::poisson_ratio, "fe.poisson_ratio", "nu", "1", 1.0, -1.0, 0.5, false},
    {Input::link_outer_diameter, "physical.link_outer_diameter_mm", "D", "m", 1e-3, 0.0, kInf, false},
    {Input::link_inner_diameter, "physical.link_inner_diameter_mm", "d", "m", 1e-3, 0.0, kInf, true},
    {Input::link_area, "physical.link_area_m2", "A", "m^2", 1.0, 0.0, kInf, false},
    {Input::link_bending_inertia, "physical.link_bending_inertia_m4", "Iz", "m^4", 1.0, 0.0, kInf, false},
    {Input::platform_side, "mechanism.platform_side_mm", "a", "m", 1e-3, 0.0, kInf, false},
    {Input::link_length_prrs, "mechanism.link_length_prrs_mm", "l1", "m", 1e-3, 0.0, kInf, false},
    {Input::link_length_prps_i, "mechanism.link_length_prps_config1_mm", "l", "m", 1e-3, 0.0, kInf, false},
    {Input::link_length_prps_iii, "mechanism.link_length_prps_config3_mm", "L", "m", 1e-3, 0.0, kInf, false},
    {Input::end_link, "mechanism.end_link_mm", "b", "m", 1e-3, 0.0, kInf, false},
    {Input::zero_stroke_prrs, "mechanism.zero_stroke_position_prrs_mm", "D0_PrRS", "m", 1e-3, 0.0, kInf, false},
    {Input::zero_stroke_prps, "mechanism.zero_stroke_position_prps_mm", "D0_PRPS", "m", 1e-3, 0.0, kInf, false},
}};

// The LegParameters field of each geometric input, in the order of Input from kFirstGeometricInput.
using Field = double geometry::LegParameters::*;
constexpr std::array<Field, kInputCount - index(kFirstGeometricInput)> kGeometricFields{
    &geometry::LegParameters::platform_side_m,
    &geometry::LegParameters::link_length_prrs_m,
    &geometry::LegParameters::link_length_prps_config1_m,
    &geometry::LegParameters::link_length_prps_config3_m,
    &geometry::LegParameters::end_link_m,
    &geometry::LegParameters::zero_stroke_position_prrs_m,
    &geometry::LegParameters::zero_stroke_position_prps_m,
};

Field geometric_field(Input input) noexcept {
  return kGeometricFields[static_cast<std::size_t>(index(input) - index(kFirstGeometricInput))];
}
}  // namespace

const std::array<InputInfo, kInputCount>& input_table() noexcept {
  return kInputs;
}

const InputInfo& info(Input input) noexcept {
  return kInputs[static_cast<std::size_t>(input)];
}

std::optional<Input> find_input(std::string_view key_or_symbol) noexcept {
  for (const auto& i : kInputs) {
    if (key_or_symbol == i.key || key_or_symbol == i.symbol) return i.input;
  }
  return std::nullopt;
}

std::string input_keys() {
  std::string out;
  for (const auto& i : kInputs) out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", i.symbol, i.key);
  return out;
}

const char* to_string(PoseHold h) noexcept {
  return h == PoseHold::strokes ? "strokes" : "q";
}

geometry::LegParameters geometric_direction(Input input) noexcept {
  geometry::LegParameters d = geometry::no_architecture_change();
  if (is_geometric(input)) d.*geometric_field(input) = 1.0;
  return d;
}

double value(const InputValues& v, Input input) noexcept {
  const auto& p = v.physical;
  if (is_geometric(input)) return v.mechanism.*geometric_field(input);
  switch (input) {
    case Input::s_joint_stiffness:
      return p.s_joint_stiffness_n_per_m;
    case Input::r_joint_stiffness:
      return p.r_joint_stiffness_n_per_m;
    case Input::servo_torsional_stiffness:
      return p.servo_torsional_stiffness_n_m_per_rad;
    case Input::screw_friction_coefficient:
      return p.screw_friction_coefficient;
    case Input::screw_pitch_diameter:
      return p.screw_pitch_diameter_m;
    case Input::screw_lead:
      return p.screw_lead_m;
    case Input::youngs_modulus:
      return p.youngs_modulus_pa;
    case Input::poisson_ratio:
      return v.poisson_ratio;
    case Input::link_outer_diameter:
      return p.link_outer_diameter_m;
    case Input::link_inner_diameter:
      return p.link_inner_diameter_m;
    case Input::link_area:
      return p.link_area_m2;
    case Input::link_bending_inertia:
      return p.link_bending_inertia_m4;
    default:  // the geometric inputs, above
      break;
  }
  return 0.0;
}

void set_value(InputValues& v, Input input, double value_si) noexcept {
  auto& p = v.physical;
  if (is_geometric(input)) {
    v.mechanism.*geometric_field(input) = value_si;
    return;
  }
  switch (input) {
    case Input::s_joint_stiffness:
      p.s_joint_stiffness_n_per_m = value_si;
      return;
    case Input::r_joint_stiffness:
      p.r_joint_stiffness_n_per_m = value_si;
      return;
    case Input::servo_torsional_stiffness:
      p.servo_torsional_stiffness_n_m_per_rad = value_si;
      return;
    case Input::screw_friction_coefficient:
      p.screw_friction_coefficient = value_si;
      return;
    case Input::screw_pitch_diameter:
      p.screw_pitch_diameter_m = value_si;
      return;
    case Input::screw_lead:
      p.screw_lead_m = value_si;
      return;
    case Input::youngs_modulus:
      p.youngs_modulus_pa = value_si;
      return;
    case Input::poisson_ratio:
      v.poisson_ratio = value_si;
      return;
    case Input::link_outer_diameter:
      p.link_outer_diameter_m = value_si;
      return;
    case Input::link_inner_diameter:
      p.link_inner_diameter_m = value_si;
      return;
    case Input::link_area:
      p.link_area_m2 = value_si;
      return;
    case Input::link_bending_inertia:
      p.link_bending_inertia_m4 = value_si;
      return;
    default:  // the geometric inputs, above
      return;
  }
}

bool changes_link_bodies(Input input) noexcept {
  switch (input) {
    case Input::youngs_modulus:
    case Input::poisson_ratio:
    case Input::link_outer_diameter:
    case Input::link_inner_diameter:
    case Input::link_length_prrs:
    case Input::link_length_prps_i:
    case Input::link_length_prps_iii:
      return true;
    default:
      return false;
  }
}

}  // namespace pkm::sensitivity
