#include "casefile/case_stiffness.hpp"

#include <fmt/format.h>

#include "analytic/errors.hpp"
#include "core/error.hpp"

namespace pkm::casefile {

analytic::StiffnessResult evaluate_case_stiffness(const CaseFile& c, const analytic::ModelConstants& constants,
                                                  const geometry::LegState& state) {
  try {
    return analytic::evaluate_stiffness(constants, state);
  } catch (const analytic::StiffnessError& e) {
    // Ca (Eq. 43a) = mu_c ds p / (2 Ksmi), scaled by the actuator projection; Cl = l / (E A);
    // the joints 1/Ksp + 1/Krp: the keys that make each term.
    const auto& p = c.physical;
    const std::string joints =
        c.joint_stiffness_file.empty()
            ? fmt::format("s_joint_stiffness_n_per_m = {:g}, r_joint_stiffness_n_per_m = {:g}",
                          p.s_joint_stiffness_n_per_m, p.r_joint_stiffness_n_per_m)
            : fmt::format("Ksp = {:g} N/m and Krp = {:g} N/m from joint_stiffness_file {}", p.s_joint_stiffness_n_per_m,
                          p.r_joint_stiffness_n_per_m, c.joint_stiffness_file);
    throw core::Error(
        core::ErrorKind::numerical,
        fmt::format("{}: [physical]: {}; the drive term Ca = screw_friction_coefficient x screw_pitch_diameter_mm x "
                    "screw_lead_mm / (2 servo_torsional_stiffness_n_m_per_rad) = {:g} x {:g} mm x {:g} mm / (2 x {:g}) "
                    "= {:.6g} m/N times the actuator projection; the link term from youngs_modulus_pa = {:g} and "
                    "link_outer_diameter_mm = {:g}, link_inner_diameter_mm = {:g}; the joints from {} ([analytic] "
                    "model = \"{}\")",
                    c.path, e.what(), p.screw_friction_coefficient, p.screw_pitch_diameter_m * 1e3,
                    p.screw_lead_m * 1e3, p.servo_torsional_stiffness_n_m_per_rad, constants.drive_compliance_m_per_n,
                    p.youngs_modulus_pa, p.link_outer_diameter_m * 1e3, p.link_inner_diameter_m * 1e3, joints,
                    analytic::to_string(constants.options.model)));
  }
}

}  // namespace pkm::casefile
