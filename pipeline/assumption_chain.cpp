#include "pipeline/assumption_chain.hpp"

#include <fmt/format.h>
#include "analytic/stiffness_model.hpp"

#include "pipeline/joint_solids.hpp"
#include "pipeline/pose_evaluation.hpp"

namespace pkm::pipeline {

namespace {

// An FE step: the leg it solves and what it changes.
struct FeStep {
  casefile::FeSpec spec;
  std::string label, assumption;
  std::string relative_to;  ///< empty: the step before
};

// The steps' legs at `state`, through evaluate_pose in the paper model's convention (`paper`),
// appended to the chain in order; returns the pose's analytic (paper) stiffness.
analytic::StiffnessResult append_fe_steps(std::vector<ChainStep>& chain, const casefile::CaseFile& c,
                                          const geometry::LegState& state, const analytic::ModelOptions& paper,
                                          std::vector<FeStep> steps) {
  PoseModels models{paper, {}};
  for (const auto& st : steps) models.fe.push_back(st.spec);
  PoseEvaluation pose = evaluate_pose(c, state, models);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    chain.push_back({std::move(steps[i].label), std::move(steps[i].assumption), std::move(steps[i].relative_to),
                     pose.fe[i]->stiffness.k});
  }
  return std::move(pose.analytic);
}

// The case's FE legs, one assumption at a time: the beam legs (Euler-Bernoulli, Timoshenko, then
// springs in every coupled direction) and, for a solid_reduced [fe], the same leg with solid
// links. `all_springs` returns the Timoshenko leg with all springs, the joint steps' leg;
// `joints_base` the step the joint steps are measured from (empty: the step before).
std::vector<FeStep> leg_steps(const casefile::CaseFile& c, casefile::FeSpec& all_springs, std::string& joints_base) {
  std::vector<FeStep> steps;
  casefile::FeSpec spec = c.fe;
  spec.discretisation = casefile::FeDiscretisation::beam;
  spec.joint_springs = mesh::JointRepresentation::along_link;
  spec.beam_theory = fem::BeamTheory::EulerBernoulli;
  steps.push_back({spec,
                   "fe_beam_euler_bernoulli",
                   "FE beam model, Euler-Bernoulli links, joint springs along the link: the same mechanics as the "
                   "consistent model, solved by FE (differences are discretisation or a bug)",
                   {}});
  spec.beam_theory = fem::BeamTheory::Timoshenko;
  steps.push_back(
      {spec, "fe_beam_timoshenko", "Timoshenko links: shear deformation softens the link bending (Kc)", {}});
  spec.joint_springs = mesh::JointRepresentation::all_coupled;
  steps.push_back({spec,
                   "fe_beam_timoshenko_all_springs",
                   "joint compliance in every coupled translation, not only along the link: Ksp and Krp also act "
                   "in series with the bending (constraint) spring",
                   {}});
  all_springs = spec;
  joints_base.clear();
  if (c.fe.discretisation == casefile::FeDiscretisation::solid_reduced) {
    // The joint steps change the beam leg; after the solid step they name it as their base.
    joints_base = steps.back().label;
    casefile::FeSpec solid = spec;
    solid.discretisation = casefile::FeDiscretisation::solid_reduced;
    steps.push_back(
        {solid,
         "fe_solid_reduced_all_springs",
         fmt::format("the links as solids ({}) condensed into superelements instead of Timoshenko beams, the same "
                     "springs: the tube's own shear and section warping, the rigid or distributing end faces",
                     casefile::describe(solid)),
         {}});
  }
  return steps;
}

FeStep bonded_joints_step(const casefile::CaseFile& c, casefile::FeSpec spec) {
  spec.joint_springs = mesh::JointRepresentation::bonded_solids;
  const std::string source = c.fe.joint_matrices == casefile::JointMatrixSource::joint_stiffness_file
                                 ? "the [matrices] of " + c.joint_stiffness_file
                                 : std::string("[joints]");
  return {spec,
          "fe_beam_timoshenko_bonded_joint_solids",
          fmt::format("the joints as their bonded solids ({}): the full stiffness in every constrained direction "
                      "with its couplings, the R joint's tilts (the links' bending clamp) compliant, instead of "
                      "isotropic translational springs and rigid tilts",
                      source),
          {}};
}

FeStep contact_joints_step(const casefile::CaseFile& c, casefile::FeSpec spec) {
  spec.joint_springs = mesh::JointRepresentation::contact_tangent_solids;
  const bool from_file = !c.joint_contact_tangents.empty();
  return {spec, "fe_beam_timoshenko_contact_joint_solids",
          fmt::format("the joints as their frictionless contact tangents at {:g} N with the link in {} ({}; the pin "
                      "and the ball carried by the loaded side of their bores only, the R joint's eye pressed onto a "
                      "lug face by the same force along the pin) "
                      "instead of their bonded solids",
                      from_file ? c.joint_contact_tangents.front().preload_n : c.joints.contact.preload_n,
                      mesh::name(c.fe.joint_contact_link_load),
                      from_file ? "the [contact_tangents] of " + c.joint_stiffness_file : std::string("[joints]")),
          "fe_beam_timoshenko_bonded_joint_solids"};
}

// The joint steps after the legs: the beam leg with the joint solids' along-link springs (the
// case with those values), `bonded` (already solved), and the consistent model fed the joints.
void append_joint_steps(std::vector<ChainStep>& chain, const casefile::CaseFile& c, const geometry::LegState& state,
                        const analytic::ModelOptions& paper, const casefile::FeSpec& all_springs,
                        const std::string& joints_base, ChainStep bonded) {
  const JointSolids joints = case_joint_solids(c);
  casefile::CaseFile extracted = c;
  extracted.physical.s_joint_stiffness_n_per_m = joints.s_along_link_n_per_m();
  extracted.physical.r_joint_stiffness_n_per_m = joints.r_along_link_n_per_m();
  (void)append_fe_steps(
      chain, extracted, state, paper,
      {{all_springs, "fe_beam_timoshenko_joint_solid_springs",
        fmt::format("the same springs in every coupled translation with Ksp = {:.4g} and Krp = {:.4g} N/m: the "
                    "bonded joint solids' along-link values (what `pkmfem joints` extracts), not [physical]'s",
                    joints.s_along_link_n_per_m(), joints.r_along_link_n_per_m()),
        joints_base}});
  chain.push_back(std::move(bonded));
  const auto fed = consistent_with_joint_solids(c, joints);
  chain.push_back({"consistent_joint_solids",
                   fmt::format("back to the consistent model, fed the joint solids: Ksp and Krp their along-link "
                               "values, Kc in series with their compliance across the limb plane (translations "
                               "{:.4g} m/N, the R joint's tilt clamp {:.4g} rad/(N m), its force-tilt coupling "
                               "{:.4g} 1/N): what a scalar model keeps of the joint solids",
                               fed.constraint_joints.translation_m_per_n, fed.constraint_joints.tilt_rad_per_n_m,
                               fed.constraint_joints.coupling_per_n),
                   {},
                   analytic::evaluate_stiffness(fed, state).stiffness.k});
}

// The consistent model fed the joints' contact tangents, measured from the FE leg with them.
ChainStep consistent_contact_step(const casefile::CaseFile& c, const geometry::LegState& state) {
  const auto fed = consistent_with_joint_solids(c, case_contact_tangent_solids(c));
  return {"consistent_contact_joint_solids",
          fmt::format("the consistent model fed the contact tangents: Ksp = {:.4g} and Krp = {:.4g} N/m along the "
                      "link, Kc in series with their compliance across the limb plane (translations {:.4g} m/N, the "
                      "R joint's tilt clamp {:.4g} rad/(N m), its force-tilt coupling {:.4g} 1/N)",
                      fed.s_joint_stiffness_n_per_m, fed.r_joint_stiffness_n_per_m,
                      fed.constraint_joints.translation_m_per_n, fed.constraint_joints.tilt_rad_per_n_m,
                      fed.constraint_joints.coupling_per_n),
          {},
          analytic::evaluate_stiffness(fed, state).stiffness.k};
}

}  // namespace

std::vector<ChainStep> assumption_chain(const casefile::CaseFile& c, const geometry::LegState& state) {
  analytic::ModelOptions paper = c.analytic;
  paper.model = analytic::ModelKind::paper;
  casefile::FeSpec all_springs;
  std::string joints_base;
  const std::vector<FeStep> legs = leg_steps(c, all_springs, joints_base);
  const bool joint_solids = mesh::uses_joint_matrices(c.fe.joint_springs);
  const bool contact = c.fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids;

  // The case's FE legs in one evaluate_pose: the paper model's K (the chain's first step and its
  // convention) and every leg condensed in that convention.
  std::vector<FeStep> case_steps = legs;
  if (joint_solids) case_steps.push_back(bonded_joints_step(c, all_springs));
  if (contact) case_steps.push_back(contact_joints_step(c, all_springs));
  std::vector<ChainStep> fe_chain;
  const analytic::StiffnessResult at_pose = append_fe_steps(fe_chain, c, state, paper, std::move(case_steps));

  std::vector<ChainStep> chain;
  chain.push_back({"paper", "the paper's model, Eqs. 27-43, as printed", {}, at_pose.stiffness.k});
  auto analytic_step = [&](const analytic::ModelOptions& o, std::string label, std::string assumption) {
    const auto constants = analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m);
    chain.push_back(
        {std::move(label), std::move(assumption), {}, analytic::evaluate_stiffness(constants, state).stiffness.k});
  };
  analytic::ModelOptions unscaled = paper;
  unscaled.actuation_row_scaling = analytic::ActuationRowScaling::none;
  analytic_step(unscaled, "paper_unscaled_rows",
                "Ja rows not divided by k.s1 (Eq. 36): the actuation acts as a spring along the link");
  analytic_step(analytic::consistent_counterpart(c.analytic), "consistent",
                "drive compliance mapped onto the link as (k.s1)^2 C instead of (k.s1) C (Eq. 40): the "
                "self-consistent model");
  for (std::size_t i = 0; i < legs.size(); ++i) chain.push_back(std::move(fe_chain[i]));
  if (joint_solids)
    append_joint_steps(chain, c, state, paper, all_springs, joints_base, std::move(fe_chain[legs.size()]));
  if (contact) {
    chain.push_back(std::move(fe_chain.back()));
    chain.push_back(consistent_contact_step(c, state));
  }
  return chain;
}

}  // namespace pkm::pipeline
