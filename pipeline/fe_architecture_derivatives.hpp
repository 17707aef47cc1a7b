#pragma once
// What the FE legs' derivatives with respect to the architecture (a, l1, l, L, b, D0) share:
// the pose's tangent for each input (at fixed q, or at fixed strokes), the leg's state at the
// input moved (the inverse kinematics solved again), and the derivatives put in the case's
// convention with the derivative of the homogenisation's a. The beam leg and the reduced solid
// leg differ only in how they build the moved leg (pipeline/fe_beam_sensitivity.hpp,
// pipeline/fe_solid_sensitivity.hpp).
#include <array>
#include <functional>

#include "analytic/stiffness_matrix.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics_tangent.hpp"
#include "pipeline/fe_beam_sensitivity.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::pipeline {

/// One architecture input at the evaluated state: its value p, the pose's change dq per unit of
/// p (zero at fixed q) and the state's tangent.
struct ArchitectureChange {
  sensitivity::Input input;
  double p = 0.0;
  std::array<double, 3> dq{};
  geometry::LegStateTangent tangent;
};

/// Calls `derivative(change)` for each architecture input that moves something the FE leg holds
/// (a joint, a link length, the reference point of `reference`) and stores its dK_ref/dp
/// (physical, frame O) in dk; sets dk to zero for the others (D0, the other configuration's
/// link, b about o1 or O).
void differentiate_architecture(const sensitivity::InputValues& inputs, const geometry::LegState& state,
                                analytic::ReferencePoint reference, sensitivity::PoseHold hold,
                                const std::function<core::Matrix6(const ArchitectureChange&)>& derivative,
                                std::array<core::Matrix6, sensitivity::kInputCount>& dk);

/// The leg's state with the change's input at p + s and q at q + s dq.
[[nodiscard]] geometry::LegState moved_state(const sensitivity::InputValues& inputs, const geometry::LegState& state,
                                             const ArchitectureChange& change, double s);

/// K and every dK/dp (physical) homogenised as `convention` says, with the derivative of the
/// homogenisation's a added where a is the platform side (c.analytic.characteristic_length_m = 0).
[[nodiscard]] FeLegDerivatives in_case_convention(const casefile::CaseFile& c, const analytic::StiffnessMatrix& k,
                                                  const std::array<core::Matrix6, sensitivity::kInputCount>& dk,
                                                  const analytic::StiffnessMatrix& convention);

}  // namespace pkm::pipeline
