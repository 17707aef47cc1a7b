#include "batch/report_data.hpp"

#include "batch/report_extrapolation.hpp"
#include "batch/report_fe_eigenvalues.hpp"
#include "batch/report_sensitivity.hpp"

#include "batch/model_names.hpp"
#include "casefile/study_spec.hpp"
#include "postproc/matrix_json.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

json display_names(const json& names);

json errors_json(const PoseRecord& r) {
  json out = json::array();
  for (const auto& e : r.errors) out.push_back(to_json(e));
  return out;
}

json chosen_pose(const json& set, const json& pose, const PoseRecord& r, const std::string& why,
                 const std::vector<std::string>& models, const std::vector<std::string>& comps) {
  json c = {{"set", set.at("name")},
            {"index", pose.at("index")},
            {"key", pose.at("key")},
            {"why", why},
            {"configuration", geometry::to_string(r.configuration)},
            {"coordinate_names", display_names(json(r.coordinate_names))},
            {"q_display", json(q_display(r))},
            {"status", to_string(r.status)},
            {"errors", errors_json(r)}};
  c["models"] = json::object();
  for (const auto& m : models) {
    if (const auto it = r.models.find(m); it != r.models.end()) c["models"][m] = postproc::matrix_json(it->second.k);
  }
  c["comparisons"] = json::object();
  for (const auto& k : comps) {
    if (const auto it = r.comparisons.find(k); it != r.comparisons.end()) {
      const ComparisonResult& cr = it->second;
      c["comparisons"][k] = {{"relative_difference", postproc::matrix_json(cr.relative_difference)},
                             {"max_relative_difference", cr.max_relative_difference},
                             {"disagreeing_entries", cr.disagreeing_entries},
                             {"significant_entries", cr.significant_entries}};
    }
  }
  if (r.convention) c["convention"] = to_json(*r.convention);
  return c;
}

// "alpha_rad" -> "alpha", "zc_m" -> "zc": the report shows degrees and millimetres.
json display_names(const json& names) {
  json out = json::array();
  for (const auto& n : names) {
    std::string s = n.get<std::string>();
    for (const std::string suffix : {"_rad", "_m"}) {
      if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) {
        s.resize(s.size() - suffix.size());
        break;
      }
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

namespace {

// "SET:INDEX" -> (set, index); the set must exist and the index lie within it.
std::map<std::string, std::vector<int>> parse_chosen_poses(const std::vector<std::string>& wanted, const json& study) {
  std::map<std::string, std::size_t> set_sizes;
  std::vector<std::string> names;
  for (std::size_t si = 0; si < study.at("sets").size(); ++si) {
    const std::string name = study["sets"][si].at("name").get<std::string>();
    names.push_back(name);
    set_sizes[name] = 0;
    for (const auto& p : study.at("poses"))
      if (p.at("set").get<std::size_t>() == si) ++set_sizes[name];
  }
  std::map<std::string, std::vector<int>> out;
  for (const std::string& w : wanted) {
    const auto colon = w.rfind(':');
    std::size_t used = 0;
    int index = -1;
    try {
      if (colon != std::string::npos) index = std::stoi(w.substr(colon + 1), &used);
    } catch (const std::exception&) {
      index = -1;
    }
    if (colon == std::string::npos || used == 0 || used != w.size() - colon - 1) {
      throw core::Error(core::ErrorKind::input, fmt::format("--pose \"{}\": expected SET:INDEX, e.g. \"{}:0\"", w,
                                                            names.empty() ? "fig8" : names.front()));
    }
    const std::string set = w.substr(0, colon);
    const auto it = set_sizes.find(set);
    if (it == set_sizes.end()) {
      throw core::Error(core::ErrorKind::input, fmt::format("--pose \"{}\": no pose set \"{}\" in the store (sets: {})",
                                                            w, set, fmt::join(names, ", ")));
    }
    if (index < 0 || static_cast<std::size_t>(index) >= it->second) {
      throw core::Error(core::ErrorKind::input, fmt::format("--pose \"{}\": index {} is outside set \"{}\" (0 to {})",
                                                            w, index, set, static_cast<long long>(it->second) - 1));
    }
    out[set].push_back(index);
  }
  return out;
}

}  // namespace

namespace {

// Poses by record status ("missing": no record in the store yet).
struct StatusCounts {
  std::size_t ok = 0, partial = 0, failed = 0, missing = 0;
  void add(const std::string& status) {
    if (status == "ok") ++ok;
    if (status == "partial") ++partial;
    if (status == "failed") ++failed;
    if (status == "missing") ++missing;
  }
  [[nodiscard]] json to_json() const {
    return {{"ok", ok}, {"partial", partial}, {"failed", failed}, {"missing", missing}};
  }
};

// Store-wide counts over the distinct poses of all sets (a pose in two sets counts once).
struct StoreTally {
  StatusCounts counts;
  json errors = json::array();  ///< at most 50
  std::set<std::string> counted;
  json convention = nullptr;  ///< of the first record that has one
  double fe_seconds = 0.0, an_seconds = 0.0;
  std::size_t fe_n = 0, an_n = 0;
};

// One set's per-pose columns: per model diagonal[d] and per comparison relative difference
// [d] as flat arrays over the poses (grids: row-major n1 x n2), q in display units, status.
struct SetColumns {
  json diag = json::object(), rel = json::object();
  json q1 = json::array(), q2 = json::array(), q3 = json::array(), status = json::array();
  StatusCounts counts;
  const PoseRecord* worst = nullptr;  ///< the record with the largest difference of the first comparison
  const json* worst_pose = nullptr;
};

json six_empty_arrays() {
  return json::array({json::array(), json::array(), json::array(), json::array(), json::array(), json::array()});
}

void tally_record(StoreTally& t, const json& set, const json& p, const std::string& key, const PoseRecord& r,
                  const std::vector<std::string>& models) {
  t.counts.add(to_string(r.status));
  for (const auto& e : errors_json(r)) {
    if (t.errors.size() < 50)
      t.errors.push_back({{"set", set.at("name")}, {"index", p.at("index")}, {"key", key}, {"error", e}});
  }
  if (r.timings) {
    for (const auto& m : models) {
      const auto seconds = r.timings->find(m);
      if (seconds == r.timings->end() || r.models.count(m) == 0) continue;
      (is_fe_model_name(m) ? t.fe_seconds : t.an_seconds) += seconds->second;
      ++(is_fe_model_name(m) ? t.fe_n : t.an_n);
    }
  }
}

SetColumns gather_set(const json& set, const std::vector<json>& poses, const ReportInput& in,
                      const std::vector<std::string>& models, const std::vector<std::string>& comps, StoreTally& t) {
  SetColumns c;
  for (const auto& m : models) c.diag[m] = six_empty_arrays();
  for (const auto& k : comps) c.rel[k] = six_empty_arrays();
  double worst_value = -1.0;
  for (const auto& p : poses) {
    const std::string key = p.at("key").get<std::string>();
    const auto it = in.records.find(key);
    if (it == in.records.end()) {
      c.counts.add("missing");
      if (t.counted.insert(key).second) t.counts.add("missing");
      c.q1.push_back(nullptr), c.q2.push_back(nullptr), c.q3.push_back(nullptr), c.status.push_back("missing");
      for (const auto& m : models)
        for (int d = 0; d < 6; ++d) c.diag[m][d].push_back(nullptr);
      for (const auto& k : comps)
        for (int d = 0; d < 6; ++d) c.rel[k][d].push_back(nullptr);
      continue;
    }
    const PoseRecord& r = it->second;
    const std::string st = to_string(r.status);
    c.counts.add(st);
    if (t.counted.insert(key).second) tally_record(t, set, p, key, r, models);
    if (t.convention.is_null() && r.convention) t.convention = to_json(*r.convention);
    const json q = json(q_display(r));
    c.q1.push_back(q[0]), c.q2.push_back(q[1]), c.q3.push_back(q[2]), c.status.push_back(st);
    for (const auto& m : models) {
      const auto mr = r.models.find(m);
      for (int d = 0; d < 6; ++d)
        c.diag[m][d].push_back(mr != r.models.end() ? json(mr->second.k(d, d)) : json(nullptr));
    }
    for (const auto& k : comps) {
      const auto cr = r.comparisons.find(k);
      const bool has = cr != r.comparisons.end();
      for (int d = 0; d < 6; ++d)
        c.rel[k][d].push_back(has ? json(cr->second.relative_difference(d, d)) : json(nullptr));
      if (has && k == comps.front()) {
        const double v = cr->second.max_relative_difference;
        if (v > worst_value) worst_value = v, c.worst = &r, c.worst_pose = &p;
      }
    }
  }
  return c;
}

// Per comparison: min, max, mean and max |.| of each diagonal entry's relative difference,
// and over all significant entries the largest difference and the poses that disagree.
json comparison_statistics(const SetColumns& c, const std::vector<json>& poses, const ReportInput& in,
                           const std::vector<std::string>& comps) {
  json stats = json::object();
  for (const auto& k : comps) {
    json per = json::array();
    double overall = 0.0;
    std::size_t n_overall = 0, disagreeing = 0;
    for (int d = 0; d < 6; ++d) {
      double lo = INFINITY, hi = -INFINITY, sum = 0.0, max_abs = 0.0;
      std::size_t n = 0;
      for (const auto& v : c.rel[k][d]) {
        if (v.is_null()) continue;
        const double x = v.get<double>();
        lo = std::min(lo, x), hi = std::max(hi, x), sum += x, max_abs = std::max(max_abs, std::abs(x));
        ++n;
      }
      per.push_back(
          n == 0
              ? json{{"n", 0}}
              : json{{"n", n}, {"min", lo}, {"max", hi}, {"mean", sum / static_cast<double>(n)}, {"max_abs", max_abs}});
    }
    for (const auto& p : poses) {
      const auto it = in.records.find(p.at("key").get<std::string>());
      if (it == in.records.end()) continue;
      const auto cr = it->second.comparisons.find(k);
      if (cr == it->second.comparisons.end()) continue;
      overall = std::max(overall, cr->second.max_relative_difference);
      if (cr->second.disagreeing_entries > 0) ++disagreeing;
      ++n_overall;
    }
    stats[k] = {{"diagonal", per},
                {"poses", n_overall},
                {"max_relative_difference", overall},
                {"poses_with_disagreeing_entries", disagreeing}};
  }
  return stats;
}

// FE vs FE (e.g. the solid leg against the beam leg): (a - b)/|b| of each diagonal entry
// from the set's diagonals, and per entry the largest |.| and the pose where it is.
void add_fe_pairs(json& s, const SetColumns& c, const std::vector<json>& poses, const ReportInput& in,
                  const std::vector<std::string>& fe_pairs) {
  json fe_rel = json::object(), fe_stats = json::object(), fe_eigen = json::object();
  for (const auto& pair : fe_pairs) {
    const auto colon = pair.find(':');
    const std::string a = pair.substr(0, colon), b = pair.substr(colon + 1);
    fe_rel[pair] = json::array();
    json per = json::array();
    for (int d = 0; d < 6; ++d) {
      json values = json::array();
      double max_abs = -1.0, sum = 0.0;
      std::size_t n = 0, at = 0;
      for (std::size_t k = 0; k < poses.size(); ++k) {
        const json& va = c.diag[a][d][k];
        const json& vb = c.diag[b][d][k];
        if (va.is_null() || vb.is_null() || vb.get<double>() == 0.0) {
          values.push_back(nullptr);
          continue;
        }
        const double x = (va.get<double>() - vb.get<double>()) / std::abs(vb.get<double>());
        values.push_back(x);
        sum += std::abs(x);
        ++n;
        if (std::abs(x) > max_abs) {
          max_abs = std::abs(x);
          at = k;
        }
      }
      fe_rel[pair].push_back(values);
      per.push_back(n == 0 ? json{{"n", 0}}
                           : json{{"n", n},
                                  {"max_abs", max_abs},
                                  {"mean_abs", sum / static_cast<double>(n)},
                                  {"where_index", poses[at].at("index")},
                                  {"where_q_display", {c.q1[at], c.q2[at], c.q3[at]}}});
    }
    fe_stats[pair] = per;
    fe_eigen[pair] = fe_eigenvalue_change(poses, in.records, a, b);
  }
  s["fe_relative_difference"] = fe_rel;
  s["fe_statistics"] = fe_stats;
  s["fe_eigenvalue_change"] = fe_eigen;
}

// Chosen poses of a set: the centre (or first stored) pose, the worst of the first
// comparison, and the user's --pose SET:INDEX.
void add_chosen_poses(json& chosen, const json& set, const std::vector<json>& poses, const SetColumns& c, const json& s,
                      const ReportInput& in, const std::map<std::string, std::vector<int>>& user_chosen,
                      const std::vector<std::string>& models, const std::vector<std::string>& comps) {
  const bool grid = s.contains("grid");
  const json* centre_pose = nullptr;
  if (!poses.empty()) {
    const std::size_t c_index = grid
                                    ? static_cast<std::size_t>((s["grid"][0].get<int>() / 2) * s["grid"][1].get<int>() +
                                                               s["grid"][1].get<int>() / 2)
                                    : 0;
    for (std::size_t k = 0; k < poses.size() && centre_pose == nullptr; ++k) {
      const json& p = poses[(c_index + k) % poses.size()];
      const auto it = in.records.find(p.at("key").get<std::string>());
      if (it != in.records.end() && it->second.status != PoseStatus::failed) centre_pose = &p;
    }
  }
  if (centre_pose != nullptr) {
    const auto& r = in.records.at(centre_pose->at("key").get<std::string>());
    chosen.push_back(chosen_pose(set, *centre_pose, r, grid ? "grid centre" : "first evaluated pose", models, comps));
  }
  if (c.worst != nullptr && (centre_pose == nullptr || c.worst_pose->at("key") != centre_pose->at("key"))) {
    chosen.push_back(chosen_pose(set, *c.worst_pose, *c.worst, "largest FE-analytic difference (" + comps.front() + ")",
                                 models, comps));
  }
  if (const auto uc = user_chosen.find(set.at("name").get<std::string>()); uc != user_chosen.end()) {
    for (const int index : uc->second) {
      const auto pi =
          std::find_if(poses.begin(), poses.end(), [&](const json& q) { return q.at("index").get<int>() == index; });
      const json& p = *pi;  // parse_chosen_poses checked 0 <= index < size
      const auto it = in.records.find(p.at("key").get<std::string>());
      if (it == in.records.end()) {
        throw core::Error(core::ErrorKind::input,
                          fmt::format("--pose \"{}:{}\": that pose is not in the store yet (rerun the batch)",
                                      set.at("name").get<std::string>(), index));
      }
      chosen.push_back(chosen_pose(set, p, it->second, "chosen (--pose)", models, comps));
    }
  }
}

json set_data(const json& set, const std::vector<json>& poses, const SetColumns& c, const ReportInput& in,
              const std::vector<std::string>& models, const std::vector<std::string>& comps,
              const std::vector<std::string>& fe_pairs) {
  json s = {{"name", set.at("name")},
            {"kind", set.at("kind")},
            {"configuration", set.at("configuration")},
            {"coordinate_names", display_names(set.at("coordinate_names"))},
            {"poses", poses.size()}};
  const bool grid = set.contains("grid");
  if (grid) {
    const int n1 = set["grid"][0].get<int>(), n2 = set["grid"][1].get<int>();
    s["grid"] = {n1, n2};
    json a1 = json::array(), a2 = json::array();
    for (int i = 0; i < n1; ++i) a1.push_back(c.q1[static_cast<std::size_t>(i * n2)]);
    for (int j = 0; j < n2; ++j) a2.push_back(c.q2[static_cast<std::size_t>(j)]);
    s["axis1_deg"] = a1;
    s["axis2_deg"] = a2;
  }
  add_fe_pairs(s, c, poses, in, fe_pairs);
  if (grid) {
    if (auto sens = sensitivity_map_data(poses, in.records, models); !sens.empty()) s["sensitivity"] = sens;
  }
  const std::string extrapolated = casefile::to_string(casefile::StudyModel::fe_solid_reduced_extrapolated);
  if (std::find(models.begin(), models.end(), extrapolated) != models.end()) {
    if (json x = extrapolation_summary(poses, in.records, extrapolated); !x.is_null()) {
      s["extrapolation"] = std::move(x);
    }
  }
  s["q_display"] = {c.q1, c.q2, c.q3};
  s["status"] = c.status;
  s["diagonal"] = c.diag;
  s["relative_difference"] = c.rel;
  s["statistics"] = comparison_statistics(c, poses, in, comps);
  s["counts"] = c.counts.to_json();
  return s;
}

}  // namespace

json report_data(const ReportInput& in) {
  const json& study = in.study;
  const auto models = study.at("models").get<std::vector<std::string>>();
  const auto comps = comparison_names(models);
  const auto fe_pairs = fe_pair_names(models);
  json data;
  data["case_name"] = study.value("case_name", "");
  data["case_path"] = study.value("case_path", "");
  data["case_hash"] = study.value("case_hash", "");
  data["description"] = study.value("description", "");
  data["models"] = models;
  data["comparisons"] = comps;
  data["fe_pairs"] = fe_pairs;
  data["compare_tolerance"] = study.value("compare_tolerance", 0.0);
  data["analytic_options"] = study.value("analytic_options", json::object());
  data["fe_options"] = study.value("fe_options", json::object());
  data["batch_version"] = study.value("version", "");
  data["sets"] = json::array();
  data["chosen"] = json::array();
  const auto user_chosen = parse_chosen_poses(in.chosen_poses, study);
  StoreTally tally;
  const auto& sets = study.at("sets");
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const json& set = sets[si];
    std::vector<json> poses;
    for (const auto& p : study.at("poses")) {
      if (p.at("set").get<std::size_t>() == si) poses.push_back(p);
    }
    const SetColumns columns = gather_set(set, poses, in, models, comps, tally);
    data["sets"].push_back(set_data(set, poses, columns, in, models, comps, fe_pairs));
    add_chosen_poses(data["chosen"], set, poses, columns, data["sets"].back(), in, user_chosen, models, comps);
  }
  data["counts"] = tally.counts.to_json();
  data["errors"] = tally.errors;
  data["convention"] = tally.convention;
  data["mean_seconds"] = {{"fe", tally.fe_n ? tally.fe_seconds / static_cast<double>(tally.fe_n) : 0.0},
                          {"analytic", tally.an_n ? tally.an_seconds / static_cast<double>(tally.an_n) : 0.0}};
  // Mesh-convergence studies given with the store (pkmfem convergence --out DIR/convergence).
  data["mesh_convergence"] = json::array();
  for (const auto& d : in.convergence) data["mesh_convergence"].push_back(postproc::convergence_summary(d));
  data["joint_extraction"] = in.joints;
  data["joint_stiffness_file"] = study.value("joint_stiffness_file", "");
  data["joint_stiffnesses_n_per_m"] = study.value("joint_stiffnesses_n_per_m", json(nullptr));
  return data;
}

}  // namespace pkm::batch
