#pragma once
// The FE legs' derivatives with respect to the joint solids' own inputs (their parts' materials
// and their dimensions), when the leg's joints are the matrices of the case's [joints] solids:
// `bonded_solids` condensed from them (sensitivity/joint_solid_derivatives.hpp: materials and
// dimensions), or their `contact_tangent_solids` (joints/contact_tangent_derivatives.hpp: the
// materials and the dimensions, on the frozen active set with the pairing and the penalty held).
#include <vector>

#include "analytic/stiffness_matrix.hpp"
#include "casefile/case_file.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "sensitivity/model_sensitivity.hpp"

namespace pkm::pipeline {

/// Whether an FE leg evaluated for `c` with `fe` has joints whose inputs are differentiated:
/// [fe] joint_springs = "bonded_solids" or "contact_tangent_solids" with the joints formed from
/// [joints] (not read from the joint stiffness file).
[[nodiscard]] bool differentiates_joint_solids(const casefile::CaseFile& c, const casefile::FeSpec& fe) noexcept;

/// For each input of the S joint's solid, then of the R joint's: dK/dp of the leg `ev`
/// (evaluated for `c` with `fe`) homogenised as `stiffness` (K in its convention, whose
/// responses are `responses`) says, and the responses' derivatives and elasticities. Empty when
/// !differentiates_joint_solids(c, fe).
[[nodiscard]] std::vector<sensitivity::JointInputSensitivity> fe_joint_input_sensitivities(
    const casefile::CaseFile& c, const casefile::FeSpec& fe, const FeEvaluation& ev,
    const analytic::StiffnessMatrix& stiffness, const std::vector<sensitivity::Response>& responses);

}  // namespace pkm::pipeline
