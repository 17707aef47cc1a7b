#pragma once
// The inputs of a case with respect to which the stiffness is differentiated: the physical
// constants and the leg's architecture, each one a key of the case file, its symbol, and the SI
// unit its derivatives are taken per.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "analytic/physical_parameters.hpp"
#include "geometry/leg_parameters.hpp"

namespace pkm::sensitivity {

enum class Input {
  s_joint_stiffness,           ///< Ksp, N/m
  r_joint_stiffness,           ///< Krp, N/m
  servo_torsional_stiffness,   ///< Ksm, N m/rad
  screw_friction_coefficient,  ///< mu_c
  screw_pitch_diameter,        ///< ds, m
  screw_lead,                  ///< p, m
  youngs_modulus,              ///< E, Pa
  poisson_ratio,               ///< nu (the FE models' material; the analytic models do not use it)
  link_outer_diameter,         ///< D of the tube, m (the exact-tube section)
  link_inner_diameter,         ///< d of the tube, m (the exact-tube section)
  link_area,                   ///< A as printed, m^2 (the table2_rounded section)
  link_bending_inertia,        ///< Iz as printed, m^4 (the table2_rounded section)
  // The architecture (Table 1): at a pose given by q they move the joint frames.
  platform_side,         ///< a, m
  link_length_prrs,      ///< l1 (links B1S1, B2S2), m
  link_length_prps_i,    ///< l (link B3S3 in configuration I), m
  link_length_prps_iii,  ///< L (link B3S3 in configuration III), m
  end_link,              ///< b, m (moves the end-link tip only)
  zero_stroke_prrs,      ///< D0 of the PrRS limbs, m (moves the stroke reading only)
  zero_stroke_prps,      ///< D0 of the PR(P)S limb, m
};
inline constexpr int kInputCount = 19;
/// The first architecture input: the inputs from here on are geometric.
inline constexpr Input kFirstGeometricInput = Input::platform_side;

struct InputInfo {
  Input input;
  const char* key;      ///< the case file's key, e.g. "physical.s_joint_stiffness_n_per_m"
  const char* symbol;   ///< e.g. "Ksp"
  const char* si_unit;  ///< the unit of the value and of the derivatives' denominator
  double case_to_si;    ///< a value in the case key's unit times this is SI (1e-3 for the _mm keys)
  double lowest;        ///< values must exceed this (0 for the positive inputs; -1 for nu)
  double highest;       ///< and stay below this (0.5 for nu; infinity otherwise)
  bool lowest_allowed;  ///< the lowest value itself is allowed (d = 0, a solid rod)
};

/// Every input, in the order of Input.
[[nodiscard]] const std::array<InputInfo, kInputCount>& input_table() noexcept;
[[nodiscard]] const InputInfo& info(Input input) noexcept;
[[nodiscard]] constexpr int index(Input input) noexcept {
  return static_cast<int>(input);
}
/// The input's slot in an array of kInputCount values (index() as a size).
[[nodiscard]] constexpr std::size_t slot(Input input) noexcept {
  return static_cast<std::size_t>(index(input));
}
[[nodiscard]] constexpr bool is_geometric(Input input) noexcept {
  return index(input) >= index(kFirstGeometricInput);
}
/// What the architecture's derivatives hold fixed besides the other inputs: the pose
/// coordinates q ("K at this platform pose"), or the three actuator strokes ("K at this
/// command": q moves with the architecture by the forward kinematics, dq = -J^-1 ds/dp).
enum class PoseHold { coordinates, strokes };
[[nodiscard]] const char* to_string(PoseHold h) noexcept;

/// The parameter change of a geometric input: its LegParameters field 1, every other 0.
[[nodiscard]] geometry::LegParameters geometric_direction(Input input) noexcept;

/// The input of a case-file key or a symbol ("physical.screw_lead_mm" or "p"); nullopt if none.
[[nodiscard]] std::optional<Input> find_input(std::string_view key_or_symbol) noexcept;
/// The known inputs, "Ksp (physical.s_joint_stiffness_n_per_m), ...", for messages.
[[nodiscard]] std::string input_keys();

/// The values the inputs take in a case: the [physical] parameters, the FE material's nu and
/// the [mechanism].
struct InputValues {
  analytic::PhysicalParameters physical;
  double poisson_ratio = 0.3;
  geometry::LegParameters mechanism = geometry::tian2019_parameters();
};

/// The value of an input, SI.
[[nodiscard]] double value(const InputValues& v, Input input) noexcept;
/// Sets the value of an input, SI (no validation: the caller validates the changed parameters).
void set_value(InputValues& v, Input input, double value_si) noexcept;

/// Whether `input` changes the reduced solid leg's link bodies (their meshes or their material:
/// E, nu, D, d and the link lengths), so that a leg with it changed condenses its links anew;
/// the other inputs reuse the bodies (the springs, a, b, D0).
[[nodiscard]] bool changes_link_bodies(Input input) noexcept;

}  // namespace pkm::sensitivity
