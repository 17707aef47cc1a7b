// `pkmfem workspace CASE`: the Monte-Carlo workspace of Section 2.3.
#include <fmt/core.h>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "apps/command_line.hpp"
#include "casefile/case_file.hpp"
#include "core/stopwatch.hpp"
#include "postproc/point_cloud_vtk.hpp"
#include "postproc/workspace_output.hpp"

namespace pkm::apps {

namespace {
struct WorkspaceCliOptions {
  CaseOptions base;
  // Given on the command line, these are the case's keys [workspace] samples and seed (as
  // --set workspace.samples=N): one parser, one range and one message for both ways in.
  std::optional<std::string> samples;
  std::optional<std::string> seed;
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
  sub->add_option("--samples", opts->samples,
                  "number of samples, 1 to 1e9 (sets the case's [workspace] samples; default 300000)");
  sub->add_option("--seed", opts->seed, "random seed, 0 to 2^63-1 (sets the case's [workspace] seed)");
  sub->add_option("--configuration", opts->configuration, "I, III or both")->check(CLI::IsMember({"I", "III", "both"}));
  sub->add_option("--out", opts->out_dir, "write workspace_config<I|III>.csv and .vtp (ParaView) into this folder");
  sub->callback([opts]() {
    std::vector<std::string> overrides = opts->base.overrides;
    if (opts->samples) overrides.push_back("workspace.samples=" + *opts->samples);
    if (opts->seed) overrides.push_back("workspace.seed=" + *opts->seed);
    const auto c = casefile::load_case(opts->base.case_path, overrides);
    std::vector<geometry::Configuration> confs;
    if (opts->configuration != "III") confs.push_back(geometry::Configuration::I);
    if (opts->configuration != "I") confs.push_back(geometry::Configuration::III);
    auto j = json_envelope("workspace", opts->base);
    for (const auto conf : confs) {
      geometry::WorkspaceOptions w;
      w.configuration = conf;
      w.samples = c.workspace.samples;
      w.seed = c.workspace.seed;
      // The case's sampling box is given in its pose configuration's coordinates.
      w.box = (c.workspace.box && conf == c.pose.configuration) ? *c.workspace.box
                                                                : geometry::default_workspace_box(c.mechanism, conf);
      w.keep_points = !opts->out_dir.empty();
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = geometry::sample_workspace(c.mechanism, w);
      const double seconds = core::seconds_since(t0);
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
