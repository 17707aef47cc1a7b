#pragma once
// Shared conventions of every `pkmfem` subcommand: a case file as the argument, repeated
// `--set key=value` overrides, `--json` for machine-readable output on stdout.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pkm::apps {

struct CaseOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  bool json = false;
};

/// Adds CASE, --set and --json to a subcommand.
void add_case_options(CLI::App& sub, CaseOptions& o);

/// The JSON envelope every subcommand prints: program, version, command, case, units.
[[nodiscard]] nlohmann::json json_envelope(const std::string& command, const CaseOptions& o);

void register_pose_command(CLI::App& app);
void register_workspace_command(CLI::App& app);
void register_compare_command(CLI::App& app);
void register_convergence_command(CLI::App& app);
void register_analytic_command(CLI::App& app);
void register_sensitivity_command(CLI::App& app);
void register_batch_command(CLI::App& app);
void register_report_command(CLI::App& app);
void register_joints_command(CLI::App& app);

}  // namespace pkm::apps
