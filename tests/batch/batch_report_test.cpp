// The report's numbers are the store's: every 6x6 entry of the HTML tables at the chosen
// poses equals the record's value, and the per-entry statistics equal a recomputation from
// the records.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "batch_test_support.hpp"
#include "cases/batch_runner.hpp"
#include "cases/case_file.hpp"
#include "cases/result_store.hpp"
#include "postproc/report_builder.hpp"

namespace {

using namespace pkm;

const std::string kStudy = R"(
[study]
models = ["analytic_paper", "fe_beam"]
check_limits = false

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [3, 3]
)";

TEST(BatchReport, NumbersEqualTheStore) {
  const auto c = cases::parse_case(test::config1_with_study(kStudy), "report_test.toml");
  const std::string dir = test::fresh_dir("report");
  (void)cases::run_batch(c, dir, {});
  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 9U);

  postproc::ReportInput in;
  const auto store = cases::ResultStore::open_existing(dir);
  in.study = store.read_study();
  for (const auto& p : in.study["poses"]) in.records.emplace(p["key"], store.read_record(p["key"]));
  postproc::ReportOptions o;
  o.out_dir = dir + "/report";
  o.figures = false;
  const auto result = postproc::write_report(in, o);
  std::ifstream f(result.html_path);
  std::stringstream buffer;
  buffer << f.rdbuf();
  const std::string html = buffer.str();

  // 6x6 tables: <div class="pose" data-key="K"> <div data-model="M"> ... data-value="v" x36.
  const std::regex pose_re(R"re(<div class="pose" data-key="([0-9a-f]{16})">)re");
  int poses_checked = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), pose_re); it != std::sregex_iterator(); ++it) {
    const std::string key = (*it)[1];
    const auto& r = records.at(key);
    const std::size_t start = static_cast<std::size_t>(it->position());
    for (const std::string model : {"analytic_paper", "fe_beam"}) {
      const std::size_t at = html.find("<div data-model=\"" + model + "\">", start);
      ASSERT_NE(at, std::string::npos);
      const std::size_t end = html.find("</table>", at);
      const std::string table = html.substr(at, end - at);
      const std::regex v_re(R"re(data-value="([^"]+)")re");
      std::vector<double> values;
      for (auto v = std::sregex_iterator(table.begin(), table.end(), v_re); v != std::sregex_iterator(); ++v) {
        values.push_back(std::stod((*v)[1]));
      }
      ASSERT_EQ(values.size(), 36U);
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) EXPECT_EQ(values[static_cast<std::size_t>(6 * i + j)], r["models"][model]["k"][i][j].get<double>());
      }
    }
    ++poses_checked;
  }
  EXPECT_GE(poses_checked, 1);

  // Statistics table: max |relative difference| of each diagonal entry over the grid.
  const std::size_t at = html.find(R"(data-set="grid" data-comparison="fe_beam:analytic_paper")");
  ASSERT_NE(at, std::string::npos);
  const std::string table = html.substr(at, html.find("</table>", at) - at);
  const std::regex row_re(R"re(<tr><th>k[xyzuvw]</th>(?:<td data-value="([^"]+)">[^<]*</td>){4}</tr>)re");
  const std::regex cell_re(R"re(data-value="([^"]+)")re");
  std::vector<std::vector<double>> rows;
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row_re); it != std::sregex_iterator(); ++it) {
    const std::string row = (*it)[0];
    std::vector<double> cells;
    for (auto v = std::sregex_iterator(row.begin(), row.end(), cell_re); v != std::sregex_iterator(); ++v) cells.push_back(std::stod((*v)[1]));
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 6U);
  for (int d = 0; d < 6; ++d) {
    double lo = INFINITY, hi = -INFINITY, max_abs = 0.0;
    for (const auto& [key, r] : records) {
      // Independent recomputation from the two stored matrices.
      const double fe = r["models"]["fe_beam"]["k"][d][d], an = r["models"]["analytic_paper"]["k"][d][d];
      const double rel = (fe - an) / std::abs(an);
      lo = std::min(lo, rel), hi = std::max(hi, rel), max_abs = std::max(max_abs, std::abs(rel));
    }
    const auto& cells = rows[static_cast<std::size_t>(d)];
    EXPECT_NEAR(cells[0], lo, 1e-14 * std::abs(lo) + 1e-300) << d;
    EXPECT_NEAR(cells[1], hi, 1e-14 * std::abs(hi) + 1e-300) << d;
    EXPECT_NEAR(cells[3], max_abs, 1e-14 * max_abs + 1e-300) << d;
  }
  // Counts.
  EXPECT_NE(html.find(R"(<tr><th>poses ok</th><td data-value="9">)"), std::string::npos);
}

}  // namespace
