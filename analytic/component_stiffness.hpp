#pragma once
// Component compliances and stiffnesses of one PRS limb (Tian et al. 2019, Eqs. 38-43).
#include "analytic/model_options.hpp"
#include "analytic/physical_parameters.hpp"

namespace pkm::analytic {

/// The joints' compliance in series with the constraint spring Kc of a limb (the link loaded at
/// Si along s2, across the limb plane): zero in the paper, whose joints are rigid there. With
/// it, Kc = (l^3/(3 E Iz) + translation + l^2 tilt - 2 l coupling)^-1, where for a force F
/// along s2 at Si the R joint sees F and the moment -l F about s2 x k:
///   translation = C_S(s2, s2) + C_R(s2, s2), the S and R joints' compliances along s2;
///   tilt = C_R(theta, theta), the R joint's about s2 x k (the cantilever's clamp);
///   coupling = C_R(s2, theta), the R joint's force-tilt coupling.
/// The pipeline sets it from the joint solids (pipeline/joint_solids.hpp); the sensitivity's
/// closed forms assume it zero.
struct ConstraintJointCompliance {
  double translation_m_per_n = 0.0;
  double coupling_per_n = 0.0;
  double tilt_rad_per_n_m = 0.0;
  [[nodiscard]] bool any() const noexcept {
    return translation_m_per_n != 0.0 || coupling_per_n != 0.0 || tilt_rad_per_n_m != 0.0;
  }
};

/// The model's resolved constants: section, drive compliance, length scale and a. Built
/// once from the parameters and options (resolve_constants validates both), then used by
/// every pose evaluation.
struct ModelConstants {
  ModelOptions options;
  double youngs_modulus_pa = 0.0;
  double link_area_m2 = 0.0;              ///< A: Table 2 or the exact tube
  double link_bending_inertia_m4 = 0.0;   ///< Iz: Table 2 or the exact tube
  double drive_compliance_m_per_n = 0.0;  ///< C = mu_c ds p / (2 Ksm), Eqs. 38-40, along s1
  double joint_compliance_m_per_n = 0.0;  ///< 1/Ksp + 1/Krp, along the link
  double s_joint_stiffness_n_per_m = 0.0;
  double r_joint_stiffness_n_per_m = 0.0;
  double length_scale = 1.0;                    ///< 1 (si) or 1000 (millimetre_lengths)
  double characteristic_length_m = 0.0;         ///< a of Eq. 37 (in metres, before length_scale)
  ConstraintJointCompliance constraint_joints;  ///< zero (rigid) unless set after resolve_constants
};

/// Validates `physical` and `options`, selects A and Iz, computes C, and sets a (the
/// platform side when options.characteristic_length_m is 0). Throws OptionsError.
[[nodiscard]] ModelConstants resolve_constants(const PhysicalParameters& physical, const ModelOptions& options,
                                               double platform_side_m);

/// Eq. 42: the link's axial compliance Cl = l / (A E), m/N (l scaled by length_scale).
[[nodiscard]] double link_axial_compliance(const ModelConstants& c, double link_length_m) noexcept;

/// Eq. 43b: the constraint stiffness Kc = 3 E Iz / l^3 (a cantilever from the R joint
/// loaded at Si across the limb plane), N/m; in series with c.constraint_joints when set.
[[nodiscard]] double constraint_stiffness(const ModelConstants& c, double link_length_m) noexcept;

/// Eq. 40 as the paper's model uses it: Ca = (k.s1) C under drive_compliance_sign
/// (signed, |k.s1| C, or 0). The paper calls it the compliance "in the direction of the link".
[[nodiscard]] double paper_drive_compliance(const ModelConstants& c, double actuator_projection) noexcept;

/// Eq. 43a under actuation_combination: series (Ca + Cl + 1/Ksp + 1/Krp)^-1, or parallel
/// 1/Ca + 1/Cl + Ksp + Krp (a zero Ca counts as a rigid drive there). Throws StiffnessError
/// (naming the limb and the terms) if the series compliance is not positive.
[[nodiscard]] double paper_actuation_stiffness(const ModelConstants& c, double link_length_m,
                                               double actuator_projection, int limb);

/// The consistent model's axial stiffness along the link: the drive (compliance C along s1)
/// seen through the link as (k.s1)^2 C, the link l/(AE) and the joints, in series:
///   k_a = ((k.s1)^2 C + l/(AE) + 1/Ksp + 1/Krp)^-1   (always positive).
/// Derivation: a link force F along k loads the slider with F (k.s1); the slider yields
/// F (k.s1) C along s1, which moves Si by (k.s1) times that along k (rigid-link kinematics).
[[nodiscard]] double consistent_actuation_stiffness(const ModelConstants& c, double link_length_m,
                                                    double actuator_projection) noexcept;

}  // namespace pkm::analytic
