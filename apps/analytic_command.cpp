// `pkmfem analytic CASE`: the analytic stiffness at the case's pose; `analytic fit` and
// `analytic sweep` (docs/analytic.md).
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "analytic/errors.hpp"
#include "analytic/fit.hpp"
#include "analytic/indices.hpp"
#include "analytic/sign_slip.hpp"
#include "analytic/stiffness_model.hpp"
#include "analytic/subworkspace.hpp"
#include "apps/command_line.hpp"
#include "apps/pose_limits.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "casefile/case_stiffness.hpp"
#include "casefile/printed_values.hpp"
#include "core/error.hpp"
#include "core/matrix6.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "postproc/stiffness_report.hpp"

namespace pkm::apps {

namespace {

struct AnalyticOptions {
  CaseOptions cases;
  std::string model;  // empty: the case's [analytic] model
  bool allow_limit_violations = false;
};

struct FitCliOptions {
  CaseOptions cases;
  std::string model;
  std::string target = "K10";
  std::string printed;
  std::string vary = "pose";
  std::vector<std::string> exclude;
  bool sign_slip = false;
};

struct SweepCliOptions {
  CaseOptions cases;
  std::string model;
  std::string out;
  std::string grid = "37x73";
};

// Options of the case with --model applied, validated.
analytic::ModelOptions model_options(const casefile::CaseFile& c, const std::string& model) {
  analytic::ModelOptions o = c.analytic;
  if (!model.empty()) o.model = analytic::parse_model_kind(model);
  analytic::validate(o);
  return o;
}

// A stiffness whose entries or indices are not finite (an overflow, or a singular K whose
// compliance trace is infinite) is no answer: a numerical error naming the case, never exit 0.
void require_finite(const core::Matrix6& k, const analytic::StiffnessIndices& ix, const std::string& case_path) {
  std::string what;
  if (!k.allFinite())
    what = "K has entries that are not finite";
  else if (!std::isfinite(ix.compliance_trace))
    what = fmt::format("K is singular (trace(K^-1) = {})", ix.compliance_trace);
  else if (!std::isfinite(ix.determinant) || !std::isfinite(ix.ksi))
    what = "det(K) or the KSI is not finite";
  if (what.empty()) return;
  throw core::Error(core::ErrorKind::numerical,
                    fmt::format("{}: the analytic stiffness at this pose is no answer: {}; check the case's physical "
                                "inputs ([physical]: moduli, joint and drive stiffnesses) and the pose",
                                case_path, what));
}

// "16" -> entries (1, 6) and (6, 1), 1-based.
void exclude_entry(std::array<bool, 36>& mask, const std::string& text) {
  if (text.size() != 2 || text[0] < '1' || text[0] > '6' || text[1] < '1' || text[1] > '6') {
    throw analytic::OptionsError(
        fmt::format("--exclude \"{}\": expected two digits 1-6, e.g. 16 for K16 and K61", text));
  }
  const int i = text[0] - '1', j = text[1] - '1';
  mask[static_cast<std::size_t>(i + 6 * j)] = true;
  mask[static_cast<std::size_t>(j + 6 * i)] = true;
}

// The project's copy of the paper's printed values, in the source tree the binary was built from.
std::string default_printed_path() {
  return PKM_PRINTED_VALUES;
}

// analytic fit: the pose (or D0) that best reproduces a printed matrix.
void run_fit(const FitCliOptions& o) {
  const auto c = casefile::load_case(o.cases.case_path, o.cases.overrides);
  const auto options = model_options(c, o.model);
  const auto constants = analytic::resolve_constants(c.physical, options, c.mechanism.platform_side_m);
  const auto target = casefile::read_printed_matrix(o.printed.empty() ? default_printed_path() : o.printed, o.target);
  analytic::FitOptions fo;
  fo.variables = analytic::parse_fit_variables(o.vary);
  for (const auto& e : o.exclude) exclude_entry(fo.excluded, e);
  const auto stated_pose = casefile::resolve_pose(c);
  const auto stated_state = geometry::inverse_kinematics(c.mechanism, stated_pose);
  const auto stated = analytic::compare_with_printed(analytic::stiffness_matrix(constants, stated_state), target);
  const auto f = analytic::fit_to_printed(c.mechanism, constants, target, stated_pose, fo);
  std::optional<analytic::PrintedComparison> slip;
  if (o.sign_slip) {
    const auto st = geometry::inverse_kinematics(f.mechanism, f.pose);
    slip = analytic::compare_with_printed(
        analytic::stiffness_matrix(constants, analytic::mirror_prrs_limbs_across_xz(st)), target);
  }
  if (o.cases.json) {
    auto j = json_envelope("analytic fit", o.cases);
    j["result"] = postproc::fit_json(f, target, stated, stated_pose);
    j["result"]["model_options"] = analytic::to_string(options.model);
    if (slip) {
      j["result"]["sign_slip_test"] = {{"entries_within", slip->entries_within},
                                       {"max_abs_normalised", slip->max_abs_normalised},
                                       {"normalised_residual", postproc::matrix_json(slip->normalised)}};
    }
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << fmt::format("case {} ({}), model {}, varying {}\n", c.name, c.path, analytic::to_string(options.model),
                             o.vary)
              << postproc::fit_text(f, target, stated, stated_pose);
    if (slip) {
      std::cout << fmt::format(
          "sign-slip test (limbs 1, 2 mirrored across y = 0 at the fitted pose): {} of 36 within "
          "(max {:.3f})\n",
          slip->entries_within, slip->max_abs_normalised);
      for (int i = 0; i < 6; ++i) {
        for (int jj = 0; jj < 6; ++jj) std::cout << fmt::format("{:>9.2f}", slip->normalised(i, jj));
        std::cout << '\n';
      }
    }
  }
}

// analytic sweep: the sub-workspace grid as CSV and the claims of Section 4.2 for both models.
void run_sweep(const SweepCliOptions& cli) {
  const auto c = casefile::load_case(cli.cases.case_path, cli.cases.overrides);
  const auto options = model_options(c, cli.model);
  analytic::SubworkspaceGrid grid;
  char x = 0;
  std::istringstream gs(cli.grid);
  if (!(gs >> grid.n1 >> x >> grid.n2) || x != 'x' || !gs.eof()) {
    throw analytic::OptionsError(fmt::format("--grid \"{}\": expected N1xN2, e.g. 37x73", cli.grid));
  }
  const auto conf = c.pose.configuration;
  nlohmann::json claims = nlohmann::json::object();
  std::string text;
  std::size_t feasible = 0, total = 0;
  for (auto kind : {analytic::ModelKind::paper, analytic::ModelKind::consistent}) {
    analytic::ModelOptions o = options;
    if (kind != options.model) {  // the other model, in the same output convention
      if (kind == analytic::ModelKind::consistent) {
        o = analytic::consistent_counterpart(options);
      } else {
        o.model = analytic::ModelKind::paper;  // options are consistent: the paper's readings are the defaults
      }
    }
    const auto constants = analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m);
    const auto points = analytic::sweep_subworkspace(c.mechanism, constants, conf, grid);
    if (kind == options.model) {
      postproc::write_sweep_csv(cli.out, conf, o, points);
      total = points.size();
      for (const auto& p : points) feasible += p.feasible ? 1 : 0;
    }
    const auto checks = analytic::check_section42_claims(conf, points, grid);
    claims[analytic::to_string(kind)] = postproc::claims_json(checks);
    text +=
        fmt::format("claims of Section 4.2, model {}:\n", analytic::to_string(kind)) + postproc::claims_text(checks);
  }
  if (cli.cases.json) {
    auto j = json_envelope("analytic sweep", cli.cases);
    j["result"] = {
        {"csv", cli.out}, {"grid", {grid.n1, grid.n2}}, {"feasible", feasible}, {"points", total}, {"claims", claims}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << fmt::format(
                     "case {}: configuration {} sub-workspace, {}x{} grid, {} of {} poses feasible; "
                     "model {} written to {}\n",
                     c.name, geometry::to_string(conf), grid.n1, grid.n2, feasible, total,
                     analytic::to_string(options.model), cli.out)
              << text;
  }
}

// The command itself (no subcommand): K at the case's pose.
void run_analytic(const AnalyticOptions& o) {
  if (o.cases.case_path.empty()) throw CLI::RequiredError("analytic: the case file");
  const auto c = casefile::load_case(o.cases.case_path, o.cases.overrides);
  const auto options = model_options(c, o.model);
  const auto constants = analytic::resolve_constants(c.physical, options, c.mechanism.platform_side_m);
  const auto state = casefile::resolve_state(c);
  const std::string violation = limit_violation(
      c.mechanism, state, {o.allow_limit_violations, c.pose.allow_limit_violations, c.path}, "analytic");
  const auto r = casefile::evaluate_case_stiffness(c, constants, state);
  const auto ix = analytic::stiffness_indices(r.stiffness.k);
  require_finite(r.stiffness.k, ix, c.path);
  if (o.cases.json) {
    auto j = json_envelope("analytic", o.cases);
    j["result"] = postproc::stiffness_json(r, ix, options);
    j["result"]["within_limits"] = violation.empty();
    if (!violation.empty()) j["result"]["limit_violation"] = violation;
    j["result"]["pose_q"] = state.coordinates.q;
    j["result"]["coordinate_names"] = geometry::coordinate_names(state.coordinates.configuration);
    std::cout << j.dump(2) << '\n';
  } else {
    const auto names = geometry::coordinate_names(state.coordinates.configuration);
    std::cout << fmt::format("case {} ({}), configuration {}, pose {} = {:.9g}, {} = {:.9g}, {} = {:.9g}\n", c.name,
                             c.path, geometry::to_string(state.coordinates.configuration), names[0],
                             state.coordinates.q[0], names[1], state.coordinates.q[1], names[2], state.coordinates.q[2])
              << (violation.empty() ? "" : violation + "\n") << postproc::stiffness_text(r, ix, options);
  }
}

}  // namespace

void register_analytic_command(CLI::App& app) {
  auto opts = std::make_shared<AnalyticOptions>();
  auto* sub = app.add_subcommand("analytic",
                                 "the analytic (virtual-work) stiffness at the case's pose; subcommands fit, sweep");
  sub->add_option("case", opts->cases.case_path, "case file (TOML)")->check(CLI::ExistingFile);
  sub->add_option("--set", opts->cases.overrides, "override a key of the case file, TOML syntax, repeatable")
      ->take_all();
  sub->add_flag("--json", opts->cases.json, "print a machine-readable JSON result on stdout");
  sub->add_option("--model", opts->model, "paper | consistent (default: the case's [analytic] model)")
      ->check(CLI::IsMember({"paper", "consistent"}));
  add_limit_option(*sub, opts->allow_limit_violations);
  sub->require_subcommand(0, 1);

  auto fopts = std::make_shared<FitCliOptions>();
  auto* fit =
      sub->add_subcommand("fit", "the pose (or zero-stroke offset D0) that best reproduces a printed stiffness");
  add_case_options(*fit, fopts->cases);
  fit->add_option("--model", fopts->model, "paper | consistent")->check(CLI::IsMember({"paper", "consistent"}));
  fit->add_option("--target", fopts->target, "table of the printed-values file: K10 or K30 (default K10)");
  fit->add_option("--printed", fopts->printed,
                  "printed-values TOML (default: the project's data/paper/tian2019-printed-values.toml)");
  fit->add_option("--vary", fopts->vary, "pose | height | d0 (default pose)")
      ->check(CLI::IsMember({"pose", "height", "d0"}));
  fit->add_option("--exclude", fopts->exclude, "leave entry ij (and ji) out of the cost, e.g. --exclude 16 34")
      ->take_all();
  fit->add_flag("--sign-slip-test", fopts->sign_slip,
                "also compare the printed matrix with K of the fitted pose with limbs 1, 2 mirrored across y = 0 "
                "(the K30 sign-slip hypothesis; not a rigid platform)");

  auto sopts = std::make_shared<SweepCliOptions>();
  auto* sweep = sub->add_subcommand("sweep",
                                    "the sub-workspace of Eq. 44 (I) or 45 (III): diagonal stiffnesses as CSV, "
                                    "and the claims of Section 4.2 for both models");
  add_case_options(*sweep, sopts->cases);
  sweep->add_option("--model", sopts->model, "model written to the CSV: paper | consistent")
      ->check(CLI::IsMember({"paper", "consistent"}));
  sweep->add_option("--out", sopts->out, "CSV file to write (atomically)")->required();
  sweep->add_option("--grid", sopts->grid, "N1xN2 grid of (alpha, beta) or (alpha', gamma) (default 37x73)");

  fit->callback([fopts]() { run_fit(*fopts); });

  sweep->callback([sopts]() { run_sweep(*sopts); });

  sub->callback([opts, sub]() {
    if (sub->get_subcommands().empty()) run_analytic(*opts);
  });
}

}  // namespace pkm::apps
