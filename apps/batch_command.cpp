// `pkmfem batch CASE --out DIR`: every pose of the case's [study] through the models it names,
// into a resumable results store (docs/batch.md). Under mpirun the poses are spread over the
// ranks (batch/mpi_runner.hpp); otherwise over --jobs local threads.
#include <fmt/core.h>

#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>

#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/mpi_launch.hpp"
#include "apps/superelement_option.hpp"
#include "batch/batch_runner.hpp"
#include "batch/mpi_runner.hpp"
#include "batch/stop_request.hpp"
#include "casefile/case_file.hpp"
#include "core/error.hpp"

namespace pkm::apps {

namespace {

struct BatchCliOptions {
  CaseOptions cases;
  std::string out;
  unsigned jobs = 1;
  std::optional<std::int64_t> max_new_poses;  ///< absent: no limit
  std::string progress = "auto";
  bool quiet = false;
  int ranks = 0;  ///< 0: this process (or the ranks mpirun started)
  std::string superelement_cache;
};

// The batch command line again, without --ranks: what each rank runs.
std::vector<std::string> rank_arguments(const BatchCliOptions& o) {
  std::vector<std::string> a{"batch",  o.cases.case_path,      "--out",      o.out,
                             "--jobs", std::to_string(o.jobs), "--progress", o.progress};
  for (const auto& s : o.cases.overrides) a.insert(a.end(), {"--set", s});
  if (o.max_new_poses) a.insert(a.end(), {"--max-poses", std::to_string(*o.max_new_poses)});
  if (o.quiet) a.emplace_back("--quiet");
  if (!o.superelement_cache.empty()) a.insert(a.end(), {"--superelement-cache", o.superelement_cache});
  if (o.cases.json) a.emplace_back("--json");
  return a;
}

}  // namespace

void register_batch_command(CLI::App& app) {
  auto opts = std::make_shared<BatchCliOptions>();
  auto* sub = app.add_subcommand("batch", std::string(fe_command_description("batch")));
  add_case_options(*sub, opts->cases);
  sub->add_option("--out", opts->out, "results folder (created; a rerun skips the poses it holds)")->required();
  sub->add_option("--jobs", opts->jobs, "worker threads in this process (0: all cores; default 1)")
      ->check(CLI::Range(0U, 1024U));
  sub->add_option("--max-poses", opts->max_new_poses,
                  "stop after this many newly evaluated poses (at least 1), as if interrupted; default: no limit")
      ->check(CLI::Range(std::int64_t{1}, std::numeric_limits<std::int64_t>::max()));
  sub->add_option("--progress", opts->progress,
                  "auto (a redrawn line on a terminal, plain lines otherwise), line, "
                  "plain")
      ->check(CLI::IsMember({"auto", "line", "plain"}));
  sub->add_flag("--quiet", opts->quiet, "no progress or summary on stderr");
  sub->add_option("--ranks", opts->ranks,
                  "run over N MPI ranks on this machine: pkmfem starts mpirun itself, and Ctrl-C then stops the "
                  "job cleanly (exit 4) as it does a single process")
      ->check(CLI::Range(2, 1024));
  add_superelement_cache_option(*sub, opts->superelement_cache);
  sub->callback([opts]() {
    if (opts->ranks > 0) {
      if (batch::launched_by_mpi()) {
        throw core::Error(core::ErrorKind::input, "batch: --ranks starts mpirun itself; under mpirun give no --ranks");
      }
      const int status = run_under_mpirun(opts->ranks, rank_arguments(*opts));
      if (status != 0) throw CLI::RuntimeError(status);
      return;
    }
    batch::install_stop_handlers();  // before the case is read: a signal in the first second stops cleanly
    apply_superelement_cache_option(opts->superelement_cache);
    const auto c = casefile::load_case(opts->cases.case_path, opts->cases.overrides);
    batch::BatchOptions o;
    o.jobs = opts->jobs;
    o.max_new_poses = static_cast<std::size_t>(opts->max_new_poses.value_or(0));  // 0: no limit
    o.progress = opts->progress == "auto" ? -1 : opts->progress == "line" ? 1 : 0;
    o.log = opts->quiet ? nullptr : &std::cerr;
    std::optional<batch::BatchSummary> summary;
    if (batch::launched_by_mpi()) {
      summary = batch::run_batch_mpi(c, opts->out, o);
      if (!summary) return;  // ranks >= 1 print nothing
    } else {
      summary = batch::run_batch(c, opts->out, o);
    }
    if (opts->cases.json) {
      auto j = json_envelope("batch", opts->cases);
      j["result"] = summary->to_json();
      j["result"]["out"] = opts->out;
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << fmt::format(
          "{}: {} poses ({} distinct): {} ok, {} partial, {} failed, {} remaining; {} evaluated, {} "
          "skipped\n",
          opts->out, summary->poses, summary->distinct, summary->ok, summary->partial, summary->failed,
          summary->remaining, summary->evaluated, summary->skipped);
    }
    if (summary->remaining > 0) throw CLI::RuntimeError(4);  // interrupted: rerun to finish
  });
}

}  // namespace pkm::apps
