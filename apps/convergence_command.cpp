// `pkmfem convergence CASE`: the solid leg model on meshes refined by a constant ratio; per
// level the 6x6 entries and eigenvalues, then the observed order and the Richardson
// extrapolation of each, against the Timoshenko beam model of the same leg.
#include <fmt/core.h>
#include <Eigen/Eigenvalues>
#include <filesystem>
#include <iostream>

#include "analytic/stiffness_model.hpp"
#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/pose_limits.hpp"
#include "apps/superelement_option.hpp"
#include "casefile/case_file.hpp"
#include "core/atomic_file.hpp"
#include "core/matrix6.hpp"
#include "fem/richardson.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/pose_evaluation.hpp"
#include "postproc/document.hpp"

namespace pkm::apps {

namespace {
struct ConvergenceCliOptions {
  CaseOptions cases;
  int levels = 3;
  double coarsest_mm = 4.0;
  double ratio = 1.5;
  std::string out;
  std::string fe = "solid";
  std::string superelement_cache;
  bool allow_limit_violations = false;
};

using core::Matrix6;
using core::Vector6;

Vector6 eigenvalues(const Matrix6& k) {
  return Eigen::SelfAdjointEigenSolver<Matrix6>(0.5 * (k + k.transpose())).eigenvalues();
}
// One mesh level: its element size, DOFs, time, and the homogenised K with its eigenvalues.
struct Level {
  double size_m;
  long long dofs;
  double seconds;
  Matrix6 k;
  Vector6 eig;
};

// The FE leg at each level: element size coarsest_mm / ratio^l, l = 0 .. levels - 1.
std::vector<Level> solve_levels(const ConvergenceCliOptions& o, const casefile::CaseFile& c,
                                const geometry::LegState& state, const analytic::StiffnessMatrix& conv) {
  std::vector<Level> levels;
  for (int l = 0; l < o.levels; ++l) {
    casefile::FeSpec fe = c.fe;
    fe.discretisation = casefile::parse_discretisation(o.fe);
    fe.solid.element_size_m = o.coarsest_mm * 1e-3 / std::pow(o.ratio, l);
    fe.solid.axial_element_length_m = fe.solid.element_size_m;
    std::cerr << fmt::format("level {} of {}:\n", l + 1, o.levels);
    const auto r = pipeline::evaluate_case_fe(c, fe, state, conv, &std::cerr);
    const Matrix6 k = r->stiffness.k;
    levels.push_back(
        {fe.solid.element_size_m, static_cast<long long>(r->analysis->dofs().size()), r->seconds, k, eigenvalues(k)});
    if (!o.cases.json) {
      std::cerr << fmt::format("level {}: element size {:.3f} mm, {} DOFs, {:.1f} s\n", l + 1,
                               fe.solid.element_size_m * 1e3, levels.back().dofs, r->seconds);
    }
  }
  return levels;
}

// The table's rows, one per quantity (each eigenvalue, each significant upper entry of K):
// its value per level, the observed order and Richardson value over the last three levels,
// and the beam's value; into the report's table and the JSON result's "quantities".
void add_quantity_rows(postproc::DocTable& table, nlohmann::json& res, const std::vector<Level>& levels,
                       const Matrix6& k_beam, double ratio) {
  auto row = [&](const std::string& name, auto value_of, double beam_value) {
    std::vector<std::string> cells{name};
    for (const auto& lv : levels) cells.push_back(fmt::format("{:.6e}", value_of(lv)));
    fem::RichardsonEstimate e{false, 0.0, value_of(levels.back())};
    if (levels.size() >= 3) {
      const auto n = levels.size();
      e = fem::richardson(value_of(levels[n - 3]), value_of(levels[n - 2]), value_of(levels[n - 1]), ratio);
    }
    const double vs_beam = (e.extrapolated - beam_value) / std::abs(beam_value);
    cells.insert(cells.end(), {e.monotone ? fmt::format("{:.2f}", e.order) : "–", fmt::format("{:.6e}", e.extrapolated),
                               fmt::format("{:.6e}", beam_value), fmt::format("{:+.3e}", vs_beam)});
    table.rows.push_back(std::move(cells));
    std::vector<double> values;
    for (const auto& lv : levels) values.push_back(value_of(lv));
    res["quantities"].push_back({{"name", name},
                                 {"values", values},
                                 {"monotone", e.monotone},
                                 {"order", e.monotone ? nlohmann::json(e.order) : nlohmann::json(nullptr)},
                                 {"extrapolated", e.extrapolated},
                                 {"beam_timoshenko", beam_value},
                                 {"relative_difference_to_beam", vs_beam}});
  };
  const Vector6 eig_beam = eigenvalues(k_beam);
  for (int k = 0; k < 6; ++k)
    row(
        fmt::format("eigenvalue {}", k + 1), [k](const Level& lv) { return lv.eig[k]; }, eig_beam[k]);
  const double big = k_beam.cwiseAbs().maxCoeff();
  for (int r = 0; r < 6; ++r) {
    for (int s = r; s < 6; ++s) {
      if (std::abs(k_beam(r, s)) < 1e-6 * big) continue;
      row(
          fmt::format("K{}{}", r + 1, s + 1), [r, s](const Level& lv) { return lv.k(r, s); }, k_beam(r, s));
    }
  }
}

void run_convergence(const ConvergenceCliOptions& o) {
  apply_superelement_cache_option(o.superelement_cache);
  const auto c = casefile::load_case(o.cases.case_path, o.cases.overrides);
  const auto state = casefile::resolve_state(c);
  const std::string violation = limit_violation(
      c.mechanism, state, {o.allow_limit_violations, c.pose.allow_limit_violations, c.path}, "convergence");
  // The analytic model and the Timoshenko beam leg the levels are measured against; the levels
  // are then solved one by one in the same convention (solve_levels).
  casefile::FeSpec beam = c.fe;
  beam.discretisation = casefile::FeDiscretisation::beam;
  beam.beam_theory = fem::BeamTheory::Timoshenko;
  const pipeline::PoseEvaluation pose = pipeline::evaluate_pose(c, state, {c.analytic, {beam}});
  const analytic::StiffnessMatrix& conv = pose.convention();
  const Matrix6 k_beam = pose.fe.front()->stiffness.k;
  const std::vector<Level> levels = solve_levels(o, c, state, conv);

  nlohmann::json j = json_envelope("convergence", o.cases);
  nlohmann::json& res = j["result"];
  res["convention"] =
      fmt::format("about the {} point, frame O, homogenisation {} (a = {} m)", analytic::to_string(conv.reference),
                  analytic::to_string(conv.homogenisation), conv.characteristic_length_m);
  res["element"] = c.fe.solid.element == fem::SolidType::Tet10 ? "tet10" : "hex20";
  res["ratio"] = o.ratio;
  res["within_limits"] = violation.empty();
  if (!violation.empty()) res["limit_violation"] = violation;
  for (const auto& lv : levels) {
    res["levels"].push_back({{"element_size_m", lv.size_m},
                             {"dofs", lv.dofs},
                             {"seconds", lv.seconds},
                             {"eigenvalues", std::vector<double>(lv.eig.data(), lv.eig.data() + 6)}});
  }
  postproc::Document report;
  report.title = "Mesh convergence of the solid leg model: " + c.name;
  report.heading(1, report.title);
  if (!violation.empty()) report.paragraph({postproc::strong(violation)});
  report.paragraph({postproc::plain(
      fmt::format("{}; {} elements, refinement ratio {}; Richardson extrapolation over the last three levels; the "
                  "Timoshenko beam model of the same leg for reference.",
                  res["convention"].get<std::string>(), res["element"].get<std::string>(), o.ratio))});
  postproc::DocTable table{{{"quantity", "", false}}, {}, {}};
  for (const auto& lv : levels)
    table.columns.push_back({fmt::format("h = {:.3f} mm ({} DOFs)", lv.size_m * 1e3, lv.dofs), "", true});
  for (const char* h : {"order", "extrapolated", "beam (Timoshenko)", "extrapolated vs beam"})
    table.columns.push_back({h, "", true});
  add_quantity_rows(table, res, levels, k_beam, o.ratio);
  report.table(std::move(table));
  if (!o.out.empty()) {
    const std::filesystem::path dir(o.out);
    core::write_file_atomically((dir / "convergence.md").string(),
                                [&](std::ostream& f) { f << postproc::to_markdown(report); });
    core::write_file_atomically((dir / "convergence.json").string(), [&](std::ostream& f) { f << j.dump(2) << '\n'; });
  }
  if (o.cases.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << postproc::to_text(report);
  }
}

}  // namespace

void register_convergence_command(CLI::App& app) {
  auto opts = std::make_shared<ConvergenceCliOptions>();
  auto* sub = app.add_subcommand("convergence", std::string(fe_command_description("convergence")));
  add_case_options(*sub, opts->cases);
  sub->add_option("--levels", opts->levels, "number of meshes (>= 3 for an order; default 3)")->check(CLI::Range(2, 8));
  sub->add_option("--coarsest-mm", opts->coarsest_mm, "element size of the coarsest mesh, mm (default 4)")
      ->check(CLI::Range(0.2, 50.0));
  sub->add_option("--ratio", opts->ratio, "refinement ratio between levels (default 1.5)")
      ->check(CLI::Range(1.05, 4.0));
  sub->add_option("--out", opts->out, "write convergence.json and convergence.md here");
  sub->add_option("--fe", opts->fe,
                  "solid (remeshed and solved whole at each level) or solid_reduced (the same links as "
                  "superelements: the same stiffness, the levels kept in the superelement cache); default solid")
      ->check(CLI::IsMember({"solid", "solid_reduced"}));
  add_superelement_cache_option(*sub, opts->superelement_cache);
  add_limit_option(*sub, opts->allow_limit_violations);
  sub->callback([opts]() { run_convergence(*opts); });
}

}  // namespace pkm::apps
