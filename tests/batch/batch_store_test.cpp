// Resume, refusal of foreign and corrupt stores, failing poses, and records against a direct
// evaluation of the same pose (in-process; small studies, fast).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "analytic/stiffness_model.hpp"
#include "batch/batch_runner.hpp"
#include "batch/result_store.hpp"
#include "batch/study_poses.hpp"
#include "batch_test_support.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pkm;

// 3 x 4 sub-workspace grid and an explicit list with an unreachable pose (zc = 2 m) and one
// pose given twice (one key, one record).
const std::string kStudy = R"(
[study]
models = ["analytic_paper", "analytic_consistent", "fe_beam"]
check_limits = false

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [3, 4]

[[study.poses]]
name = "extra"
kind = "list"
configuration = "I"
alpha_deg = [0.0, 1.0, 1.0]
beta_deg = [0.0, 2.0, 2.0]
zc_mm = [2000.0, 200.0, 200.0]
)";

casefile::CaseFile study_case(const std::vector<std::string>& overrides = {}) {
  return casefile::parse_case(test::config1_with_study(kStudy), "batch_test.toml", overrides);
}

batch::BatchOptions quiet(unsigned jobs, std::size_t max_new = 0) {
  batch::BatchOptions o;
  o.jobs = jobs;
  o.max_new_poses = max_new;
  return o;
}

TEST(BatchStore, ResumeAfterInterruptionEqualsUninterruptedRun) {
  const auto c = study_case();
  const auto poses = batch::study_poses(c);
  std::set<std::string> distinct;
  for (const auto& p : poses) distinct.insert(p.key);
  ASSERT_EQ(poses.size(), 15U);
  ASSERT_EQ(distinct.size(), 14U);

  const std::string whole = test::fresh_dir("whole");
  const auto s_whole = batch::run_batch(c, whole, quiet(1));
  EXPECT_EQ(s_whole.evaluated, distinct.size());
  EXPECT_EQ(s_whole.remaining, 0U);

  const std::string parts = test::fresh_dir("parts");
  const auto s1 = batch::run_batch(c, parts, quiet(2, 5));
  EXPECT_EQ(s1.evaluated, 5U);
  EXPECT_TRUE(s1.interrupted);
  EXPECT_EQ(s1.remaining, distinct.size() - 5);
  // A crash mid-write leaves a temporary beside the records: it must be ignored.
  test::write_text(parts + "/records/0123456789abcdef.json.tmp.999", "{\"trunc");
  const auto s2 = batch::run_batch(c, parts, quiet(2));
  EXPECT_EQ(s2.skipped, 5U);
  EXPECT_EQ(s2.evaluated, distinct.size() - 5);
  EXPECT_EQ(s2.remaining, 0U);
  const auto s3 = batch::run_batch(c, parts, quiet(1));
  EXPECT_EQ(s3.evaluated, 0U);  // nothing left: a rerun skips everything

  const auto a = test::read_records(whole), b = test::read_records(parts);
  ASSERT_EQ(a.size(), distinct.size());  // no lost pose, no duplicate
  ASSERT_EQ(b.size(), distinct.size());
  for (const auto& [key, rec] : a) {
    ASSERT_TRUE(distinct.count(key)) << key;
    ASSERT_TRUE(b.count(key)) << key;
    EXPECT_EQ(rec, b.at(key)) << key;
  }
  const auto ca = test::csv_without_timings(whole), cb = test::csv_without_timings(parts);
  EXPECT_EQ(ca.size(), poses.size() + 1);  // header + one row per study pose
  EXPECT_EQ(ca, cb);
  EXPECT_EQ(s2.ok + s2.partial + s2.failed, distinct.size());
}

TEST(BatchStore, FailingPoseIsRecordedAndTheBatchGoesOn) {
  const auto c = study_case();
  const std::string dir = test::fresh_dir("fail");
  const auto s = batch::run_batch(c, dir, quiet(1));
  const auto poses = batch::study_poses(c);
  const auto& bad = poses[12];  // extra[0]: zc = 2000 mm
  ASSERT_EQ(c.study->pose_sets[bad.set].name, "extra");
  ASSERT_FALSE(geometry::try_inverse_kinematics(c.mechanism, bad.pose).has_value());
  const auto records = test::read_records(dir);
  const auto& r = records.at(bad.key);
  EXPECT_EQ(r["status"], "failed");
  ASSERT_EQ(r["errors"].size(), 1U);
  EXPECT_EQ(r["errors"][0]["model"], "pose");
  EXPECT_EQ(r["errors"][0]["type"], "PoseError");
  EXPECT_EQ(s.failed, 1U);
  EXPECT_EQ(s.ok, s.distinct - 1);
}

TEST(BatchStore, RecordEqualsDirectEvaluationOfThePose) {
  const auto c = study_case();
  const std::string dir = test::fresh_dir("direct");
  (void)batch::run_batch(c, dir, quiet(2));
  const auto records = test::read_records(dir);
  const auto poses = batch::study_poses(c);
  for (const std::size_t i : {0UL, 7UL, 11UL}) {
    const auto& p = poses[i];
    const auto state = geometry::inverse_kinematics(c.mechanism, p.pose);
    analytic::ModelOptions o = c.analytic;
    o.model = analytic::ModelKind::paper;
    const auto an =
        analytic::evaluate_stiffness(analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m), state);
    const auto fe = pipeline::evaluate_fe(c, c.fe, state, an.stiffness);
    const auto fe_k = analytic::homogenise(fe->condensation.stiffness, an.stiffness.homogenisation,
                                           an.stiffness.characteristic_length_m);
    const auto& r = records.at(p.key);
    ASSERT_EQ(r["status"], "ok");
    double max_rel = 0.0;
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 6; ++b) {
        EXPECT_EQ(r["models"]["analytic_paper"]["k"][a][b].get<double>(), an.stiffness.k(a, b));
        EXPECT_EQ(r["models"]["fe_beam"]["k"][a][b].get<double>(), fe_k(a, b));
        if (a == b) {
          const double rel = (fe_k(a, a) - an.stiffness.k(a, a)) / std::abs(an.stiffness.k(a, a));
          EXPECT_NEAR(r["comparisons"]["fe_beam:analytic_paper"]["relative_difference"][a][a].get<double>(), rel,
                      1e-15 + 1e-12 * std::abs(rel));
          max_rel = std::max(max_rel, std::abs(rel));
        }
      }
    }
    EXPECT_GE(r["comparisons"]["fe_beam:analytic_paper"]["max_relative_difference"].get<double>(),
              max_rel * (1 - 1e-12));
  }
}

TEST(BatchStore, RecordsWrittenByAnotherProcessAreAdoptedAsIfTheStoreWroteThem) {
  // Under MPI, ranks >= 1 write their records with a RecordWriter and rank 0's store only
  // adopts the entries. A store filled half that way and half by write_record must equal a
  // store written by one process: the same record files and the same results.csv.
  const auto c = study_case();
  const std::string whole = test::fresh_dir("adopt_whole");
  (void)batch::run_batch(c, whole, quiet(1));
  const auto records = test::read_records(whole);
  ASSERT_EQ(records.size(), 14U);

  const std::string split = test::fresh_dir("adopt_split");
  auto store = batch::ResultStore::open_for_batch(split, batch::store_identity(c));
  const batch::RecordWriter writer(split, batch::store_identity(c));  // "another process": no lock
  std::size_t n = 0;
  for (const auto& [key, r] : records) {
    if (n++ % 2 == 0) {
      const auto w = writer.write(batch::pose_record_from_json(r));
      EXPECT_EQ(w.key, key);
      EXPECT_EQ(w.status, r["status"]);
      EXPECT_FALSE(store.has(key));  // written, not adopted yet
      store.adopt(w);
    } else {
      store.write_record(batch::pose_record_from_json(r));
    }
    EXPECT_TRUE(store.has(key));
  }
  store.write_table(batch::ResultStore::open_existing(whole).read_study());
  EXPECT_EQ(test::read_records(split), records);
  // (read_records drops the timings, so the records fed back here have none: the table is
  // compared without its timing columns.)
  const auto table = test::csv_without_timings(split);
  EXPECT_EQ(table.size(), 16U);  // header + one row per study pose
  EXPECT_EQ(table, test::csv_without_timings(whole));

  // An entry whose record file is not in the folder (a rank on another file system), a bad
  // key, and a record of another case are refused, naming what.
  try {
    store.adopt({"0123456789abcdef", "ok", "row"});
    FAIL() << "an entry without its record file was adopted";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("0123456789abcdef.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(store.has("0123456789abcdef"));
  EXPECT_THROW(store.adopt({"../../etc/passwd", "ok", "row"}), batch::StoreError);
  auto foreign = batch::pose_record_from_json(records.begin()->second);
  foreign.case_hash = "ffffffffffffffff";
  try {
    (void)writer.write(foreign);
    FAIL() << "a record of another case was written";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("ffffffffffffffff"), std::string::npos) << e.what();
  }
}

TEST(BatchStore, ForeignAndCorruptFoldersAreRefused) {
  const auto c = study_case();
  // A non-empty folder that is not a store.
  const std::string foreign = test::fresh_dir("foreign");
  fs::create_directories(foreign);
  test::write_text(foreign + "/notes.txt", "my thesis");
  try {
    (void)batch::run_batch(c, foreign, quiet(1));
    FAIL() << "a foreign folder was accepted";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("foreign"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(foreign + "/notes.txt"));

  // A store of another case (E changed): refused, its records untouched.
  const std::string dir = test::fresh_dir("other");
  (void)batch::run_batch(c, dir, quiet(1, 2));
  const auto other = study_case({"physical.youngs_modulus_pa=2.1e11"});
  try {
    (void)batch::run_batch(other, dir, quiet(1));
    FAIL() << "a store of another case was accepted";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("foreign results store"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_records(dir).size(), 2U);

  // A store whose manifest keeps the sensitivity of other models (another pkmfem version wrote
  // it): refused, naming both lists, its records untouched.
  {
    const std::string manifest = dir + "/pkmfem-store.json";
    std::ifstream in(manifest);
    std::stringstream text;
    text << in.rdbuf();
    std::string m = text.str();
    const auto at = m.find("\"sensitivity_models\": []");
    ASSERT_NE(at, std::string::npos) << m;
    m.replace(at, std::string("\"sensitivity_models\": []").size(), "\"sensitivity_models\": [\"fe_beam\"]");
    test::write_text(manifest, m);
    try {
      (void)batch::run_batch(c, dir, quiet(1));
      FAIL() << "a store of other sensitivity models was accepted";
    } catch (const batch::StoreError& e) {
      EXPECT_NE(
          std::string(e.what()).find("keep the sensitivity of the models [fe_beam]; this pkmfem records it for []"),
          std::string::npos)
          << e.what();
    }
    EXPECT_EQ(test::read_records(dir).size(), 2U);
    m.replace(m.find("\"sensitivity_models\": [\"fe_beam\"]"),
              std::string("\"sensitivity_models\": [\"fe_beam\"]").size(), "\"sensitivity_models\": []");
    test::write_text(manifest, m);
  }

  // A truncated record: refused, naming the file.
  const auto first = fs::directory_iterator(fs::path(dir) / "records")->path();
  std::string path;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "records")) {
    if (e.path().extension() == ".json") path = e.path().string();
  }
  ASSERT_FALSE(path.empty());
  {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    test::write_text(path, text.substr(0, text.size() / 2));
  }
  try {
    (void)batch::run_batch(c, dir, quiet(1));
    FAIL() << "a corrupt record was accepted";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt record"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fs::path(path).filename().string()), std::string::npos) << e.what();
  }
  // A corrupt manifest.
  test::write_text(dir + "/pkmfem-store.json", "[1, 2");
  EXPECT_THROW((void)batch::run_batch(c, dir, quiet(1)), batch::StoreError);
  (void)first;
}

}  // namespace
