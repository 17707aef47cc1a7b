#include "batch_test_support.hpp"
#include "tests/support/temp_folder.hpp"

#include <gtest/gtest.h>

#include "batch/pose_record.hpp"
#include "batch/result_store.hpp"

#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pkm::test {

namespace fs = std::filesystem;

std::string config1_with_study(const std::string& study) {
  std::ifstream in(std::string(PKM_SOURCE_DIR) + "/cases/config1_subworkspace.toml");
  std::stringstream b;
  b << in.rdbuf();
  const std::string text = b.str();
  const auto at = text.find("\n[study]");
  if (at == std::string::npos) throw std::runtime_error("config1_subworkspace.toml has no [study]");
  return text.substr(0, at + 1) + study;
}

core::Matrix6 matrix_of(const nlohmann::json& k) {
  core::Matrix6 m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) m(i, j) = k[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  return m;
}

core::Vector6 ascending_eigenvalues(const core::Matrix6& k) {
  return Eigen::SelfAdjointEigenSolver<core::Matrix6>(0.5 * (k + k.transpose()), Eigen::EigenvaluesOnly).eigenvalues();
}

namespace {
// Removes the folders fresh_dir made when the test program ends (PKM_KEEP_TEST_DIRS keeps them).
struct Cleanup {
  std::vector<fs::path> dirs;
  ~Cleanup() {
    if (std::getenv("PKM_KEEP_TEST_DIRS") != nullptr) return;
    std::error_code ec;
    for (const auto& d : dirs) fs::remove_all(d, ec);
  }
};
Cleanup& cleanup() {
  static Cleanup c;
  return c;
}
}  // namespace

std::string fresh_dir(const std::string& tag) {
  const fs::path p = pkm::testing::fresh_temp_path("batch-" + tag);
  cleanup().dirs.push_back(p);
  return p.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream o(path);
  o << text;
}

batch::ReportInput report_input(const std::string& dir) {
  batch::ReportInput in;
  const auto store = batch::ResultStore::open_existing(dir);
  in.study = store.read_study();
  for (const auto& p : in.study["poses"]) in.records.emplace(p["key"], store.read_record(p["key"]));
  return in;
}

std::map<std::string, nlohmann::json> read_records(const std::string& dir) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "records")) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    auto j = nlohmann::json::parse(in);
    // Every record a test reads passes through its typed mapping unchanged, as text.
    EXPECT_EQ(pkm::batch::to_json(pkm::batch::pose_record_from_json(j)).dump(), j.dump()) << e.path();
    j.erase("timings");
    out.emplace(e.path().stem().string(), j);
  }
  return out;
}

std::vector<std::string> csv_without_timings(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "results.csv");
  std::vector<std::string> lines;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    // Split on commas outside quotes.
    std::vector<std::string> cells;
    std::string cur;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        cells.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    cells.push_back(cur);
    if (keep.empty()) {
      for (const auto& h : cells) keep.push_back(h.size() < 8 || h.substr(h.size() - 8) != "_seconds");
    }
    std::string kept;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i < keep.size() && keep[i]) kept += cells[i] + ",";
    }
    lines.push_back(kept);
  }
  return lines;
}

}  // namespace pkm::test
