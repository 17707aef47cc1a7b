#include "analytic/physical_parameters.hpp"

#include <fmt/format.h>
#include <cmath>
#include <utility>

#include "analytic/errors.hpp"
#include "core/units.hpp"

namespace pkm::analytic {

TubeSection tube_section(double outer_diameter_m, double inner_diameter_m) noexcept {
  constexpr double pi = core::kPi;
  const double d2 = outer_diameter_m * outer_diameter_m, i2 = inner_diameter_m * inner_diameter_m;
  return {pi * (d2 - i2) / 4.0, pi * (d2 * d2 - i2 * i2) / 64.0};
}

void validate(const PhysicalParameters& p) {
  const std::pair<const char*, double> values[] = {
      {"youngs_modulus_pa", p.youngs_modulus_pa},
      {"link_area_m2", p.link_area_m2},
      {"link_bending_inertia_m4", p.link_bending_inertia_m4},
      {"link_outer_diameter_m", p.link_outer_diameter_m},
      {"s_joint_stiffness_n_per_m", p.s_joint_stiffness_n_per_m},
      {"r_joint_stiffness_n_per_m", p.r_joint_stiffness_n_per_m},
      {"servo_torsional_stiffness_n_m_per_rad", p.servo_torsional_stiffness_n_m_per_rad},
      {"screw_friction_coefficient", p.screw_friction_coefficient},
      {"screw_pitch_diameter_m", p.screw_pitch_diameter_m},
      {"screw_lead_m", p.screw_lead_m},
  };
  for (const auto& [name, v] : values) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw OptionsError(fmt::format("physical parameter {} = {} must be finite and positive", name, v));
    }
  }
  if (!(p.link_inner_diameter_m >= 0.0 && p.link_inner_diameter_m < p.link_outer_diameter_m)) {
    throw OptionsError(fmt::format("physical parameter link_inner_diameter_m = {} must lie in [0, outer diameter {})",
                                   p.link_inner_diameter_m, p.link_outer_diameter_m));
  }
}

}  // namespace pkm::analytic
