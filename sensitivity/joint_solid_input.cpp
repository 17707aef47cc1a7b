#include "sensitivity/joint_solid_input.hpp"

#include <array>

namespace pkm::sensitivity {

namespace {

using mesh::JointType;
constexpr double kMm = 1e-3;
constexpr JointInputKind kE = JointInputKind::youngs_modulus, kNu = JointInputKind::poisson_ratio,
                         kL = JointInputKind::length;

constexpr std::array<JointSolidInputInfo, 24> kTable{{
    {JointType::spherical, "joints.spherical.stud_youngs_modulus_pa", "S E_stud", "Pa", 1.0, kE},
    {JointType::spherical, "joints.spherical.stud_poisson_ratio", "S nu_stud", "1", 1.0, kNu},
    {JointType::spherical, "joints.spherical.housing_youngs_modulus_pa", "S E_hsg", "Pa", 1.0, kE},
    {JointType::spherical, "joints.spherical.housing_poisson_ratio", "S nu_hsg", "1", 1.0, kNu},
    {JointType::spherical, "joints.spherical.ball_diameter_mm", "S d_ball", "m", kMm, kL},
    {JointType::spherical, "joints.spherical.neck_diameter_mm", "S d_neck", "m", kMm, kL},
    {JointType::spherical, "joints.spherical.stud_length_mm", "S l_stud", "m", kMm, kL},
    {JointType::spherical, "joints.spherical.housing_diameter_mm", "S D_hsg", "m", kMm, kL},
    {JointType::spherical, "joints.spherical.housing_depth_mm", "S h_hsg", "m", kMm, kL},
    {JointType::spherical, "joints.spherical.housing_top_mm", "S top_hsg", "m", kMm, JointInputKind::offset},
    {JointType::revolute, "joints.revolute.pin_youngs_modulus_pa", "R E_pin", "Pa", 1.0, kE},
    {JointType::revolute, "joints.revolute.pin_poisson_ratio", "R nu_pin", "1", 1.0, kNu},
    {JointType::revolute, "joints.revolute.eye_youngs_modulus_pa", "R E_eye", "Pa", 1.0, kE},
    {JointType::revolute, "joints.revolute.eye_poisson_ratio", "R nu_eye", "1", 1.0, kNu},
    {JointType::revolute, "joints.revolute.clevis_youngs_modulus_pa", "R E_clv", "Pa", 1.0, kE},
    {JointType::revolute, "joints.revolute.clevis_poisson_ratio", "R nu_clv", "1", 1.0, kNu},
    {JointType::revolute, "joints.revolute.pin_diameter_mm", "R d_pin", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.eye_outer_diameter_mm", "R D_eye", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.eye_thickness_mm", "R t_eye", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.arm_length_mm", "R l_arm", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.lug_outer_diameter_mm", "R D_lug", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.lug_thickness_mm", "R t_lug", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.lug_height_mm", "R h_lug", "m", kMm, kL},
    {JointType::revolute, "joints.revolute.axial_gap_mm", "R gap", "m", kMm, kL},
}};

}  // namespace

std::span<const JointSolidInputInfo> joint_solid_input_table() noexcept {
  return kTable;
}

std::optional<std::size_t> find_joint_solid_input(std::string_view key_or_symbol) noexcept {
  for (std::size_t i = 0; i < kTable.size(); ++i)
    if (kTable[i].key == key_or_symbol || kTable[i].symbol == key_or_symbol) return i;
  return std::nullopt;
}

std::vector<std::string> joint_solid_input_keys() {
  std::vector<std::string> out;
  for (const auto& i : kTable) out.emplace_back(i.key);
  return out;
}

void set_joint_solid_input(mesh::SphericalJointOptions& s, mesh::RevoluteJointOptions& r, std::size_t index,
                           double value_si) {
  // In the table's order.
  double* const fields[] = {
      &s.stud_material.youngs_modulus_pa,
      &s.stud_material.poisson_ratio,
      &s.housing_material.youngs_modulus_pa,
      &s.housing_material.poisson_ratio,
      &s.ball_diameter_m,
      &s.neck_diameter_m,
      &s.stud_length_m,
      &s.housing_diameter_m,
      &s.housing_depth_m,
      &s.housing_top_m,
      &r.pin_material.youngs_modulus_pa,
      &r.pin_material.poisson_ratio,
      &r.eye_material.youngs_modulus_pa,
      &r.eye_material.poisson_ratio,
      &r.clevis_material.youngs_modulus_pa,
      &r.clevis_material.poisson_ratio,
      &r.pin_diameter_m,
      &r.eye_outer_diameter_m,
      &r.eye_thickness_m,
      &r.arm_length_m,
      &r.lug_outer_diameter_m,
      &r.lug_thickness_m,
      &r.lug_height_m,
      &r.axial_gap_m,
  };
  static_assert(sizeof(fields) / sizeof(fields[0]) == kTable.size());
  if (index < kTable.size()) *fields[index] = value_si;
}

}  // namespace pkm::sensitivity
