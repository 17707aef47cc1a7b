#include "pipeline/assumption_chain.hpp"

#include <fmt/format.h>
#include "analytic/stiffness_model.hpp"

#include "pipeline/joint_solids.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace pkm::pipeline {

std::vector<ChainStep> assumption_chain(const casefile::CaseFile& c, const geometry::LegState& state) {
  std::vector<ChainStep> chain;
  auto analytic_step = [&](analytic::ModelOptions o, std::string label, std::string assumption) {
    const auto constants = analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m);
    const auto r = analytic::evaluate_stiffness(constants, state);
    chain.push_back({std::move(label), std::move(assumption), {}, r.stiffness.k});
    return r.stiffness;
  };
  analytic::ModelOptions paper = c.analytic;
  paper.model = analytic::ModelKind::paper;
  const auto convention = analytic_step(paper, "paper", "the paper's model, Eqs. 27-43, as printed");
  analytic::ModelOptions unscaled = paper;
  unscaled.actuation_row_scaling = analytic::ActuationRowScaling::none;
  analytic_step(unscaled, "paper_unscaled_rows",
                "Ja rows not divided by k.s1 (Eq. 36): the actuation acts as a spring along the link");
  analytic_step(analytic::consistent_counterpart(c.analytic), "consistent",
                "drive compliance mapped onto the link as (k.s1)^2 C instead of (k.s1) C (Eq. 40): the "
                "self-consistent model");

  // An FE step of case `k` (the case itself, or it with other [physical] values).
  auto fe_step_of = [&](const casefile::CaseFile& k, casefile::FeSpec spec, std::string label, std::string assumption,
                        std::string relative_to = {}) {
    chain.push_back({std::move(label), std::move(assumption), std::move(relative_to),
                     evaluate_fe(k, spec, state, convention)->stiffness.k});
  };
  auto fe_step = [&](casefile::FeSpec spec, std::string label, std::string assumption, std::string relative_to = {}) {
    fe_step_of(c, std::move(spec), std::move(label), std::move(assumption), std::move(relative_to));
  };
  casefile::FeSpec spec = c.fe;
  spec.discretisation = casefile::FeDiscretisation::beam;
  spec.joint_springs = mesh::JointRepresentation::along_link;
  spec.beam_theory = fem::BeamTheory::EulerBernoulli;
  fe_step(spec, "fe_beam_euler_bernoulli",
          "FE beam model, Euler-Bernoulli links, joint springs along the link: the same mechanics as the "
          "consistent model, solved by FE (differences are discretisation or a bug)");
  spec.beam_theory = fem::BeamTheory::Timoshenko;
  fe_step(spec, "fe_beam_timoshenko", "Timoshenko links: shear deformation softens the link bending (Kc)");
  spec.joint_springs = mesh::JointRepresentation::all_coupled;
  fe_step(spec, "fe_beam_timoshenko_all_springs",
          "joint compliance in every coupled translation, not only along the link: Ksp and Krp also act in "
          "series with the bending (constraint) spring");
  const std::string beam_leg = chain.back().label;
  // The joint steps below change the beam leg; after the solid step they name it as their base.
  std::string joints_base;
  if (c.fe.discretisation == casefile::FeDiscretisation::solid_reduced) {
    casefile::FeSpec solid = spec;
    solid.discretisation = casefile::FeDiscretisation::solid_reduced;
    fe_step(solid, "fe_solid_reduced_all_springs",
            fmt::format("the links as solids ({}) condensed into superelements instead of Timoshenko beams, the same "
                        "springs: the tube's own shear and section warping, the rigid or distributing end faces",
                        casefile::describe(solid)));
    joints_base = beam_leg;
  }
  if (c.fe.joint_springs == mesh::JointRepresentation::bonded_solids) {
    const JointSolids joints = case_joint_solids(c);
    casefile::CaseFile extracted = c;
    extracted.physical.s_joint_stiffness_n_per_m = joints.s_along_link_n_per_m();
    extracted.physical.r_joint_stiffness_n_per_m = joints.r_along_link_n_per_m();
    fe_step_of(extracted, spec, "fe_beam_timoshenko_joint_solid_springs",
               fmt::format("the same springs in every coupled translation with Ksp = {:.4g} and Krp = {:.4g} N/m: the "
                           "bonded joint solids' along-link values (what `pkmfem joints` extracts), not [physical]'s",
                           joints.s_along_link_n_per_m(), joints.r_along_link_n_per_m()),
               joints_base);
    spec.joint_springs = mesh::JointRepresentation::bonded_solids;
    const std::string source = c.fe.joint_matrices == casefile::JointMatrixSource::joint_stiffness_file
                                   ? "the [matrices] of " + c.joint_stiffness_file
                                   : std::string("[joints]");
    fe_step(spec, "fe_beam_timoshenko_bonded_joint_solids",
            fmt::format("the joints as their bonded solids ({}): the full stiffness in every constrained direction "
                        "with its couplings, the R joint's tilts (the links' bending clamp) compliant, instead of "
                        "isotropic translational springs and rigid tilts",
                        source));
    const auto fed = consistent_with_joint_solids(c, joints);
    const auto scalar = analytic::evaluate_stiffness(fed, state);
    chain.push_back({"consistent_joint_solids",
                     fmt::format("back to the consistent model, fed the joint solids: Ksp and Krp their along-link "
                                 "values, Kc in series with their compliance across the limb plane (translations "
                                 "{:.4g} m/N, the R joint's tilt clamp {:.4g} rad/(N m), its force-tilt coupling "
                                 "{:.4g} 1/N): what a scalar model keeps of the joint solids",
                                 fed.constraint_joints.translation_m_per_n, fed.constraint_joints.tilt_rad_per_n_m,
                                 fed.constraint_joints.coupling_per_n),
                     {},
                     scalar.stiffness.k});
  }
  return chain;
}

}  // namespace pkm::pipeline
