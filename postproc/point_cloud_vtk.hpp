#pragma once
// The workspace point cloud as a VTK XML PolyData file (.vtp) for ParaView.
#include <string>

#include "geometry/workspace.hpp"

namespace pkm::postproc {

/// Writes the feasible end-link tips as vertices (binary, zlib-compressed), with the
/// independent coordinates q as point-data arrays named after them (rad, m). Atomic.
void write_workspace_vtp(const std::string& path, const geometry::WorkspaceOptions& o,
                         const geometry::WorkspaceResult& r);

}  // namespace pkm::postproc
