#pragma once
// Physical parameters of the leg (Tian et al. 2019, Table 2), in SI units.
namespace pkm::analytic {

/// Table 2 in SI. The printed units of Ksp and Krp ("N m") are read as N/m: they enter
/// Eq. 43a in series with the link's axial compliance l/(AE) (m/N), so they must be
/// stiffnesses along the link (docs/analytic.md, "Units").
struct PhysicalParameters {
  double youngs_modulus_pa = 2.03e11;         ///< E
  double link_area_m2 = 4.005e-5;             ///< A as printed (rounded)
  double link_bending_inertia_m4 = 3.73e-10;  ///< Iz as printed ("polar moment"; used as bending I)
  double link_outer_diameter_m = 0.010;       ///< the 10/7 mm tube that A and Iz round
  double link_inner_diameter_m = 0.007;
  double s_joint_stiffness_n_per_m = 2.5e8;               ///< Ksp
  double r_joint_stiffness_n_per_m = 0.8e8;               ///< Krp
  double servo_torsional_stiffness_n_m_per_rad = 1.45e6;  ///< Ksmi (same for every limb)
  double screw_friction_coefficient = 0.25;               ///< mu_c
  double screw_pitch_diameter_m = 0.020;                  ///< ds
  double screw_lead_m = 0.005;                            ///< p
};

/// Table 2 of the paper.
[[nodiscard]] inline PhysicalParameters tian2019_physical() noexcept {
  return {};
}

/// Area and second moment of area of the tube (outer D, inner d): pi (D^2 - d^2)/4 and
/// pi (D^4 - d^4)/64. For 10/7 mm: 4.0055e-5 m^2 and 3.7302e-10 m^4.
struct TubeSection {
  double area_m2;
  double bending_inertia_m4;
};
[[nodiscard]] TubeSection tube_section(double outer_diameter_m, double inner_diameter_m) noexcept;

/// Throws OptionsError naming the first parameter that is not finite and positive (or an
/// inner diameter not below the outer one).
void validate(const PhysicalParameters& p);

}  // namespace pkm::analytic
