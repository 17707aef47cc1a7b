#pragma once
// Shared helpers of the batch tests: a small study case, temporary folders, store reading.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "batch/report_data.hpp"
#include "core/matrix6.hpp"

namespace pkm::test {

/// cases/config1_subworkspace.toml with its [study] replaced by `study` (TOML text).
[[nodiscard]] std::string config1_with_study(const std::string& study);

/// A fresh empty folder under the system temp dir, unique per call.
[[nodiscard]] std::string fresh_dir(const std::string& tag);

/// Writes `text` to `path`.
void write_text(const std::string& path, const std::string& text);

/// Every record of DIR/records by key, timings removed, parsed independently of ResultStore
/// (each is also checked to pass through batch::PoseRecord unchanged: a test failure if not).
[[nodiscard]] std::map<std::string, nlohmann::json> read_records(const std::string& dir);

/// The report's input from the store in DIR (batch::ResultStore): its study and the record of
/// every pose, no chosen poses.
[[nodiscard]] batch::ReportInput report_input(const std::string& dir);

/// A record's 6x6 ("k" of a model, row-major arrays).
[[nodiscard]] core::Matrix6 matrix_of(const nlohmann::json& k);

/// The eigenvalues of the symmetric part of `k`, ascending.
[[nodiscard]] core::Vector6 ascending_eigenvalues(const core::Matrix6& k);

/// The lines of DIR/results.csv with the timing columns (*_seconds) dropped.
[[nodiscard]] std::vector<std::string> csv_without_timings(const std::string& dir);

}  // namespace pkm::test
