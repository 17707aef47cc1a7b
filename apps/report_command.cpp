// `pkmfem report DIR`: a results store (pkmfem batch) as a self-contained HTML report with
// the same figures as PNG and SVG files (docs/batch.md, "Report").
#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/joint_value_json.hpp"
#include "batch/report_data.hpp"
#include "batch/result_store.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "joints/joint_k10_change.hpp"
#include "postproc/report_builder.hpp"

namespace pkm::apps {

namespace {

struct ReportCliOptions {
  std::string dir;
  std::string out;
  bool no_figures = false;
  bool json = false;
  std::vector<std::string> poses;
  std::vector<std::string> convergence;
  std::string joints;
};

// The joint stiffness file (pkmfem joints) as the report shows it: the values that replaced
// Ksp and Krp, against the paper's, and each direction's refinement levels.
nlohmann::json joint_extraction_json(const std::string& path) {
  const casefile::JointStiffnessFile f = casefile::read_joint_stiffness_file(path);
  nlohmann::json j = {{"source", path},
                      {"interface", f.interface_model},
                      {"loading", f.loading},
                      {"levels", f.levels},
                      {"refinement_ratio", f.refinement_ratio},
                      {"case_file", f.case_file},
                      {"pkmfem_version", f.pkmfem_version},
                      {"ksp", joint_value_json(f.ksp, joints::kPaperKsp)},
                      {"krp", joint_value_json(f.krp, joints::kPaperKrp)},
                      {"directions", nlohmann::json::array()}};
  for (const auto& d : f.convergence) {
    j["directions"].push_back(
        {{"joint", mesh::name(mesh::joint_of(d.direction))},
         {"direction", mesh::name(d.direction)},
         {"dofs", d.dofs},
         {"element_size_m", d.element_size_m},
         {"k_n_per_m", d.k_n_per_m},
         {"observed_order", d.monotone ? nlohmann::json(d.observed_order) : nlohmann::json(nullptr)},
         {"value_n_per_m", d.value_n_per_m()},
         {"value_source", casefile::name(d.value_source())}});
  }
  return j;
}

}  // namespace

void register_report_command(CLI::App& app) {
  auto opts = std::make_shared<ReportCliOptions>();
  auto* sub = app.add_subcommand("report", std::string(fe_command_description("report")));
  sub->add_option("dir", opts->dir, "results folder written by pkmfem batch")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", opts->out, "report folder (default DIR/report)");
  sub->add_option("--pose", opts->poses,
                  "also show this pose in full (6x6 tables and heat maps): SET:INDEX, repeatable")
      ->type_name("SET:INDEX");
  sub->add_option("--convergence", opts->convergence,
                  "include this mesh-convergence study (convergence.json of pkmfem convergence --out); "
                  "default DIR/convergence/convergence.json when present")
      ->check(CLI::ExistingFile);
  sub->add_option("--joints", opts->joints,
                  "include this joint stiffness file (pkmfem joints); default: the one the batch's case used "
                  "([physical] joint_stiffness_file)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--no-figures", opts->no_figures, "tables only: do not run the plotting script");
  sub->add_flag("--json", opts->json, "print a machine-readable JSON result on stdout");
  sub->callback([opts]() {
    batch::ReportInput in;
    {
      const auto store = batch::ResultStore::open_existing(opts->dir);
      in.study = store.read_study();
      for (const auto& p : in.study.at("poses")) {
        const std::string key = p.at("key").get<std::string>();
        if (in.records.count(key) == 0 && store.has(key)) in.records.emplace(key, store.read_record(key));
      }
    }
    in.chosen_poses = opts->poses;
    std::vector<std::string> convergence = opts->convergence;
    const auto default_convergence = std::filesystem::path(opts->dir) / "convergence" / "convergence.json";
    if (convergence.empty() && std::filesystem::exists(default_convergence)) {
      convergence.push_back(default_convergence.string());
    }
    for (const auto& f : convergence) in.convergence.push_back(postproc::read_convergence_document(f));
    std::string joints = opts->joints;
    if (joints.empty()) joints = in.study.value("joint_stiffness_file", "");
    if (!joints.empty()) {
      if (!std::filesystem::exists(joints)) {
        throw core::Error(core::ErrorKind::input, "the batch's case used the joint stiffness file " + joints +
                                                      ", which no longer exists (give --joints FILE)");
      }
      in.joints = joint_extraction_json(joints);
    }
    postproc::ReportOptions o;
    o.out_dir = opts->out.empty() ? (std::filesystem::path(opts->dir) / "report").string() : opts->out;
    o.figures = !opts->no_figures;
    o.store_dir = opts->dir;
    o.program_version = PKMFEM_VERSION;
#ifdef PKM_SOURCE_DIR
    o.source_dir = PKM_SOURCE_DIR;
#endif
    const auto data = batch::report_data(in);
    postproc::ReportResult result;
    try {
      result = postproc::write_report(data, o);
    } catch (const core::Error& e) {
      // The default folder is inside the store, which may be read-only (an archive).
      if (e.kind() != core::ErrorKind::io || !opts->out.empty()) throw;
      throw core::Error(core::ErrorKind::io,
                        std::string(e.what()) + " (the report goes into DIR/report by default: give --out DIR)");
    }
    if (opts->json) {
      nlohmann::json j = {
          {"program", "pkmfem"}, {"version", PKMFEM_VERSION}, {"command", "report"}, {"dir", opts->dir}};
      j["result"] = result.to_json();
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << fmt::format("{}: report {} and {} ({} figures{})\n", opts->dir, result.html_path,
                               result.markdown_path, result.figures.size(),
                               result.figure_note.empty() ? "" : "; " + result.figure_note);
    }
  });
}

}  // namespace pkm::apps
