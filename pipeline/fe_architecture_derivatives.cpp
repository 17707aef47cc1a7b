#include "pipeline/fe_architecture_derivatives.hpp"

#include "core/assert.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::pipeline {

namespace {

// Whether the architecture change moves anything the FE leg holds: a joint, a link length, the
// reference point. D0, the other configuration's link and (about o1 or O) b move nothing.
bool moves_the_leg(const geometry::LegStateTangent& t, analytic::ReferencePoint reference) {
  for (const auto& df : t.limbs) {
    if (!df.s_joint_centre.isZero(0.0) || df.link_length_m != 0.0) return true;
  }
  switch (reference) {
    case analytic::ReferencePoint::origin:
      return false;
    case analytic::ReferencePoint::platform_centre:
      return !t.platform_centre.isZero(0.0);
    case analytic::ReferencePoint::end_link_tip:
      return !t.end_link_tip.isZero(0.0);
  }
  return true;
}

// d/da of H K H (H = diag(I, s I)) for a change of a alone: (ds/s) (E K + K E), E = diag(0, I).
core::Matrix6 homogenisation_derivative(const core::Matrix6& k_homogenised, analytic::Homogenisation h, double a) {
  const double rate = h == analytic::Homogenisation::divide     ? -1.0 / a
                      : h == analytic::Homogenisation::multiply ? 1.0 / a
                                                                : 0.0;
  core::Matrix6 e = core::Matrix6::Zero();
  e.bottomRightCorner<3, 3>().setIdentity();
  return rate * (e * k_homogenised + k_homogenised * e);
}

}  // namespace

void differentiate_architecture(const sensitivity::InputValues& inputs, const geometry::LegState& state,
                                analytic::ReferencePoint reference, sensitivity::PoseHold hold,
                                const std::function<core::Matrix6(const ArchitectureChange&)>& derivative,
                                std::array<core::Matrix6, sensitivity::kInputCount>& dk) {
  using sensitivity::Input;
  for (int k = sensitivity::index(sensitivity::kFirstGeometricInput); k < sensitivity::kInputCount; ++k) {
    ArchitectureChange change;
    change.input = static_cast<Input>(k);
    const auto dp = sensitivity::geometric_direction(change.input);
    change.dq = hold == sensitivity::PoseHold::strokes ? geometry::fixed_stroke_pose_change(state, dp)
                                                       : std::array<double, 3>{};
    change.tangent = geometry::inverse_kinematics_tangent(state, dp, change.dq);
    change.p = sensitivity::value(inputs, change.input);
    dk[static_cast<std::size_t>(k)] =
        moves_the_leg(change.tangent, reference) ? derivative(change) : core::Matrix6::Zero().eval();
  }
}

geometry::LegState moved_state(const sensitivity::InputValues& inputs, const geometry::LegState& state,
                               const ArchitectureChange& change, double s) {
  sensitivity::InputValues v = inputs;
  sensitivity::set_value(v, change.input, change.p + s);
  geometry::PoseCoordinates q = state.coordinates;
  for (std::size_t j = 0; j < 3; ++j) q.q[j] += s * change.dq[j];
  return geometry::inverse_kinematics(v.mechanism, q);
}

FeLegDerivatives in_case_convention(const casefile::CaseFile& c, const analytic::StiffnessMatrix& k,
                                    const std::array<core::Matrix6, sensitivity::kInputCount>& dk,
                                    const analytic::StiffnessMatrix& convention) {
  PKM_ASSERT(analytic::same_convention(k, convention), "the FE leg was evaluated in another convention");
  FeLegDerivatives out;
  const double a = convention.characteristic_length_m;
  out.stiffness = k;
  for (std::size_t i = 0; i < out.dk.size(); ++i) out.dk[i] = analytic::homogenise(dk[i], convention.homogenisation, a);
  if (!(c.analytic.characteristic_length_m > 0.0)) {
    out.dk[static_cast<std::size_t>(sensitivity::index(sensitivity::Input::platform_side))] +=
        homogenisation_derivative(out.stiffness.k, convention.homogenisation, a);
  }
  return out;
}

}  // namespace pkm::pipeline
