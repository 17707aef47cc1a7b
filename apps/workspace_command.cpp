// `pkmfem workspace CASE`: the Monte-Carlo workspace of Section 2.3.
#include <fmt/core.h>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "apps/command_line.hpp"
#include "casefile/case_file.hpp"
#include "postproc/point_cloud_vtk.hpp"
#include "postproc/workspace_output.hpp"

namespace pkm::apps {

namespace {
struct WorkspaceCliOptions {
  CaseOptions base;
  std::optional<std::size_t> samples;
  std::optional<std::uint64_t> seed;
  std::string configuration = "both";
  std::string out_dir;
};
}  // namespace

void register_workspace_command(CLI::App& app) {
  auto opts = std::make_shared<WorkspaceCliOptions>();
  auto* sub = app.add_subcommand("workspace",
                                 "Monte-Carlo workspace (Section 2.3): feasible fraction, ranges, "
                                 "rejections per limit, point cloud");
  add_case_options(*sub, opts->base);
  sub->add_option("--samples", opts->samples, "number of samples (default: the case's [workspace] samples, 300000)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", opts->seed, "random seed (default: the case's [workspace] seed)");
  sub->add_option("--configuration", opts->configuration, "I, III or both")->check(CLI::IsMember({"I", "III", "both"}));
  sub->add_option("--out", opts->out_dir, "write workspace_config<I|III>.csv and .vtp (ParaView) into this folder");
  sub->callback([opts]() {
    const auto c = casefile::load_case(opts->base.case_path, opts->base.overrides);
    std::vector<geometry::Configuration> confs;
    if (opts->configuration != "III") confs.push_back(geometry::Configuration::I);
    if (opts->configuration != "I") confs.push_back(geometry::Configuration::III);
    auto j = json_envelope("workspace", opts->base);
    for (const auto conf : confs) {
      geometry::WorkspaceOptions w;
      w.configuration = conf;
      w.samples = opts->samples.value_or(c.workspace.samples);
      w.seed = opts->seed.value_or(c.workspace.seed);
      // The case's sampling box is given in its pose configuration's coordinates.
      w.box = (c.workspace.box && conf == c.pose.configuration) ? *c.workspace.box
                                                                : geometry::default_workspace_box(c.mechanism, conf);
      w.keep_points = !opts->out_dir.empty();
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = geometry::sample_workspace(c.mechanism, w);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      auto jr = postproc::workspace_json(w, r);
      jr["seconds"] = seconds;
      if (!opts->out_dir.empty()) {
        const std::string stem =
            (std::filesystem::path(opts->out_dir) / fmt::format("workspace_config{}", geometry::to_string(conf)))
                .string();
        postproc::write_workspace_csv(stem + ".csv", w, r);
        postproc::write_workspace_vtp(stem + ".vtp", w, r);
        jr["files"] = {stem + ".csv", stem + ".vtp"};
      }
      if (!opts->base.json) {
        std::cout << postproc::workspace_text(w, r) << fmt::format("  ({:.3f} s)\n", seconds);
        if (!opts->out_dir.empty()) {
          std::cout << fmt::format("  wrote {} and {}\n", jr["files"][0].get<std::string>(),
                                   jr["files"][1].get<std::string>());
        }
        std::cout << '\n';
      }
      j["result"].push_back(jr);
    }
    if (opts->base.json) std::cout << j.dump(2) << '\n';
  });
}

}  // namespace pkm::apps
