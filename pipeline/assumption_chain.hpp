#pragma once
// The chain of models from the paper's virtual-work model to the physical FE beam model,
// each step changing one assumption, all in one convention: it shows which assumption
// moves which entry of the 6x6 stiffness.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "casefile/case_file.hpp"
#include "geometry/pose.hpp"

namespace pkm::pipeline {

struct ChainStep {
  std::string label;                      ///< short name, e.g. "paper", "fe_beam_timoshenko"
  std::string assumption;                 ///< what this step changes relative to its base
  std::string relative_to;                ///< the base step's label; empty: the step before
  Eigen::Matrix<double, 6, 6> stiffness;  ///< in the case's [analytic] convention
};

/// paper -> paper without the 1/(k.s1) row scaling of Eq. 36 -> consistent (drive mapped
/// as (k.s1)^2 C) -> FE beam, Euler-Bernoulli, springs along the link (the consistent
/// model's mechanics) -> FE Timoshenko (shear) -> FE Timoshenko with joint springs in every
/// coupled direction -> (when the case's [fe] discretisation is solid_reduced) the same leg with
/// its links as the [fe] solids, condensed into superelements -> (when the case's [fe]
/// joint_springs is bonded_solids or contact_tangent_solids, from the Timoshenko beam leg with all springs) the same
/// with Ksp and Krp the bonded joint solids' along-link values -> FE Timoshenko with the joints as their bonded solids
/// -> the consistent model fed with the joint solids -> (when joint_springs is contact_tangent_solids, from the bonded
/// joint solids' leg) the joints as their contact tangents -> the consistent model fed them. Uses the case's
/// [physical], [analytic] (reference point, homogenisation, section) and [fe] (elements, Poisson ratio).
[[nodiscard]] std::vector<ChainStep> assumption_chain(const casefile::CaseFile& c, const geometry::LegState& state);

}  // namespace pkm::pipeline
