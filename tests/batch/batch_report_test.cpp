// The report's numbers are the store's: every 6x6 entry of the HTML tables at the chosen
// poses equals the record's value, and the per-entry statistics equal a recomputation from
// the records.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "batch/batch_runner.hpp"
#include "batch/report_data.hpp"
#include "batch/result_store.hpp"
#include "batch_test_support.hpp"
#include "casefile/case_file.hpp"
#include "postproc/report_builder.hpp"

namespace {

using namespace pkm;

// The numbers of every data-value="..." attribute in `html`, in order (no std::regex: GCC 12
// warns inside it under the sanitizers).
std::vector<double> data_values(const std::string& html) {
  std::vector<double> out;
  const std::string tag = "data-value=\"";
  for (std::size_t at = html.find(tag); at != std::string::npos; at = html.find(tag, at + 1)) {
    const std::size_t begin = at + tag.size();
    out.push_back(std::stod(html.substr(begin, html.find('"', begin) - begin)));
  }
  return out;
}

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
  const auto c = casefile::parse_case(test::config1_with_study(kStudy), "report_test.toml");
  const std::string dir = test::fresh_dir("report");
  (void)batch::run_batch(c, dir, {});
  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 9U);

  batch::ReportInput in = test::report_input(dir);
  // Two poses chosen by the user besides the automatic ones (centre, largest difference).
  in.chosen_poses = {"grid:0", "grid:8"};
  postproc::ReportOptions o;
  o.out_dir = dir + "/report";
  o.figures = false;
  const auto result = postproc::write_report(batch::report_data(in), o);
  std::ifstream f(result.html_path);
  std::stringstream buffer;
  buffer << f.rdbuf();
  const std::string html = buffer.str();

  // 6x6 tables: <table data-pose="KEY" data-model="M"> ... data-value="v" x36.
  const std::string pose_tag = "<table data-pose=\"";
  std::set<std::string> poses_shown;
  for (std::size_t start = html.find(pose_tag); start != std::string::npos; start = html.find(pose_tag, start + 1))
    poses_shown.insert(html.substr(start + pose_tag.size(), 16));
  for (const auto& key : poses_shown) {
    const auto& r = records.at(key);
    for (const std::string model : {"analytic_paper", "fe_beam"}) {
      const std::size_t at = html.find(pose_tag + key + "\" data-model=\"" + model + "\">");
      ASSERT_NE(at, std::string::npos) << key << " " << model;
      const auto values = data_values(html.substr(at, html.find("</table>", at) - at));
      ASSERT_EQ(values.size(), 36U);
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j)
          EXPECT_EQ(values[static_cast<std::size_t>(6 * i + j)], r["models"][model]["k"][i][j].get<double>());
      }
    }
  }
  EXPECT_GE(poses_shown.size(), 3U);
  for (const int index : {0, 8}) {
    std::string key;
    for (const auto& p : in.study["poses"])
      if (p["index"] == index) key = p["key"];
    EXPECT_EQ(poses_shown.count(key), 1U) << "chosen pose grid:" << index << " not shown";
  }

  // Statistics table: min, max, mean, max |relative difference| of each diagonal entry.
  const std::size_t at = html.find(R"(data-set="grid" data-comparison="fe_beam:analytic_paper")");
  ASSERT_NE(at, std::string::npos);
  const std::string table = html.substr(at, html.find("</table>", at) - at);
  const char* names[] = {"kx", "ky", "kz", "ku", "kv", "kw"};
  for (int d = 0; d < 6; ++d) {
    const std::size_t row = table.find(std::string("<tr><th>") + names[d] + "</th>");
    ASSERT_NE(row, std::string::npos) << names[d];
    const auto cells = data_values(table.substr(row, table.find("</tr>", row) - row));
    ASSERT_EQ(cells.size(), 4U);
    double lo = INFINITY, hi = -INFINITY, max_abs = 0.0;
    for (const auto& [key, r] : records) {
      // Independent recomputation from the two stored matrices.
      const double fe = r["models"]["fe_beam"]["k"][d][d], an = r["models"]["analytic_paper"]["k"][d][d];
      const double rel = (fe - an) / std::abs(an);
      lo = std::min(lo, rel), hi = std::max(hi, rel), max_abs = std::max(max_abs, std::abs(rel));
    }
    double mean = 0.0;
    for (const auto& [key, r] : records) {
      const double fe = r["models"]["fe_beam"]["k"][d][d], an = r["models"]["analytic_paper"]["k"][d][d];
      mean += (fe - an) / std::abs(an) / static_cast<double>(records.size());
    }
    EXPECT_NEAR(cells[2], mean, 1e-13 * max_abs + 1e-300) << d;
    EXPECT_NEAR(cells[0], lo, 1e-14 * std::abs(lo) + 1e-300) << d;
    EXPECT_NEAR(cells[1], hi, 1e-14 * std::abs(hi) + 1e-300) << d;
    EXPECT_NEAR(cells[3], max_abs, 1e-14 * max_abs + 1e-300) << d;
  }
  // Counts.
  EXPECT_NE(html.find(R"(<tr><th>poses ok</th><td class="l" data-value="9">)"), std::string::npos);

  // report.md is the same document: each row of the statistics table with the HTML's rounded texts.
  std::ifstream md_file(result.markdown_path);
  std::stringstream md;
  md << md_file.rdbuf();
  for (int d = 0; d < 6; ++d) {
    const std::size_t row = table.find(std::string("<tr><th>") + names[d] + "</th>");
    const std::string tr = table.substr(row, table.find("</tr>", row) - row);
    std::string expected = fmt::format("| {} |", names[d]);
    for (std::size_t p = tr.find("<td"); p != std::string::npos; p = tr.find("<td", p + 1)) {
      const std::size_t text = tr.find('>', p) + 1;
      expected += fmt::format(" {} |", tr.substr(text, tr.find("</td>", text) - text));
    }
    EXPECT_NE(md.str().find(expected + "\n"), std::string::npos) << expected;
  }
}

// The sensitivity maps of report_data are the records reduced: per model, entry and pose the
// elasticity p/K dK/dp from the record's derivative, input value and K, the dominant input (the
// largest |elasticity| above 1e-9), sd/|K| and the entry at the spread's centres.
TEST(BatchReport, TheSensitivityMapsAreTheRecordsReduced) {
  std::ifstream file(std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml");
  std::stringstream text;
  text << file.rdbuf();
  std::string toml = text.str();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"grid = [37, 73]", "grid = [3, 3]"},
                                 {"models = [\"analytic_paper\", \"analytic_consistent\", \"fe_beam\"]",
                                  "models = [\"analytic_paper\", \"analytic_consistent\"]"}}) {
    const auto at = toml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    toml.replace(at, from.size(), to);
  }
  const auto c = casefile::parse_case(toml, "sensitivity_report_test.toml");
  const std::string dir = test::fresh_dir("report_sensitivity");
  (void)batch::run_batch(c, dir, {});
  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 9U);
  batch::ReportInput in = test::report_input(dir);
  const auto data = batch::report_data(in);
  ASSERT_EQ(data["sets"].size(), 1U);
  const auto& maps = data["sets"][0]["sensitivity"];
  std::vector<std::string> keys;  // the set's poses in grid order
  for (const auto& p : in.study["poses"]) keys.push_back(p["key"]);
  int checked = 0;
  for (const std::string model : {"analytic_paper", "analytic_consistent"}) {
    ASSERT_TRUE(maps.contains(model)) << model;
    const auto& m = maps[model];
    ASSERT_TRUE(m.contains("centre") && m.contains("relative_sd")) << model;
    for (int d = 0; d < 6; ++d) {
      const std::string name = fmt::format("K{0}{0}", d + 1);
      for (std::size_t p = 0; p < keys.size(); ++p) {
        const auto& r = records.at(keys[p])["models"][model];
        const auto& s = r["sensitivity"];
        const double k = r["k"][d][d].get<double>();
        double best = 1e-9;
        nlohmann::json best_input = nullptr;
        for (std::size_t i = 0; i < s["input_values"].size(); ++i) {
          const double e = s["derivatives"][name][i].get<double>() * s["input_values"][i].get<double>() / k;
          EXPECT_NEAR(m["elasticity"][d][i][p].get<double>(), e, 1e-14 * std::abs(e) + 1e-300) << model << name;
          if (std::abs(e) > best) best = std::abs(e), best_input = i;
        }
        EXPECT_EQ(m["dominant"][d][p], best_input) << model << " " << name << " pose " << p;
        const double centre = s["first_order_centre"][name].get<double>();
        EXPECT_EQ(m["centre"][d][p].get<double>(), centre) << model << name;
        EXPECT_NEAR(m["relative_sd"][d][p].get<double>(), s["first_order_sd"][name].get<double>() / std::abs(centre),
                    1e-15 * std::abs(m["relative_sd"][d][p].get<double>()))
            << model << name;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 2 * 6 * 9);
}

TEST(BatchReport, TheMonteCarloMapsAreTheRecordsReduced) {
  // 3 x 3 grid, 200 samples per pose: the report's MC sd over the first-order sd, the MC mean's
  // shift from K at the centres in first-order sds and the percentiles are the records'; the
  // analytic models differentiate every input.
  std::ifstream file(std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml");
  std::stringstream text;
  text << file.rdbuf();
  std::string toml = text.str();
  const std::string from = "grid = [37, 73]";
  const auto at = toml.find(from);
  ASSERT_NE(at, std::string::npos);
  toml.replace(at, from.size(), "grid = [3, 3]");
  const auto c = casefile::parse_case(
      toml, "monte_carlo_report_test.toml",
      {"study.models=[\"analytic_paper\", \"analytic_consistent\"]", "study.monte_carlo_samples=200"});
  const std::string dir = test::fresh_dir("report_monte_carlo");
  (void)batch::run_batch(c, dir, {});
  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 9U);
  batch::ReportInput in = test::report_input(dir);
  const auto data = batch::report_data(in);
  const auto& maps = data["sets"][0]["sensitivity"];
  std::vector<std::string> keys;
  for (const auto& p : in.study["poses"]) keys.push_back(p["key"]);
  int checked = 0;
  for (const std::string model : {"analytic_paper", "analytic_consistent"}) {
    const auto& m = maps[model];
    EXPECT_EQ(m["not_differentiated"], nlohmann::json::array()) << model;
    const auto& mc = m["monte_carlo"];
    EXPECT_EQ(mc["samples"], 200) << model;
    EXPECT_EQ(mc["failed_samples"], 0) << model;
    for (int d = 0; d < 6; ++d) {
      const std::string name = fmt::format("K{0}{0}", d + 1);
      for (std::size_t p = 0; p < keys.size(); ++p) {
        const auto& s = records.at(keys[p])["models"][model]["sensitivity"];
        const auto& r = s["monte_carlo"]["responses"][name];
        const double fo = s["first_order_sd"][name].get<double>(), centre = s["first_order_centre"][name].get<double>();
        const double sd = r["sd"].get<double>(), mean = r["mean"].get<double>();
        if (fo > 0.0) {
          EXPECT_NEAR(mc["sd_ratio"][d][p].get<double>(), sd / fo, 1e-14 * sd / fo) << model << name;
          EXPECT_NEAR(mc["mean_shift"][d][p].get<double>(), (mean - centre) / fo, 1e-12 * std::abs(centre) / fo)
              << model << name;
        } else {  // an entry the spread does not move (K66: neither Ksp nor Krp)
          EXPECT_TRUE(mc["sd_ratio"][d][p].is_null()) << model << name;
          EXPECT_TRUE(mc["mean_shift"][d][p].is_null()) << model << name;
        }
        EXPECT_NEAR(mc["relative_sd"][d][p].get<double>(), sd / std::abs(centre), 1e-14 * sd / std::abs(centre))
            << model << name;
        EXPECT_EQ(mc["p025"][d][p].get<double>(), r["p025"].get<double>()) << model << name;
        EXPECT_EQ(mc["p975"][d][p].get<double>(), r["p975"].get<double>()) << model << name;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 2 * 6 * 9);
}

TEST(BatchReport, ChosenPosesAreValidatedWithTheValue) {
  const auto c = casefile::parse_case(test::config1_with_study(kStudy), "report_test.toml");
  const std::string dir = test::fresh_dir("report_chosen");
  (void)batch::run_batch(c, dir, {});
  batch::ReportInput in = test::report_input(dir);
  const std::vector<std::pair<std::string, std::string>> bad = {{"grid:9", "index 9 is outside set \"grid\" (0 to 8)"},
                                                                {"edge:1", "no pose set \"edge\""},
                                                                {"grid", "expected SET:INDEX"},
                                                                {"grid:1x", "expected SET:INDEX"}};
  for (const auto& [value, message] : bad) {
    in.chosen_poses = {value};
    try {
      (void)batch::report_data(in);
      ADD_FAILURE() << value << " accepted";
    } catch (const core::Error& e) {
      EXPECT_EQ(e.kind(), core::ErrorKind::input) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(value), std::string::npos) << e.what();
    }
  }
  in.chosen_poses = {"grid:4"};
  const auto data = batch::report_data(in);
  int chosen = 0;
  for (const auto& p : data["chosen"]) chosen += p["why"] == "chosen (--pose)" && p["index"] == 4 ? 1 : 0;
  EXPECT_EQ(chosen, 1);
}

}  // namespace
