#include "apps/command_line.hpp"

namespace pkm::apps {

void add_case_options(CLI::App& sub, CaseOptions& o) {
  sub.add_option("case", o.case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
  sub.add_option("--set", o.overrides,
                 "override a key of the case file, TOML syntax, repeatable (e.g. --set pose.beta_deg=5)")
      ->take_all();
  sub.add_flag("--json", o.json, "print a machine-readable JSON result on stdout (docs/user-guide.md)");
}

nlohmann::json json_envelope(const std::string& command, const CaseOptions& o) {
  return {{"program", "pkmfem"},      {"version", PKMFEM_VERSION},
          {"command", command},       {"case", o.case_path},
          {"overrides", o.overrides}, {"units", "SI (m, rad, N, N/m, N m/rad); the unit of each field is in its name"}};
}

}  // namespace pkm::apps
