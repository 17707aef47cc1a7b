#pragma once
// Atomic file output: write to a temporary file beside the target, flush, then rename over
// the target, so a crash or Ctrl-C leaves either the old file or the complete new one.
#include <functional>
#include <ostream>
#include <string>

namespace pkm::core {

/// Calls `write` with a stream on "<path>.tmp.<pid>", then renames it to `path`. Throws
/// core::Error of kind io naming `path` and the OS reason (no space left, read-only, not a
/// directory) when the file cannot be written; the temporary is removed and the old file kept.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Renames a finished temporary file over `path` (for writers that need a file name,
/// such as VTK's). Throws core::Error of kind io naming both paths on failure.
void commit_temporary(const std::string& temporary_path, const std::string& path);

/// Creates folder `path` and its parents (nothing when it exists). Throws core::Error of kind io
/// naming the folder and the OS reason (a file in the way, read-only, no space).
void create_folders(const std::string& path);

/// The temporary name write_file_atomically would use for `path`.
[[nodiscard]] std::string temporary_path_for(const std::string& path);

}  // namespace pkm::core
