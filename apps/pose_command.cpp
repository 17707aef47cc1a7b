// `pkmfem pose CASE`: the leg at the case's pose.
#include <fmt/core.h>
#include <iostream>

#include "apps/command_line.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "postproc/pose_report.hpp"

namespace pkm::apps {

void register_pose_command(CLI::App& app) {
  auto opts = std::make_shared<CaseOptions>();
  auto* sub =
      app.add_subcommand("pose", "strokes, parasitic motions, joint frames and limit margins at the case's pose");
  add_case_options(*sub, *opts);
  sub->callback([opts]() {
    const auto c = casefile::load_case(opts->case_path, opts->overrides);
    const auto state = casefile::resolve_state(c);
    if (opts->json) {
      auto j = json_envelope("pose", *opts);
      j["result"] = postproc::pose_json(c.mechanism, state);
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << fmt::format("case {} ({})\n", c.name, c.path) << postproc::pose_text(c.mechanism, state);
    }
  });
}

}  // namespace pkm::apps
