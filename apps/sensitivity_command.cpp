// `pkmfem sensitivity CASE`: at the case's pose, the derivative and the elasticity of every
// significant entry of K, each eigenvalue and the paper's indices with respect to every
// physical input and every length of the architecture, for the paper, consistent and FE beam
// models (and the reduced solid leg's physical inputs); with the case's [sensitivity] uncertain inputs, their
// first-order and Monte Carlo bands (docs/sensitivity.md).
#include <fmt/core.h>

#include <filesystem>
#include <iostream>

#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/pose_limits.hpp"
#include "apps/superelement_option.hpp"
#include "casefile/case_file.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "postproc/sensitivity_report.hpp"

namespace pkm::apps {

namespace {

struct SensitivityCliOptions {
  CaseOptions cases;
  std::vector<std::string> models{"paper", "consistent", "fe_beam"};
  std::string out;
  std::string hold = "q";
  bool allow_limit_violations = false;
  std::string superelement_cache;
};

// A response that is not finite (an overflow, a singular K) is no answer: never exit 0 with it.
void require_finite(const std::vector<sensitivity::ModelSensitivity>& models, const std::string& case_path) {
  for (const auto& m : models) {
    for (const auto& r : m.responses) {
      bool ok = std::isfinite(r.value);
      for (std::size_t u = 0; ok && r.differentiable && u < r.derivative.size(); ++u) {
        ok = !m.differentiated[u] || std::isfinite(r.derivative[u]);
      }
      if (!ok) {
        throw core::Error(core::ErrorKind::numerical,
                          fmt::format("{}: the {} model's {} or its derivatives are not finite at this pose; check "
                                      "the case's [physical] inputs and the pose",
                                      case_path, m.model, r.name));
      }
    }
  }
}

}  // namespace

void register_sensitivity_command(CLI::App& app) {
  auto opts = std::make_shared<SensitivityCliOptions>();
  auto* sub = app.add_subcommand("sensitivity", std::string(fe_command_description("sensitivity")));
  add_case_options(*sub, opts->cases);
  sub->add_option("--models", opts->models,
                  "models to differentiate (default: paper consistent fe_beam; also fe_solid_reduced, the solid leg "
                  "with its links as superelements, for every input; with "
                  "[fe] joint_springs = \"bonded_solids\" the FE legs also give the joint solids' own materials and "
                  "dimensions, with \"contact_tangent_solids\" their materials)")
      ->check(CLI::IsMember({"paper", "consistent", "fe_beam", "fe_solid_reduced"}))
      ->take_all();
  sub->add_option("--out", opts->out, "write sensitivity.{json,md,html} (tornado charts) here");
  sub->add_option("--hold", opts->hold,
                  "what the architecture's derivatives hold fixed: q (the platform pose, default) or strokes "
                  "(the actuator strokes; the pose moves with the architecture)")
      ->check(CLI::IsMember({"q", "strokes"}));
  add_limit_option(*sub, opts->allow_limit_violations);
  add_superelement_cache_option(*sub, opts->superelement_cache);
  sub->callback([opts]() {
    apply_superelement_cache_option(opts->superelement_cache);
    const auto c = casefile::load_case(opts->cases.case_path, opts->cases.overrides);
    const auto state = casefile::resolve_state(c);
    const std::string violation = limit_violation(
        c.mechanism, state, {opts->allow_limit_violations, c.pose.allow_limit_violations, c.path}, "sensitivity");
    pipeline::SensitivityModels which{
        false, false, false,
        opts->hold == "strokes" ? sensitivity::PoseHold::strokes : sensitivity::PoseHold::coordinates};
    for (const auto& m : opts->models) {
      if (m == "paper") which.paper = true;
      if (m == "consistent") which.consistent = true;
      if (m == "fe_beam") which.fe_beam = true;
      if (m == "fe_solid_reduced") which.fe_solid_reduced = true;
    }
    postproc::SensitivityReport report;
    report.case_name = c.name;
    report.case_path = c.path;
    report.pose = pose_description(state) + (violation.empty() ? "" : " — " + violation);
    report.inputs = pipeline::case_inputs(c);
    report.hold = which.hold;
    report.models = pipeline::case_sensitivity(c, state, which);
    require_finite(report.models, c.path);
    if (c.uncertainty && !c.uncertainty->inputs.empty()) {
      report.uncertainty = *c.uncertainty;
      report.bands = pipeline::case_uncertainty(c, state, which, *c.uncertainty, &std::cerr);
    }
    if (!opts->out.empty()) {
      core::create_folders(opts->out);
      const std::filesystem::path dir(opts->out);
      core::write_file_atomically((dir / "sensitivity.json").string(),
                                  [&](std::ostream& o) { o << postproc::sensitivity_json(report).dump(2) << '\n'; });
      const postproc::Document document = postproc::sensitivity_document(report);
      core::write_file_atomically((dir / "sensitivity.md").string(),
                                  [&](std::ostream& o) { o << postproc::to_markdown(document); });
      core::write_file_atomically((dir / "sensitivity.html").string(),
                                  [&](std::ostream& o) { o << postproc::to_html(document); });
    }
    if (opts->cases.json) {
      auto j = json_envelope("sensitivity", opts->cases);
      j["result"] = postproc::sensitivity_json(report);
      j["result"]["within_limits"] = violation.empty();
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << postproc::to_text(postproc::sensitivity_document(report));
      if (!opts->out.empty()) std::cout << fmt::format("\nwritten: {}/sensitivity.{{json,md,html}}\n", opts->out);
    }
  });
}

}  // namespace pkm::apps
