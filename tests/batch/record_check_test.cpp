// The full check of a record read back from a results store: the records a real batch writes
// pass (ok and failed poses); each kind of damage is caught, named by its field and value;
// and a store holding a damaged record is refused naming the file, never counted as done.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "batch/batch_runner.hpp"
#include "batch/pose_record.hpp"
#include "batch/record_check.hpp"
#include "batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pkm;
using nlohmann::json;

// Two reachable poses and one unreachable (zc = 2 m): two "ok" records and one "failed".
const std::string kStudy = R"(
[study]
models = ["analytic_consistent", "fe_beam"]
check_limits = false

[[study.poses]]
name = "list"
kind = "list"
configuration = "I"
alpha_deg = [0.0, 1.0, 0.0]
beta_deg = [0.0, 2.0, 0.0]
zc_mm = [200.0, 200.0, 2000.0]
)";

struct Store {
  casefile::CaseFile c;
  std::string dir;
  std::map<std::string, json> records;
};

const Store& store() {
  static const Store s = [] {
    Store x{casefile::parse_case(test::config1_with_study(kStudy), "record_check_test.toml"),
            test::fresh_dir("record_check"),
            {}};
    batch::BatchOptions o;
    (void)batch::run_batch(x.c, x.dir, o);
    for (const auto& e : fs::directory_iterator(fs::path(x.dir) / "records")) {
      std::ifstream in(e.path());
      x.records[e.path().stem().string()] = json::parse(in);
    }
    return x;
  }();
  return s;
}

batch::RecordExpectation expectation(const std::string& key) {
  return {key, batch::store_identity(store().c).case_hash, {"analytic_consistent", "fe_beam"}, {}, {}};
}

std::pair<std::string, json> record_with_status(const std::string& status) {
  for (const auto& [key, r] : store().records) {
    if (r["status"] == status) return {key, r};
  }
  ADD_FAILURE() << "no record with status " << status;
  return {};
}

TEST(RecordCheck, RecordsOfARealBatchPass) {
  ASSERT_EQ(store().records.size(), 3U);
  for (const auto& [key, r] : store().records) EXPECT_EQ(batch::record_defect(r, expectation(key)), "") << key;
  // A partial record as the evaluator writes one: a model's result replaced by its error.
  auto [key, r] = record_with_status("ok");
  r["models"].erase("fe_beam");
  r["comparisons"] = json::object();
  r["errors"].push_back({{"model", "fe_beam"}, {"kind", "numerical"}, {"type", "SolverError"}, {"message", "x"}});
  r["status"] = "partial";
  EXPECT_EQ(batch::record_defect(r, expectation(key)), "");
}

struct Damage {
  const char* name;
  std::function<void(json&)> apply;
  const char* phrase;  ///< the defect must name this
};

TEST(RecordCheck, EveryKindOfDamageIsNamed) {
  const std::vector<Damage> damages = {
      {"q of two",
       [](json& r) {
         r["q"] = {0, 0};
       },
       "q is [0,0]"},
      {"q a string", [](json& r) { r["q"] = "abc"; }, "q is \"abc\""},
      {"models a string", [](json& r) { r["models"] = "x"; }, "models is \"x\""},
      {"a model missing", [](json& r) { r["models"].erase("fe_beam"); }, "fe_beam has neither a result nor an error"},
      {"unknown status", [](json& r) { r["status"] = "great"; }, "status is \"great\""},
      {"status not a string", [](json& r) { r["status"] = 1; }, "status is 1"},
      {"a non-finite entry", [](json& r) { r["models"]["fe_beam"]["k"][2][3] = nullptr; }, "entry (3, 4) is null"},
      {"a short row",
       [](json& r) {
         r["models"]["fe_beam"]["k"][2] = {1, 2};
       },
       "k row 3 is not 6 entries"},
      {"eigenvalues short", [](json& r) { r["models"]["fe_beam"]["indices"]["eigenvalues"] = {1}; }, "eigenvalues"},
      {"determinant a string", [](json& r) { r["models"]["fe_beam"]["indices"]["determinant"] = "big"; },
       "determinant is \"big\""},
      {"a foreign model", [](json& r) { r["models"]["fe_solid"] = r["models"]["fe_beam"]; }, "models.fe_solid"},
      {"comparison missing", [](json& r) { r["comparisons"] = json::object(); },
       "comparison \"fe_beam:analytic_consistent\" is missing"},
      {"comparison damaged",
       [](json& r) { r["comparisons"]["fe_beam:analytic_consistent"]["max_relative_difference"] = nullptr; },
       "max_relative_difference is null"},
      {"errors not objects", [](json& r) { r["errors"] = {1}; }, "errors[0]"},
      {"ok with an error",
       [](json& r) {
         r["errors"].push_back({{"model", "fe_beam"}, {"type", "T"}, {"message", "m"}});
       },
       "status \"ok\" but"},
      {"configuration", [](json& r) { r["configuration"] = "II"; }, "configuration is \"II\""},
      {"key", [](json& r) { r["key"] = "0000000000000000"; }, "is not its file name"},
      {"case hash", [](json& r) { r["case_hash"] = "ffffffffffffffff"; }, "ffffffffffffffff"},
      {"format version", [](json& r) { r["format_version"] = 2; }, "format is not"},
      {"timings", [](json& r) { r["timings"]["total"] = "slow"; }, "timings.total"},
      {"missing errors", [](json& r) { r.erase("errors"); }, "missing \"errors\""},
      {"a count that is not whole", [](json& r) { r["models"]["fe_beam"]["dofs"] = 1.5; },
       "models.fe_beam.dofs is 1.5, not a whole number"},
      {"a count out of range",
       [](json& r) { r["comparisons"]["fe_beam:analytic_consistent"]["disagreeing_entries"] = 1e300; },
       "comparisons.fe_beam:analytic_consistent.disagreeing_entries is 1e+300, not a whole number"},
      {"a negative count", [](json& r) { r["models"]["fe_beam"]["dofs"] = -3; }, "models.fe_beam.dofs is -3"},
      {"a count that is a boolean", [](json& r) { r["models"]["fe_beam"]["elements_per_link"] = true; },
       "models.fe_beam.elements_per_link is true, not a whole number"},
      {"a diagonal that is not K's", [](json& r) { r["models"]["fe_beam"]["indices"]["diagonal"][2] = 1.0; },
       "models.fe_beam.indices.diagonal[2] is 1, not K33"},
      {"positive definite against the eigenvalues",
       [](json& r) { r["models"]["fe_beam"]["indices"]["positive_definite"] = false; },
       "models.fe_beam.indices.positive_definite is false but the smallest eigenvalue is"},
      {"a comparison under another's key",
       [](json& r) { r["comparisons"]["fe_beam:analytic_consistent"]["analytic"] = "analytic_paper"; },
       "compares fe_beam with analytic_paper, not what its key names"},
      {"a negative largest difference",
       [](json& r) { r["comparisons"]["fe_beam:analytic_consistent"]["max_relative_difference"] = -1e-3; },
       "max_relative_difference is -0.001, not >= 0"},
      {"a finite compliance trace of a K that is not positive definite",
       [](json& r) {
         r["models"]["fe_beam"]["indices"]["positive_definite"] = false;
         r["models"]["fe_beam"]["indices"]["eigenvalues"][0] = -1.0;
       },
       "compliance_trace is"},
      {"all_agree against the counts",
       [](json& r) {
         auto& c = r["comparisons"]["fe_beam:analytic_consistent"];
         c["all_agree"] = !c["all_agree"].get<bool>();
       },
       "all_agree is"},
      {"a sensitivity that is not a block", [](json& r) { r["models"]["fe_beam"]["sensitivity"] = nullptr; },
       "models.fe_beam.sensitivity is null, not an object"},
      {"an unknown beam theory", [](json& r) { r["models"]["fe_beam"]["beam_theory"] = "rankine"; },
       "models.fe_beam.beam_theory is \"rankine\", not one of: euler_bernoulli, timoshenko"},
      {"coordinate names short", [](json& r) { r["coordinate_names"] = {"alpha_rad"}; }, "coordinate_names is"},
      {"a convention without its reference", [](json& r) { r["convention"].erase("reference"); },
       "convention has no \"reference\""},
      {"an unknown error kind",
       [](json& r) {
         r["errors"].push_back({{"model", "fe_beam"}, {"kind", "cosmic"}, {"type", "T"}, {"message", "m"}});
       },
       "errors[0].kind is \"cosmic\", not one of: input, pose"},
  };
  const auto [key, sound] = record_with_status("ok");
  for (const auto& d : damages) {
    json r = sound;
    d.apply(r);
    const std::string defect = batch::record_defect(r, expectation(key));
    EXPECT_NE(defect.find(d.phrase), std::string::npos) << d.name << ": " << defect;
  }
  // A failed record that claims a result.
  auto [fkey, failed] = record_with_status("failed");
  failed["models"]["fe_beam"] = sound["models"]["fe_beam"];
  EXPECT_NE(batch::record_defect(failed, expectation(fkey)).find("status \"failed\""), std::string::npos);
}

TEST(RecordCheck, TheTypedRecordWritesBackTheFileItWasReadFrom) {
  // The record's one JSON mapping: a record file read into batch::PoseRecord and written again
  // is the same text, byte for byte (ok and failed poses; the failed one has no convention).
  for (const auto& e : fs::directory_iterator(fs::path(store().dir) / "records")) {
    std::ifstream in(e.path());
    std::ostringstream read;
    read << in.rdbuf();
    const std::string text = read.str();
    const batch::PoseRecord r = batch::pose_record_from_json(json::parse(text));
    EXPECT_EQ(batch::to_json(r).dump() + "\n", text) << e.path();
    const bool pose_failed =
        std::any_of(r.errors.begin(), r.errors.end(), [](const auto& err) { return err.model == "pose"; });
    EXPECT_EQ(r.convention.has_value(), !pose_failed) << e.path();
  }
}

TEST(RecordCheck, ANearZeroEntryMayDisagreeBeyondTheSignificantCount) {
  // postproc::compare_stiffness counts a near-zero entry that differs as disagreeing but not as
  // significant: more disagreeing than significant entries is a sound comparison.
  auto [key, r] = record_with_status("ok");
  auto& c = r["comparisons"]["fe_beam:analytic_consistent"];
  c["disagreeing_entries"] = c["significant_entries"].get<int>() + 1;
  c["all_agree"] = false;
  EXPECT_EQ(batch::record_defect(r, expectation(key)), "");
}

TEST(RecordCheck, AStiffnessThatIsNotPositiveDefiniteIsReadBack) {
  // Its smallest eigenvalue is not positive and its trace of the compliance +inf, which JSON
  // stores as null: a sound record, read as +inf and written as null again.
  auto [key, r] = record_with_status("ok");
  r["models"]["fe_beam"]["indices"]["compliance_trace"] = nullptr;
  r["models"]["fe_beam"]["indices"]["positive_definite"] = false;
  r["models"]["fe_beam"]["indices"]["eigenvalues"][0] = -1.0;  // what makes it so
  EXPECT_EQ(batch::record_defect(r, expectation(key)), "");
  const batch::PoseRecord typed = batch::pose_record_from_json(r);
  EXPECT_TRUE(std::isinf(typed.models.at("fe_beam").indices.compliance_trace));
  EXPECT_EQ(batch::to_json(typed).dump(), r.dump());
}

TEST(RecordCheck, AStoreWithADamagedRecordIsRefusedNamingTheFile) {
  const std::string dir = test::fresh_dir("record_check_damaged");
  fs::copy(store().dir, dir, fs::copy_options::recursive);
  fs::remove(fs::path(dir) / "pkmfem-store.lock");
  const auto [key, sound] = record_with_status("ok");
  const std::string path = (fs::path(dir) / "records" / (key + ".json")).string();
  json r = sound;
  r["models"].erase("fe_beam");
  test::write_text(path, r.dump());
  for (const bool for_batch : {true, false}) {
    try {
      if (for_batch) {
        (void)batch::run_batch(store().c, dir, batch::BatchOptions{});
      } else {
        (void)batch::ResultStore::open_existing(dir);
      }
      FAIL() << "a damaged record was accepted";
    } catch (const batch::StoreError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("corrupt record " + path), std::string::npos) << m;
      EXPECT_NE(m.find("delete the file to recompute"), std::string::npos) << m;
      EXPECT_EQ(e.kind(), core::ErrorKind::io);
    }
  }
  // A folder where a record file belongs.
  fs::remove(path);
  fs::create_directories(path);
  try {
    (void)batch::ResultStore::open_existing(dir);
    FAIL() << "a folder in place of a record was accepted";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  // Deleted, as the message says: the rerun recomputes that pose and the store is whole.
  fs::remove(path);
  const auto s = batch::run_batch(store().c, dir, batch::BatchOptions{});
  EXPECT_EQ(s.evaluated, 1U);
  EXPECT_EQ(s.remaining, 0U);
}

}  // namespace
