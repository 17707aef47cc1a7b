#pragma once
// The analytic stiffness of a case, with failures named in the case's own terms: a model that
// cannot be evaluated with the case's inputs (analytic::StiffnessError: a series compliance
// that is not positive, a singular actuation) is a numerical error naming the case file and
// the [physical] keys, with their values, behind the failing terms.
#include "analytic/stiffness_model.hpp"
#include "casefile/case_file.hpp"

namespace pkm::casefile {

/// analytic::evaluate_stiffness(constants, state), rethrowing a StiffnessError as a numerical
/// core::Error "FILE: [physical]: <what failed>; inputs: <keys = values> (Ca = ... m/N)".
[[nodiscard]] analytic::StiffnessResult evaluate_case_stiffness(const CaseFile& c,
                                                                const analytic::ModelConstants& constants,
                                                                const geometry::LegState& state);

}  // namespace pkm::casefile
