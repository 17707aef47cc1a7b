#pragma once
// The virtual-work stiffness of the leg at a pose: the paper's model (Eq. 27) and the
// self-consistent variant. See docs/analytic.md for the derivation of both.
#include <array>

#include "analytic/component_stiffness.hpp"
#include "analytic/jacobians.hpp"
#include "analytic/stiffness_matrix.hpp"
#include "geometry/leg_parameters.hpp"
#include "geometry/pose.hpp"

namespace pkm::analytic {

/// One limb's springs and its share of K (in the output convention of the result).
struct LimbStiffness {
  double link_length_m = 0.0;
  double actuator_projection = 0.0;            ///< ki . s1i (negative on this leg)
  double drive_compliance_m_per_n = 0.0;       ///< as the model uses it: paper Ca, consistent (k.s1)^2 C
  double link_axial_compliance_m_per_n = 0.0;  ///< Cl = l/(AE)
  double joint_compliance_m_per_n = 0.0;       ///< 1/Ksp + 1/Krp
  double actuation_stiffness_n_per_m = 0.0;    ///< paper Ka_i (Eq. 43a), consistent k_a
  double constraint_stiffness_n_per_m = 0.0;   ///< Kc_i = 3 E Iz / l^3 (Eq. 43b)
  double actuation_row_scale = 1.0;            ///< 1/(k.s1) (paper, inverse_projection) or 1
  Matrix6 actuation_part = Matrix6::Zero();    ///< Ka_i ja_i^T ja_i (homogenised as K)
  Matrix6 constraint_part = Matrix6::Zero();   ///< Kc_i jc_i^T jc_i
};

struct StiffnessResult {
  StiffnessMatrix stiffness;      ///< K in the options' convention
  Matrix36d actuation_jacobian;   ///< Ja about the reference point, physical (scaled rows if paper)
  Matrix36d constraint_jacobian;  ///< Jc about the reference point, physical
  std::array<LimbStiffness, 3> limbs;
};

/// K at the pose `s` (solved by geometry::inverse_kinematics) for the model in c.options:
///  paper:      K = H (Ja^T Ka Ja + Jc^T Kc Jc) H, Ja with rows w_a/(k.s1) (Eq. 36),
///              Ka from Eq. 43a under the options;
///  consistent: K = H (sum_i k_ai w_ai w_ai^T + sum_i Kc_i w_ci w_ci^T) H, w_ai = [ki; ri x ki],
///              w_ci = [s2i; ri x s2i], ri = Si - P. Exact (linear elasticity, small
///              displacements) for: a rigid platform; ideal S joints at Si; ideal R joints
///              rigid against every rotation but about s2i; sliders rigid across their axis;
///              each link a straight Euler-Bernoulli beam clamped at Bi (axial l/(AE), tip
///              bending l^3/(3 E Iz) along s2i, no shear, no torsion load since the S joint
///              transmits no moment); the joint compliances 1/Ksp + 1/Krp along the link only;
///              the drive a spring of compliance C along s1i; no preload (geometric) stiffness.
/// P is the options' reference point; moments about P. Throws StiffnessError at an actuation
/// singularity (paper model) or for a non-positive Eq. 43a compliance.
[[nodiscard]] StiffnessResult evaluate_stiffness(const ModelConstants& c, const geometry::LegState& s);

/// K only (the hot path of sweeps and the benchmark): the same matrix as
/// evaluate_stiffness(c, s).stiffness.k, without the per-limb breakdown.
[[nodiscard]] Matrix6 stiffness_matrix(const ModelConstants& c, const geometry::LegState& s);

}  // namespace pkm::analytic
