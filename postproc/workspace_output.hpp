#pragma once
// Output of `pkmfem workspace`: the summary (text, JSON) and the point cloud (CSV).
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/workspace.hpp"

namespace pkm::postproc {

[[nodiscard]] nlohmann::json workspace_json(const geometry::WorkspaceOptions& o, const geometry::WorkspaceResult& r);
[[nodiscard]] std::string workspace_text(const geometry::WorkspaceOptions& o, const geometry::WorkspaceResult& r);

/// The feasible points as CSV (header line; q in rad and m, tip in m), written atomically.
void write_workspace_csv(const std::string& path, const geometry::WorkspaceOptions& o,
                         const geometry::WorkspaceResult& r);

}  // namespace pkm::postproc
