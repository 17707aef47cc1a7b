#pragma once
// Direct differentiation of an FE leg's condensed stiffness, the independent check of the
// adjoint: the pseudo-loads F = -dK U of the six unit-load fields solved on the leg's own
// factorization, K_r dU_r = T^T F, and dK_ref = -K_ref dC K_ref with dC the reference node's dU
// (symmetrized).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "casefile/case_file.hpp"
#include "core/matrix6.hpp"
#include "fem/model.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace pkm::sensitivity::testing {

/// The case's FE leg with `discretisation`, built and solved at the case's pose; K physical,
/// about the case's reference point (no homogenisation).
inline std::unique_ptr<pipeline::FeEvaluation> fe_leg_at_case_pose(const casefile::CaseFile& c,
                                                                   casefile::FeDiscretisation discretisation) {
  casefile::FeSpec fe = c.fe;
  fe.discretisation = discretisation;
  return pipeline::evaluate_fe(c, fe, casefile::resolve_state(c), analytic::StiffnessMatrix{});
}

/// dK_ref/dp of `ev` from `pseudo_loads` (full DOFs x 6: -dK/dp times the unit-load fields).
inline core::Matrix6 direct_stiffness_derivative(const pipeline::FeEvaluation& ev,
                                                 const Eigen::MatrixXd& pseudo_loads) {
  const fem::DofMap dofs(ev.leg.model);
  std::vector<fem::LoadCase> cases(6);
  for (int j = 0; j < 6; ++j) {
    for (fem::NodeId n = 0; n < static_cast<fem::NodeId>(ev.leg.model.nodes().size()); ++n) {
      fem::Vector6 load = fem::Vector6::Zero();
      for (int k = 0; k < dofs.num_dofs(n); ++k) load(k) = pseudo_loads(dofs.dof(n, k), j);
      if (!load.isZero(0.0)) cases[static_cast<std::size_t>(j)].loads.push_back({n, load});
    }
  }
  const auto du = ev.analysis->solve(cases);
  core::Matrix6 dc;
  for (int j = 0; j < 6; ++j) dc.col(j) = ev.analysis->displacement(du, ev.leg.reference_node, j);
  const core::Matrix6 direct = -ev.condensation.stiffness * dc * ev.condensation.stiffness;
  return 0.5 * (direct + direct.transpose());
}

}  // namespace pkm::sensitivity::testing
