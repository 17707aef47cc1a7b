#include "pipeline/leg_evaluation.hpp"

#include <fmt/format.h>

#include <chrono>

#include "analytic/component_stiffness.hpp"
#include "casefile/case_error.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/leg_reduced_model.hpp"
#include "pipeline/joint_solids.hpp"
#include "pipeline/sampled_link_bodies.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {

mesh::LegFeProperties fe_properties(const casefile::CaseFile& c) {
  // The drive compliance C along s1 is the analytic model's (one formula, Eqs. 38-40).
  const auto constants = analytic::resolve_constants(
      c.physical, analytic::default_options(analytic::ModelKind::consistent), c.mechanism.platform_side_m);
  mesh::LegFeProperties p;
  p.youngs_modulus_pa = c.physical.youngs_modulus_pa;
  p.poisson_ratio = c.fe.poisson_ratio;
  p.tube_outer_diameter_m = c.physical.link_outer_diameter_m;
  p.tube_inner_diameter_m = c.physical.link_inner_diameter_m;
  p.s_joint_stiffness_n_per_m = c.physical.s_joint_stiffness_n_per_m;
  p.r_joint_stiffness_n_per_m = c.physical.r_joint_stiffness_n_per_m;
  p.drive_stiffness_n_per_m = 1.0 / constants.drive_compliance_m_per_n;
  return p;
}

mesh::LegFeProperties leg_properties(const casefile::CaseFile& c, const casefile::FeSpec& fe) {
  mesh::LegFeProperties props = fe_properties(c);
  props.poisson_ratio = fe.poisson_ratio;
  if (mesh::uses_joint_matrices(fe.joint_springs)) set_joint_solids(c, fe.joint_springs, props);
  return props;
}

mesh::LegBeamOptions beam_options(const casefile::FeSpec& fe, const Eigen::Vector3d& reference_point_m) {
  mesh::LegBeamOptions o;
  o.theory = fe.beam_theory;
  o.elements_per_link = fe.elements_per_link;
  o.joint_springs = fe.joint_springs;
  o.reference_point_m = reference_point_m;
  return o;
}

mesh::LegSolidOptions solid_options(const casefile::FeSpec& fe, const Eigen::Vector3d& reference_point_m) {
  mesh::LegSolidOptions o = fe.solid;
  o.joint_springs = fe.joint_springs;
  o.reference_point_m = reference_point_m;
  return o;
}

std::unique_ptr<FeEvaluation> evaluate_fe(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                          const geometry::LegState& state, const analytic::StiffnessMatrix& convention,
                                          std::ostream* log, LinkBodies links) {
  const Eigen::Vector3d& reference_point_m = convention.reference_point_m;
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& what) {
    if (log == nullptr) return;
    const double s = core::seconds_since(t0);
    *log << fmt::format("fe: {:7.1f} s  {}\n", s, what) << std::flush;
  };
  auto r = std::make_unique<FeEvaluation>();
  if (fe.joint_springs == mesh::JointRepresentation::bonded_solids)
    say("joint solids: the [joints] S and R solids as superelements (built once, then cached)");
  if (fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids)
    say("joint solids: the [joints] S and R solids' contact tangents at the preload (computed once per process)");
  const mesh::LegFeProperties props = leg_properties(c, fe);
  fem::AnalysisOptions analysis_options;
  if (fe.discretisation == casefile::FeDiscretisation::beam) {
    r->leg = mesh::build_leg_beam_model(state, props, beam_options(fe, reference_point_m));
    // A beam leg has a few hundred DOFs: the simplicial factorization avoids the supernodal
    // one's BLAS calls and thread start-up, which dominate at this size.
    analysis_options.solver.backend = fem::SolverBackend::CholmodSimplicial;
  } else if (fe.discretisation == casefile::FeDiscretisation::solid_reduced) {
    const mesh::LegSolidOptions o = solid_options(fe, reference_point_m);
    r->leg = links == LinkBodies::store
                 ? mesh::build_leg_reduced_model(state, props, o, superelement_cache())
                 : mesh::build_leg_reduced_model(state, props, o, [](std::size_t, const mesh::LinkBody& body) {
                     return sampled_link_superelement(body);
                   });
    analysis_options.solver.backend = fem::SolverBackend::CholmodSimplicial;
  } else {
    const mesh::LegSolidOptions o = solid_options(fe, reference_point_m);
    say(fmt::format("meshing the solid leg with Gmsh ({}, element size {:.3g} mm)",
                    o.element == fem::SolidType::Tet10 ? "tet10" : "hex20", o.element_size_m * 1e3));
    r->leg = mesh::build_leg_solid_model(state, props, o);
  }
  say(fmt::format("model: {} nodes, {} solid, {} beam and {} superelements; assembling and factorizing (CHOLMOD)",
                  r->leg.model.num_nodes(), r->leg.model.solids().size(), r->leg.model.beams().size(),
                  r->leg.model.superelements().size()));
  r->analysis = std::make_unique<fem::StaticAnalysis>(r->leg.model, analysis_options);
  say(fmt::format("factorized, {} DOFs; solving the six unit load cases", r->analysis->dofs().size()));
  std::vector<fem::LoadCase> cases(6);
  const std::array<const char*, 6> names{"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (int j = 0; j < 6; ++j) {
    core::Vector6 w = core::Vector6::Zero();
    w[j] = 1.0;
    cases[static_cast<std::size_t>(j)] = {names[static_cast<std::size_t>(j)], {{r->leg.reference_node, w}}};
  }
  r->unit_loads = r->analysis->solve(cases);
  r->condensation = r->analysis->condense(r->leg.reference_node);
  r->stiffness = analytic::in_convention_of(r->condensation.stiffness, convention);
  r->seconds = core::seconds_since(t0);
  say("solved and condensed to the 6x6 stiffness at the reference node");
  return r;
}

std::unique_ptr<FeEvaluation> evaluate_case_fe(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                               const geometry::LegState& state,
                                               const analytic::StiffnessMatrix& convention, std::ostream* log) {
  try {
    return evaluate_fe(c, fe, state, convention, log);
  } catch (const mesh::GmshError& e) {
    if (e.kind() != core::ErrorKind::input) throw;
    const std::string keys = fe.solid.element == fem::SolidType::Tet10
                                 ? fmt::format("element_size_mm = {:g}", fe.solid.element_size_m * 1e3)
                                 : "the hex20 divisions (" + casefile::describe(fe) + ")";
    throw casefile::CaseError(fmt::format("{}: [fe] {}: {}", c.path, keys, e.what()));
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::numerical) throw;
    const auto props = fe_properties(c);
    throw core::Error(core::ErrorKind::numerical,
                      fmt::format("{}: the FE model of this case cannot be solved: {}; it is built from [physical] "
                                  "youngs_modulus_pa = {:g}, the drive stiffness {:.6g} N/m (servo and screw keys), "
                                  "s_joint_stiffness_n_per_m = {:g}, r_joint_stiffness_n_per_m = {:g}",
                                  c.path, e.what(), props.youngs_modulus_pa, props.drive_stiffness_n_per_m,
                                  c.physical.s_joint_stiffness_n_per_m, c.physical.r_joint_stiffness_n_per_m));
  }
}

}  // namespace pkm::pipeline
