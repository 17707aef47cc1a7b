// `pkmfem compare CASE`: the leg's 6x6 stiffness from FE and from the analytic model at the
// same reference point and convention, entry by entry, with the assumption chain that says
// where and why they differ; --out writes the report (md, html, json) and VTK for ParaView.
#include <fmt/core.h>
#include <filesystem>
#include <iostream>
#include <optional>

#include "analytic/stiffness_model.hpp"
#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/pose_limits.hpp"
#include "apps/superelement_option.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "core/atomic_file.hpp"
#include "core/units.hpp"
#include "geometry/errors.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"
#include "mesh/reduced_leg_expansion.hpp"
#include "pipeline/assumption_chain.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/pose_evaluation.hpp"
#include "postproc/comparison_report.hpp"
#include "postproc/leg_vtk.hpp"

namespace pkm::apps {

namespace {

struct CompareCliOptions {
  CaseOptions cases;
  std::string fe;      // beam | solid | solid_reduced; empty: the case's [fe]
  std::string theory;  // euler_bernoulli | timoshenko; empty: the case's [fe]
  std::string model;   // paper | consistent; empty: the case's [analytic]
  double tolerance = 1e-6;
  std::string out;
  std::string superelement_cache;
  bool no_chain = false;
  bool allow_limit_violations = false;
};

std::string convention_description(const analytic::StiffnessMatrix& k) {
  const auto& p = k.reference_point_m;
  std::string h = k.homogenisation == analytic::Homogenisation::none
                      ? "not homogenised (physical units)"
                      : fmt::format("homogenised ({} the rotational part by a = {:.6g} m, Eq. 37)",
                                    analytic::to_string(k.homogenisation), k.characteristic_length_m);
  return fmt::format("wrench [F; M] and twist [dp; dtheta] about the {} ({:.6g}, {:.6g}, {:.6g}) mm, frame O, {}",
                     analytic::to_string(k.reference), p.x() * 1e3, p.y() * 1e3, p.z() * 1e3, h);
}

std::string units_description(const analytic::StiffnessMatrix& k) {
  if (k.homogenisation == analytic::Homogenisation::divide) return "N/m in every entry (homogenised)";
  if (k.homogenisation == analytic::Homogenisation::none) return "N/m | N/rad ; N | N m/rad (physical)";
  return "N/m scaled by a and a^2 (homogenised by multiplication)";
}

// Into `out`: leg.vtu with the six unit load cases, one .vtu per case and their .pvd (a
// reduced solid leg drawn as the full solid, its links' interiors recovered), and the
// comparison as Markdown, HTML and JSON (their paths added to ctx.files).
void write_compare_files(const std::string& out, postproc::ComparisonContext& ctx,
                         const postproc::StiffnessComparison& cmp, const casefile::FeSpec& fe,
                         const pipeline::FeEvaluation& ev) {
  namespace fs = std::filesystem;
  const fs::path dir(out);
  core::create_folders(dir.string());
  std::vector<std::string> names(postproc::kUnitLoadNames.begin(), postproc::kUnitLoadNames.end());
  const std::string conv = ctx.convention + "; unit loads of 1 N and 1 N m at the reference node";
  // The reduced solid leg is drawn as the full solid: its links' interiors recovered.
  std::optional<mesh::ExpandedLeg> expanded;
  if (fe.discretisation == casefile::FeDiscretisation::solid_reduced) {
    expanded = mesh::expand_reduced_leg(ev.leg, ev.analysis->dofs(), ev.unit_loads.displacements);
  }
  const mesh::LegFeModel& drawn = expanded ? expanded->leg : ev.leg;
  const fem::DofMap drawn_dofs(drawn.model);
  const Eigen::MatrixXd& drawn_u = expanded ? expanded->displacements : ev.unit_loads.displacements;
  postproc::write_leg_vtu((dir / "leg.vtu").string(), drawn, drawn_dofs, drawn_u, names, conv);
  std::vector<postproc::PvdEntry> entries;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string file = "leg_" + names[k] + ".vtu";
    postproc::write_leg_vtu_single_case((dir / file).string(), drawn, drawn_dofs, drawn_u, static_cast<Eigen::Index>(k),
                                        names[k], conv);
    entries.push_back({static_cast<double>(k), file, names[k]});
  }
  postproc::write_pvd((dir / "leg_load_cases.pvd").string(), entries);
  for (const char* f : {"leg.vtu", "leg_load_cases.pvd", "comparison.md", "comparison.html", "comparison.json"}) {
    ctx.files.push_back((dir / f).string());
  }
  const postproc::Document report = postproc::comparison_document(ctx, cmp);
  core::write_file_atomically((dir / "comparison.md").string(),
                              [&](std::ostream& o) { o << postproc::to_markdown(report); });
  core::write_file_atomically((dir / "comparison.html").string(),
                              [&](std::ostream& o) { o << postproc::to_html(report); });
  core::write_file_atomically((dir / "comparison.json").string(),
                              [&](std::ostream& o) { o << postproc::comparison_json(ctx, cmp).dump(2) << '\n'; });
}

void run_compare(const CompareCliOptions& o) {
  apply_superelement_cache_option(o.superelement_cache);
  const auto c = casefile::load_case(o.cases.case_path, o.cases.overrides);
  const auto state = casefile::resolve_state(c);
  const std::string violation =
      limit_violation(c.mechanism, state, {o.allow_limit_violations, c.pose.allow_limit_violations, c.path}, "compare");
  const std::string limit_note = violation.empty() ? "" : " — " + violation;

  pipeline::PoseModels models{c.analytic, {c.fe}};
  if (!o.model.empty()) models.analytic.model = analytic::parse_model_kind(o.model);
  casefile::FeSpec& fe = models.fe.front();
  if (!o.fe.empty()) fe.discretisation = casefile::parse_discretisation(o.fe);
  if (!o.theory.empty()) fe.beam_theory = casefile::parse_beam_theory(o.theory);
  const bool solid = fe.discretisation != casefile::FeDiscretisation::beam;
  const pipeline::PoseEvaluation pose = pipeline::evaluate_pose(c, state, models, solid ? &std::cerr : nullptr);
  const analytic::StiffnessResult& an = pose.analytic;
  const analytic::ModelOptions& options = models.analytic;
  const pipeline::FeEvaluation* fe_eval = pose.fe.front().get();
  postproc::ComparisonOptions co;
  co.relative_tolerance = o.tolerance;
  const auto cmp = postproc::compare_stiffness(fe_eval->stiffness, an.stiffness, co);

  postproc::ComparisonContext ctx;
  ctx.case_name = c.name;
  ctx.case_path = c.path;
  ctx.pose = pose_description(state) + limit_note;
  ctx.fe_model = casefile::describe(fe);
  ctx.analytic_model = fmt::format(
      "{} (section {}); both models with Ksp = {:.4e} N/m, Krp = {:.4e} N/m {}", analytic::to_string(options.model),
      analytic::to_string(options.section), c.physical.s_joint_stiffness_n_per_m, c.physical.r_joint_stiffness_n_per_m,
      c.joint_stiffness_file.empty() ? std::string("([physical])") : "(from " + c.joint_stiffness_file + ")");
  ctx.convention = convention_description(an.stiffness);
  ctx.units = units_description(an.stiffness);
  ctx.fe_dofs = fe_eval->analysis->dofs().size();
  ctx.fe_seconds = fe_eval->seconds;
  ctx.fe_symmetry_error = fe_eval->condensation.symmetry_error;
  ctx.fe_equilibrium_residual = fe_eval->condensation.max_relative_residual;
  if (!o.no_chain) {
    // The chain of the case as compared: with --fe solid_reduced it gains the solid step.
    casefile::CaseFile chain_case = c;
    chain_case.fe = fe;
    for (auto& s : pipeline::assumption_chain(chain_case, state))
      ctx.chain.push_back({s.label, s.assumption, s.relative_to, s.stiffness});
  }

  if (!o.out.empty()) write_compare_files(o.out, ctx, cmp, fe, *fe_eval);
  if (o.cases.json) {
    auto j = json_envelope("compare", o.cases);
    j["result"] = postproc::comparison_json(ctx, cmp);
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << postproc::to_text(postproc::comparison_document(ctx, cmp));
  }
}

}  // namespace

void register_compare_command(CLI::App& app) {
  auto opts = std::make_shared<CompareCliOptions>();
  auto* sub = app.add_subcommand("compare", std::string(fe_command_description("compare")));
  add_case_options(*sub, opts->cases);
  sub->add_option("--fe", opts->fe, "FE discretisation (default: the case's [fe])")
      ->check(CLI::IsMember({"beam", "solid", "solid_reduced"}));
  add_superelement_cache_option(*sub, opts->superelement_cache);
  sub->add_option("--theory", opts->theory, "beam theory (default: the case's [fe])")
      ->check(CLI::IsMember({"euler_bernoulli", "timoshenko"}));
  sub->add_option("--model", opts->model, "analytic model (default: the case's [analytic])")
      ->check(CLI::IsMember({"paper", "consistent"}));
  sub->add_option("--tolerance", opts->tolerance, "relative tolerance of the per-entry verdict (default 1e-6)")
      ->check(CLI::Range(1e-15, 0.999));
  sub->add_option("--out", opts->out, "write comparison.{md,html,json}, leg.vtu and leg_load_cases.pvd here");
  sub->add_flag("--no-chain", opts->no_chain, "skip the assumption chain (faster)");
  add_limit_option(*sub, opts->allow_limit_violations);
  sub->callback([opts]() { run_compare(*opts); });
}

}  // namespace pkm::apps
