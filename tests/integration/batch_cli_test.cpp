// pkmfem batch through the binary: two MPI ranks equal the serial run, a rank that dies
// costs only unfinished poses (the rerun completes the same store), --jobs 2 equals --jobs 1,
// and pkmfem report makes its figures. Slow: starts mpirun.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "tests/batch/batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pkm;

const std::string kStudy = R"(
[study]
models = ["analytic_paper", "analytic_consistent", "fe_beam"]
check_limits = false

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [5, 9]

[[study.poses]]
name = "edge"
kind = "boundary"
configuration = "I"
count = 6

[study.outputs]
vtk = true
)";

int run(const std::string& cmd) {
  const int rc = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string case_file() {
  static const std::string path = [] {
    const std::string dir = test::fresh_dir("cli_case");
    fs::create_directories(dir);
    const std::string p = dir + "/study.toml";
    test::write_text(p, test::config1_with_study(kStudy));
    return p;
  }();
  return path;
}

std::string mpirun(int np) {
  return std::string(PKM_MPIRUN) + " --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " ";
}

void expect_same_store(const std::string& a, const std::string& b) {
  const auto ra = test::read_records(a), rb = test::read_records(b);
  ASSERT_EQ(ra.size(), rb.size());
  for (const auto& [key, r] : ra) {
    ASSERT_TRUE(rb.count(key)) << key;
    EXPECT_EQ(r, rb.at(key)) << key;
  }
  EXPECT_EQ(test::csv_without_timings(a), test::csv_without_timings(b));
}

TEST(BatchCli, TwoMpiRanksEqualTheSerialRun) {
  const std::string serial = test::fresh_dir("serial"), mpi = test::fresh_dir("mpi");
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + serial), 0);
  ASSERT_EQ(run(mpirun(2) + PKMFEM_BINARY + " batch " + case_file() + " --out " + mpi), 0);
  expect_same_store(serial, mpi);
  EXPECT_EQ(test::read_records(serial).size(), 45U + 6U);
  // One .pvd per pose set over its poses, beside the .vtu files.
  EXPECT_TRUE(fs::exists(mpi + "/vtk/grid.pvd"));
  EXPECT_TRUE(fs::exists(mpi + "/vtk/edge.pvd"));
}

TEST(BatchCli, ThreadsEqualTheSerialRun) {
  const std::string one = test::fresh_dir("one"), two = test::fresh_dir("two");
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + one + " --jobs 1"), 0);
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + two + " --jobs 2"), 0);
  expect_same_store(one, two);
}

TEST(BatchCli, AnUnfinishedBatchExitsFourAndARerunFinishesIt) {
  // docs/batch.md: a batch that stops with poses remaining (Ctrl-C, --max-poses) exits 4, so
  // scripts can tell "rerun me" from success (0) and from errors (1, 2, 3).
  const std::string whole = test::fresh_dir("exit4_whole"), parts = test::fresh_dir("exit4_parts");
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + whole), 0);
  EXPECT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + parts + " --max-poses 2"), 4);
  EXPECT_EQ(test::read_records(parts).size(), 2U);
  EXPECT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + parts), 0);
  expect_same_store(whole, parts);
}

TEST(BatchCli, DeadRankCostsOnlyItsUnfinishedPoses) {
  const std::string serial = test::fresh_dir("serial_d"), mpi = test::fresh_dir("mpi_d");
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + serial), 0);
  // Rank 1 exits after sending 3 records: OpenMPI ends the job.
  EXPECT_NE(
      run("PKMFEM_TEST_RANK_EXIT_AFTER=3 " + mpirun(2) + PKMFEM_BINARY + " batch " + case_file() + " --out " + mpi), 0);
  const auto partial = test::read_records(mpi);
  EXPECT_GE(partial.size(), 3U);  // what rank 1 wrote before it died is on disk
  const auto full = test::read_records(serial);
  for (const auto& [key, r] : partial) EXPECT_EQ(r, full.at(key)) << key;  // and complete
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + mpi), 0);
  expect_same_store(serial, mpi);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// RFC 4648 base64 decoded (the test's own decoder, not the program's encoder).
std::string base64_decoded(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    const auto v = alphabet.find(c);
    if (v == std::string::npos) return "not base64";
    bits = (bits << 6U) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> static_cast<unsigned>(count)) & 0xFFU);
    }
  }
  return out;
}

TEST(BatchCli, ReportMakesFiguresAndRefusesAForeignFolder) {
  const std::string dir = test::fresh_dir("rep");
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + dir + " --jobs 2"), 0);
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " report " + dir), 0);
  EXPECT_TRUE(fs::exists(dir + "/report/report.html"));
  EXPECT_TRUE(fs::exists(dir + "/report/figures/grid_stiffness.png"));
  EXPECT_TRUE(fs::exists(dir + "/report/figures/grid_stiffness.svg"));
  EXPECT_TRUE(fs::exists(dir + "/report/figures/grid_reldiff_fe_beam_vs_analytic_paper.png"));
  // Every PNG is embedded once, byte for byte, where it belongs: the set's figures after the
  // set's heading and before the chosen poses, a pose's figure after that pose's heading.
  const std::string html = file_text(dir + "/report/report.html"), md = file_text(dir + "/report/report.md");
  const std::size_t set_heading = html.find("<h3>grid ("), chosen = html.find("<h2>The 6×6 at chosen poses</h2>");
  ASSERT_NE(set_heading, std::string::npos);
  ASSERT_NE(chosen, std::string::npos);
  int embedded = 0;
  for (const auto& e : fs::directory_iterator(dir + "/report/figures")) {
    if (e.path().extension() != ".png") continue;
    const std::string name = e.path().filename().string();
    const std::string tag = "<img alt=\"" + name + " (also .svg in figures/)\" src=\"data:image/png;base64,";
    const std::size_t at = html.find(tag);
    ASSERT_NE(at, std::string::npos) << name;
    EXPECT_EQ(html.find(tag, at + 1), std::string::npos) << name << " embedded twice";
    const std::size_t begin = at + tag.size();
    EXPECT_EQ(base64_decoded(html.substr(begin, html.find('"', begin) - begin)), file_text(e.path().string())) << name;
    EXPECT_NE(md.find("![" + name + " (also .svg in figures/)](figures/" + name + ")\n"), std::string::npos) << name;
    if (name.rfind("grid_", 0) == 0) {
      EXPECT_GT(at, set_heading) << name;
      EXPECT_LT(at, chosen) << name;
    } else if (name.rfind("pose_grid_", 0) == 0) {
      const std::string index = name.substr(10, name.size() - 14);
      const std::size_t heading = html.find("<h3 id=\"pose-grid-" + index + "\">");
      ASSERT_NE(heading, std::string::npos) << name;
      EXPECT_GT(at, heading) << name;
      EXPECT_EQ(html.find("<h3", heading + 1) > at, true) << name << " is not under its pose's heading";
    }
    ++embedded;
  }
  EXPECT_GE(embedded, 4);
  const std::string foreign = test::fresh_dir("rep_foreign");
  fs::create_directories(foreign);
  test::write_text(foreign + "/x.txt", "x");
  EXPECT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + foreign), 1);
  EXPECT_EQ(run(std::string(PKMFEM_BINARY) + " report " + foreign), 1);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

TEST(BatchCli, ReportShowsTheMeshConvergenceStudyOfTheStore) {
  // pkmfem convergence --out DIR/convergence (coarse tet10 meshes: 6, 4.8, 3.84 mm), then
  // pkmfem report DIR: the convergence table's numbers are the study's, and its figure exists.
  const std::string dir = test::fresh_dir("rep_conv");
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_file() + " --out " + dir), 0);
  const std::string home = std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " convergence " + home +
                " --levels 3 --coarsest-mm 6 --ratio 1.25 --out " + dir + "/convergence"),
            0);
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " report " + dir), 0);
  EXPECT_TRUE(fs::exists(dir + "/report/figures/convergence_1.png"));
  const auto study = nlohmann::json::parse(read_text(dir + "/convergence/convergence.json"));
  const std::string html = read_text(dir + "/report/report.html");
  const std::size_t at = html.find("<table data-convergence=\"0\">");
  ASSERT_NE(at, std::string::npos);
  const std::string table = html.substr(at, html.find("</table>", at) - at);
  // Per quantity row: the three level values, then (order), extrapolated, beam, difference.
  const auto& quantities = study["result"]["quantities"];
  ASSERT_GE(quantities.size(), 6U);
  for (const auto& q : quantities) {
    const std::string name = q["name"];
    const std::size_t row = table.find("<tr><th>" + name + "</th>");
    ASSERT_NE(row, std::string::npos) << name;
    std::vector<double> cells;
    const std::string tr = table.substr(row, table.find("</tr>", row) - row);
    for (std::size_t p = tr.find("data-value=\""); p != std::string::npos; p = tr.find("data-value=\"", p + 1))
      cells.push_back(std::stod(tr.substr(p + 12)));
    const std::size_t with_order = q["order"].is_null() ? 0 : 1;
    ASSERT_EQ(cells.size(), 3 + with_order + 3) << name;
    for (std::size_t l = 0; l < 3; ++l) EXPECT_EQ(cells[l], q["values"][l].get<double>()) << name;
    EXPECT_EQ(cells[3 + with_order], q["extrapolated"].get<double>()) << name;
    EXPECT_EQ(cells[4 + with_order], q["beam_timoshenko"].get<double>()) << name;
  }
  // A file that is not a convergence study is refused, naming it.
  test::write_text(dir + "/not_convergence.json", R"({"program": "pkmfem", "command": "compare", "result": {}})");
  EXPECT_EQ(run(std::string(PKMFEM_BINARY) + " report " + dir + " --convergence " + dir + "/not_convergence.json"), 1);
}

TEST(BatchCli, ReportShowsTheJointExtractionTheBatchUsed) {
  // pkmfem joints (coarse, 2 levels) writes a joint stiffness file; a study whose [physical]
  // joint_stiffness_file points at it runs, and the report names the file and shows the
  // extracted Ksp, Krp, the paper's values and the ratio, equal to the file's numbers.
  const std::string dir = test::fresh_dir("rep_joints");
  fs::create_directories(dir);
  const std::string joints = dir + "/joint_stiffness.toml";
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " joints " + std::string(PKM_SOURCE_DIR) +
                "/cases/joints_default.toml --levels 2 --set joints.mesh.element_size_mm=3 --set "
                "joints.mesh.interface_element_size_mm=1.5 --out " +
                joints),
            0);
  std::string study = test::config1_with_study(kStudy);
  // Replace the inline joint stiffnesses by the file.
  for (const std::string key : {"s_joint_stiffness_n_per_m", "r_joint_stiffness_n_per_m"}) {
    const auto at = study.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    study.erase(at, study.find('\n', at) - at + 1);
  }
  const auto physical = study.find("\n[physical]");
  ASSERT_NE(physical, std::string::npos);
  study.insert(study.find('\n', physical + 1) + 1, "joint_stiffness_file = \"" + joints + "\"\n");
  const std::string case_path = dir + "/study.toml";
  test::write_text(case_path, study);
  const std::string store = dir + "/store";
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " batch " + case_path + " --out " + store), 0);
  ASSERT_EQ(run(std::string(PKMFEM_BINARY) + " report " + store + " --no-figures"), 0);
  const std::string html = read_text(store + "/report/report.html");
  EXPECT_NE(html.find("from the joint stiffness file " + joints), std::string::npos);
  const std::string file = read_text(joints);
  // The file's values: [ksp] / [krp] value_n_per_m.
  auto file_value = [&](const std::string& table) {
    const auto t = file.find("[" + table + "]");
    const auto v = file.find("value_n_per_m", t);
    return std::stod(file.substr(file.find('=', v) + 1));
  };
  const std::size_t at = html.find("<table id=\"joint_values\">");
  ASSERT_NE(at, std::string::npos);
  const std::string table = html.substr(at, html.find("</table>", at) - at);
  for (const auto& [name, key, paper] : {std::tuple{"Ksp", "ksp", 2.5e8}, std::tuple{"Krp", "krp", 0.8e8}}) {
    const auto row = table.find(std::string("<tr><th>") + name + "</th>");
    ASSERT_NE(row, std::string::npos) << name;
    std::vector<double> cells;
    const std::string tr = table.substr(row, table.find("</tr>", row) - row);
    for (std::size_t p = tr.find("data-value=\""); p != std::string::npos; p = tr.find("data-value=\"", p + 1))
      cells.push_back(std::stod(tr.substr(p + 12)));
    ASSERT_EQ(cells.size(), 3U) << name;
    const double k = file_value(key);
    EXPECT_NEAR(cells[0], k, 1e-12 * k) << name;  // the file holds the value to its printed precision
    EXPECT_EQ(cells[1], paper) << name;
    EXPECT_NEAR(cells[2], k / paper, 1e-12 * k / paper) << name;
  }
}

}  // namespace
