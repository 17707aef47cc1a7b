#include "sensitivity/fe_leg_geometric_derivative.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "fem/beam3d.hpp"
#include "fem/constraints.hpp"
#include "fem/element_loop.hpp"
#include "fem/spring6.hpp"
#include "sensitivity/detail/element_rows.hpp"

namespace pkm::sensitivity {

namespace {

[[noreturn]] void refuse(const std::string& why) {
  throw core::Error(core::ErrorKind::internal, "FE sensitivity to the architecture: " + why);
}

using detail::element_rows;

template <std::size_t N>
std::array<std::int64_t, N> element_dofs(const fem::DofMap& d, fem::NodeId a, fem::NodeId b) {
  std::array<std::int64_t, N> out{};
  for (int c = 0; c < 6; ++c) {
    out[static_cast<std::size_t>(c)] = d.dof(a, c);
    if constexpr (N == 12) out[static_cast<std::size_t>(6 + c)] = d.dof(b, c);
  }
  return out;
}

// U^T (K(+h) - K(-h)) U summed element by element: each element's matrices are differenced
// before they meet U, so the rounding is that of the element matrices (eps |K_e|), not that of
// the element forces K_e U_e of nearly rigid motions.
core::Matrix6 element_difference(const fem::Model& plus, const fem::Model& minus, const fem::DofMap& d,
                                 const Eigen::MatrixXd& u) {
  core::Matrix6 g = core::Matrix6::Zero();
  for (std::size_t e = 0; e < plus.beams().size(); ++e) {
    const fem::BeamElement& bp = plus.beams()[e];
    const fem::BeamElement& bm = minus.beams()[e];
    const fem::Mat12 dk = fem::beam_global_stiffness(plus.node(bp.a).position, plus.node(bp.b).position, bp.orientation,
                                                     bp.material, bp.section, bp.theory) -
                          fem::beam_global_stiffness(minus.node(bm.a).position, minus.node(bm.b).position,
                                                     bm.orientation, bm.material, bm.section, bm.theory);
    const auto ue = element_rows(u, element_dofs<12>(d, bp.a, bp.b));
    g.noalias() += ue.transpose() * dk * ue;
  }
  for (std::size_t e = 0; e < plus.springs().size(); ++e) {
    const fem::SpringElement& sp = plus.springs()[e];
    const fem::SpringElement& sm = minus.springs()[e];
    if (sp.b == fem::SpringElement::kGround) {
      const core::Matrix6 dk = fem::spring_ground_stiffness(sp.local_stiffness, sp.frame) -
                               fem::spring_ground_stiffness(sm.local_stiffness, sm.frame);
      const auto ue = element_rows(u, element_dofs<6>(d, sp.a, sp.a));
      g.noalias() += ue.transpose() * dk * ue;
    } else {
      const fem::Mat12 dk = fem::spring_pair_stiffness(sp.local_stiffness, sp.frame) -
                            fem::spring_pair_stiffness(sm.local_stiffness, sm.frame);
      const auto ue = element_rows(u, element_dofs<12>(d, sp.a, sp.b));
      g.noalias() += ue.transpose() * dk * ue;
    }
  }
  for (std::size_t e = 0; e < plus.superelements().size(); ++e) {
    const fem::SuperelementInstance& sp = plus.superelements()[e];
    const fem::SuperelementInstance& sm = minus.superelements()[e];
    if (sp.body->stiffness != sm.body->stiffness || sp.nodes != sm.nodes) {
      refuse(fmt::format("superelement {} differs in its body frame between the models at p -/+ h", sp.body->name));
    }
    const Eigen::MatrixXd dk = fem::superelement_global_stiffness(sp) - fem::superelement_global_stiffness(sm);
    Eigen::MatrixXd ue(dk.rows(), u.cols());
    Eigen::Index row = 0;
    for (const fem::NodeId n : sp.nodes)
      for (int c = 0; c < d.num_dofs(n); ++c) ue.row(row++) = u.row(d.dof(n, c));
    g.noalias() += ue.transpose() * dk * ue;
  }
  return g;
}

// (T(+h) - T(-h)) U_r, the coefficients differenced row by row (the structures are equal).
Eigen::MatrixXd transformation_difference(const fem::ConstraintTransformation& plus,
                                          const fem::ConstraintTransformation& minus,
                                          const Eigen::MatrixXd& u_reduced) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(plus.num_full(), u_reduced.cols());
  for (std::int64_t i = 0; i < plus.num_full(); ++i) {
    const auto cols = plus.columns(i);
    const auto cp = plus.coefficients(i), cm = minus.coefficients(i);
    for (std::size_t j = 0; j < cols.size(); ++j) {
      const double dc = cp[j] - cm[j];
      if (dc != 0.0) out.row(i) += dc * u_reduced.row(cols[j]);
    }
  }
  return out;
}

}  // namespace

core::Matrix6 fe_leg_geometric_derivative(const fem::StaticAnalysis& analysis, const fem::StaticSolution& unit_loads,
                                          const core::Matrix6& stiffness, double p,
                                          const std::function<mesh::LegFeModel(double)>& model_at) {
  const fem::ConstraintTransformation& t = analysis.transformation();
  // The fields of the six unit twists at the reference node, U K_ref (and their constraint
  // forces R K_ref): dK_ref = -K dC K is summed from them directly, so each element's term is
  // of the size of its share of K_ref, and the differences' rounding is not multiplied by
  // cond(K_ref)^2 as it would be in -K (dC) K.
  const Eigen::MatrixXd u = unit_loads.displacements * stiffness;
  const Eigen::MatrixXd r = -unit_loads.reactions * stiffness;  // R = F - K U, the constraint forces
  Eigen::MatrixXd u_reduced(t.num_reduced(), u.cols());
  for (std::int64_t i = 0; i < t.num_reduced(); ++i) u_reduced.row(i) = u.row(t.full_of_reduced(i));

  const double h = kGeometricRelativeStep * std::abs(p);
  const mesh::LegFeModel plus = model_at(h), minus = model_at(-h);
  const fem::DofMap dofs(plus.model), dofs_minus(minus.model);
  const fem::ConstraintTransformation tp(plus.model, dofs), tm(minus.model, dofs_minus);
  for (const auto* x : {&tp, &tm}) {
    if (x->num_full() != t.num_full() || !x->same_structure(t) ||
        plus.model.beams().size() != minus.model.beams().size() ||
        plus.model.springs().size() != minus.model.springs().size() ||
        plus.model.superelements().size() != minus.model.superelements().size()) {
      refuse(fmt::format("a model at p -/+ h has {} DOFs or another constraint structure than at p ({} DOFs)",
                         x->num_full(), t.num_full()));
    }
  }
  const double w = 1.0 / (2.0 * h);
  const core::Matrix6 ut_dk_u = w * element_difference(plus.model, minus.model, dofs, u);
  const Eigen::MatrixXd d_tu = w * transformation_difference(tp, tm, u_reduced);
  const core::Matrix6 rt_dtu = r.transpose() * d_tu;
  const core::Matrix6 dk = ut_dk_u - rt_dtu - rt_dtu.transpose();  // = -K_ref dC K_ref
  return 0.5 * (dk + dk.transpose());
}

}  // namespace pkm::sensitivity
