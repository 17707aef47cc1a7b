#include "casefile/detail/sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>

#include "casefile/case_error.hpp"
#include "casefile/detail/table_reader.hpp"
#include "core/hash.hpp"
#include "core/units.hpp"

namespace pkm::casefile {

namespace {

using core::kPi;

std::string where(const std::string& file, const toml::node& n, std::string_view key) {
  const auto line = n.source().begin.line;
  if (line == 0) return fmt::format("{}: [study] {}", file, key);
  return fmt::format("{}:{}: [study] {}", file, line, key);
}

StudyModel parse_model(const std::string& s, const std::string& at) {
  if (s == "analytic_paper") return StudyModel::analytic_paper;
  if (s == "analytic_consistent") return StudyModel::analytic_consistent;
  if (s == "fe_beam") return StudyModel::fe_beam;
  if (s == "fe_solid") return StudyModel::fe_solid;
  if (s == "fe_solid_reduced") return StudyModel::fe_solid_reduced;
  if (s == "fe_beam_joint_solids") return StudyModel::fe_beam_joint_solids;
  if (s == "fe_solid_reduced_joint_solids") return StudyModel::fe_solid_reduced_joint_solids;
  if (s == "fe_solid_reduced_extrapolated") return StudyModel::fe_solid_reduced_extrapolated;
  throw CaseError(fmt::format("{}: model \"{}\" is not one of: {}", at, s, fmt::join(study_model_names(), ", ")));
}

PoseSet parse_pose_set(const toml::table& t, const std::string& file, std::size_t index) {
  TableReader r(t, file, fmt::format("study.poses[{}]", index));
  PoseSet s;
  const std::string kind = r.string("kind", {"subworkspace", "list", "random", "boundary"});
  s.kind = kind == "subworkspace" ? PoseSet::Kind::subworkspace
           : kind == "list"       ? PoseSet::Kind::list
           : kind == "random"     ? PoseSet::Kind::random
                                  : PoseSet::Kind::boundary;
  s.name = r.optional_string("name").value_or(fmt::format("{}{}", kind, index));
  if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                            std::string::npos) {
    throw CaseError(
        fmt::format("{}: \"{}\" must be non-empty and use only letters, digits, _ and -", r.where("name"), s.name));
  }
  s.configuration =
      r.string("configuration", {"I", "III"}) == "I" ? geometry::Configuration::I : geometry::Configuration::III;
  switch (s.kind) {
    case PoseSet::Kind::subworkspace: {
      if (r.has("grid")) {
        const auto g = r.numbers("grid", 2);
        for (std::size_t i = 0; i < 2; ++i) {
          if (g[i] != static_cast<double>(static_cast<int>(g[i])) || g[i] < 2 || g[i] > 100000) {
            throw CaseError(
                fmt::format("{}: [{}, {}]: each count must be an integer in [2, 100000]", r.where("grid"), g[0], g[1]));
          }
          s.grid[i] = static_cast<int>(g[i]);
        }
      }
      break;
    }
    case PoseSet::Kind::list: {
      const auto names = coordinate_keys(s.configuration);
      std::array<std::string, 3> keys{std::string(names[0]) + "_deg", std::string(names[1]) + "_deg",
                                      std::string(names[2]) + "_mm"};
      const auto* first = t.get(keys[0]);
      const auto* arr = first != nullptr ? first->as_array() : nullptr;
      if (arr == nullptr || arr->empty()) {
        throw CaseError(fmt::format("{}: required, a non-empty array of numbers", r.where(keys[0])));
      }
      const std::size_t n = arr->size();
      const auto q1 = r.numbers(keys[0], n);
      const auto q2 = r.numbers(keys[1], n);
      std::optional<std::vector<double>> q3;
      if (r.has(keys[2])) q3 = r.numbers(keys[2], n);
      for (std::size_t i = 0; i < n; ++i) {
        std::array<std::optional<double>, 3> q{core::deg_to_rad(q1[i]), core::deg_to_rad(q2[i]), std::nullopt};
        if (q3) q[2] = core::mm_to_m((*q3)[i]);
        s.coordinates.push_back(q);
      }
      break;
    }
    case PoseSet::Kind::random:
    case PoseSet::Kind::boundary: {
      s.count = static_cast<std::size_t>(r.integer("count", 1, 10'000'000));
      if (s.kind == PoseSet::Kind::random) {
        if (auto seed = r.optional_integer("seed", 0, INT64_MAX)) s.seed = static_cast<std::uint64_t>(*seed);
      }
      s.box = parse_coordinate_box(r, s.configuration);
      if (s.kind == PoseSet::Kind::boundary) {
        const std::string key = s.configuration == geometry::Configuration::I ? "zc_mm" : "yc_mm";
        if (auto v = r.optional_number(key)) {
          r.require_range(key, *v, -1e4, 1e4, "mm");
          s.centre_q3 = core::mm_to_m(*v);
        }
        if (auto n = r.optional_integer("slices", 1, 1000)) {
          if (s.centre_q3 && *n > 1) {
            throw CaseError(
                fmt::format("{}: slices = {} and {} exclude each other (one slice at {} or {} spread "
                            "over the feasible range)",
                            r.where("slices"), *n, key, key, *n));
          }
          s.slices = static_cast<std::size_t>(*n);
        }
      }
      break;
    }
  }
  r.finish();
  return s;
}

}  // namespace

const char* to_string(StudyModel m) noexcept {
  switch (m) {
    case StudyModel::analytic_paper:
      return "analytic_paper";
    case StudyModel::analytic_consistent:
      return "analytic_consistent";
    case StudyModel::fe_beam:
      return "fe_beam";
    case StudyModel::fe_solid:
      return "fe_solid";
    case StudyModel::fe_solid_reduced:
      return "fe_solid_reduced";
    case StudyModel::fe_beam_joint_solids:
      return "fe_beam_joint_solids";
    case StudyModel::fe_solid_reduced_joint_solids:
      return "fe_solid_reduced_joint_solids";
    case StudyModel::fe_solid_reduced_extrapolated:
      return "fe_solid_reduced_extrapolated";
  }
  return "?";
}

bool is_fe(StudyModel m) noexcept {
  return m != StudyModel::analytic_paper && m != StudyModel::analytic_consistent;
}

bool records_sensitivity(StudyModel m) noexcept {
  return m == StudyModel::analytic_paper || m == StudyModel::analytic_consistent || m == StudyModel::fe_beam ||
         m == StudyModel::fe_solid_reduced || m == StudyModel::fe_beam_joint_solids ||
         m == StudyModel::fe_solid_reduced_joint_solids;
}

std::vector<std::string> study_model_names() {
  return {"analytic_paper",
          "analytic_consistent",
          "fe_beam",
          "fe_solid",
          "fe_solid_reduced",
          "fe_beam_joint_solids",
          "fe_solid_reduced_joint_solids",
          "fe_solid_reduced_extrapolated"};
}

const char* to_string(PoseSet::Kind k) noexcept {
  switch (k) {
    case PoseSet::Kind::subworkspace:
      return "subworkspace";
    case PoseSet::Kind::list:
      return "list";
    case PoseSet::Kind::random:
      return "random";
    case PoseSet::Kind::boundary:
      return "boundary";
  }
  return "?";
}

std::uint64_t case_content_hash(const toml::table& root) {
  toml::table copy = root;
  for (const char* k : {"case", "pose", "workspace"}) copy.erase(k);
  if (auto* st = copy.get_as<toml::table>("study")) {
    st->erase("poses");
    st->erase("outputs");
  }
  std::ostringstream os;
  os << toml::toml_formatter{copy};
  return core::fnv1a64(os.str());
}

namespace {

// Every key of [study] is one of the known ones.
void check_study_keys(const toml::table& st, const std::string& file) {
  for (const auto& [key, value] : st) {
    static const std::set<std::string, std::less<>> allowed{"models",
                                                            "compare_tolerance",
                                                            "check_limits",
                                                            "sensitivity",
                                                            "monte_carlo_samples",
                                                            "extrapolation_ratio",
                                                            "extrapolation_orders",
                                                            "poses",
                                                            "outputs"};
    if (allowed.find(key.str()) == allowed.end()) {
      throw CaseError(
          fmt::format("{}: unknown key (allowed: models, compare_tolerance, check_limits, sensitivity, "
                      "monte_carlo_samples, extrapolation_ratio, extrapolation_orders, poses, outputs)",
                      where(file, value, key.str())));
    }
  }
}

// models: a non-empty array of distinct model names.
void parse_models(const toml::table& st, const std::string& file, StudySpec& s) {
  const toml::node* models = st.get("models");
  const toml::array* ma = models != nullptr ? models->as_array() : nullptr;
  if (ma == nullptr || ma->empty()) {
    throw CaseError(fmt::format("{}: required, a non-empty array of model names ({})",
                                where(file, models != nullptr ? *models : st, "models"),
                                fmt::join(study_model_names(), ", ")));
  }
  for (const auto& m : *ma) {
    const auto* str = m.as_string();
    if (str == nullptr) throw CaseError(fmt::format("{}: every entry must be a string", where(file, m, "models")));
    const StudyModel model = parse_model(str->get(), where(file, m, "models"));
    if (std::find(s.models.begin(), s.models.end(), model) != s.models.end()) {
      throw CaseError(fmt::format("{}: \"{}\" listed twice", where(file, m, "models"), str->get()));
    }
    s.models.push_back(model);
  }
}

// compare_tolerance, check_limits, sensitivity, monte_carlo_samples.
void parse_checks(const toml::table& st, const std::string& file, StudySpec& s) {
  if (const toml::node* tol = st.get("compare_tolerance")) {
    const auto v = tol->value<double>();
    if (!v || !(*v > 0.0 && *v < 1.0)) {
      throw CaseError(fmt::format("{}: value {} must be a number in (0, 1)", where(file, *tol, "compare_tolerance"),
                                  describe(*tol)));
    }
    s.compare_tolerance = *v;
  }
  for (const auto& [key, target] :
       {std::pair{"check_limits", &s.check_limits}, std::pair{"sensitivity", &s.sensitivity}}) {
    if (const toml::node* n = st.get(key)) {
      const auto v = n->value<bool>();
      if (!v) throw CaseError(fmt::format("{}: value {} must be true or false", where(file, *n, key), describe(*n)));
      *target = *v;
    }
  }
  if (const toml::node* n = st.get("monte_carlo_samples")) {
    const auto v = n->value_exact<std::int64_t>();
    if (!v || *v < 0 || *v > kMaxStudyMonteCarloSamples) {
      throw CaseError(
          fmt::format("{}: value {} must be an integer in [0, {}] (the Monte Carlo samples of each "
                      "analytic model at every pose)",
                      where(file, *n, "monte_carlo_samples"), describe(*n), kMaxStudyMonteCarloSamples));
    }
    s.monte_carlo_samples = *v;
  }
}

// extrapolation_ratio and extrapolation_orders (fe_solid_reduced_extrapolated).
void parse_extrapolation(const toml::table& st, const std::string& file, StudySpec& s) {
  if (const toml::node* er = st.get("extrapolation_ratio")) {
    const auto v = er->value<double>();
    if (!v || !(*v >= 1.1 && *v <= 3.0)) {
      throw CaseError(
          fmt::format("{}: value {} must be a number in [1.1, 3] (the ratio between the element sizes "
                      "of fe_solid_reduced_extrapolated's three meshes)",
                      where(file, *er, "extrapolation_ratio"), describe(*er)));
    }
    s.extrapolation_ratio = *v;
  }
  if (const toml::node* eo = st.get("extrapolation_orders")) {
    const auto* a = eo->as_array();
    std::optional<double> lo, hi;
    if (a != nullptr && a->size() == 2) lo = (*a)[0].value<double>(), hi = (*a)[1].value<double>();
    if (!lo || !hi || !(*lo > 0.0 && *lo < *hi && *hi <= 20.0)) {
      throw CaseError(
          fmt::format("{}: value {} must be two numbers [min, max] with 0 < min < max <= 20 (the "
                      "observed orders fe_solid_reduced_extrapolated accepts as asymptotic)",
                      where(file, *eo, "extrapolation_orders"), describe(*eo)));
    }
    s.extrapolation_orders = {*lo, *hi};
  }
}

// [[study.poses]]: at least one set, names distinct.
void parse_pose_sets(const toml::table& st, const std::string& file, StudySpec& s) {
  const toml::node* poses = st.get("poses");
  const toml::array* pa = poses != nullptr ? poses->as_array() : nullptr;
  if (pa == nullptr || pa->empty()) {
    throw CaseError(fmt::format("{}: required: at least one [[study.poses]] table",
                                where(file, poses != nullptr ? *poses : st, "poses")));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < pa->size(); ++i) {
    const auto* t = (*pa)[i].as_table();
    if (t == nullptr) throw CaseError(fmt::format("{}: entry {} must be a table", where(file, (*pa)[i], "poses"), i));
    PoseSet set = parse_pose_set(*t, file, i);
    if (!names.insert(set.name).second) {
      throw CaseError(fmt::format("{}: pose set name \"{}\" used twice", where(file, *t, "poses"), set.name));
    }
    s.pose_sets.push_back(std::move(set));
  }
}

// [study.outputs].
void parse_outputs(const toml::table& st, const std::string& file, StudySpec& s) {
  if (const toml::node* out = st.get("outputs")) {
    const auto* t = out->as_table();
    if (t == nullptr) throw CaseError(fmt::format("{}: must be a table", where(file, *out, "outputs")));
    TableReader r(*t, file, "study.outputs");
    s.outputs.vtk = r.optional_bool("vtk").value_or(false);
    s.outputs.solid_reduced_vtk_stride = r.optional_integer("solid_reduced_vtk_stride", 0, 1'000'000'000).value_or(0);
    r.finish();
  }
}

}  // namespace

StudySpec parse_study(const toml::table& root, const std::string& file) {
  const toml::node* node = root.get("study");
  const toml::table* st = node != nullptr ? node->as_table() : nullptr;
  if (st == nullptr) throw CaseError(fmt::format("{}: [study] must be a table", file));
  StudySpec s;
  check_study_keys(*st, file);
  parse_models(*st, file, s);
  parse_checks(*st, file, s);
  parse_extrapolation(*st, file, s);
  parse_pose_sets(*st, file, s);
  parse_outputs(*st, file, s);
  s.content_hash = case_content_hash(root);
  return s;
}

}  // namespace pkm::casefile
