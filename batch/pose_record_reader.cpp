// pose_record_from_json: the reading half of the record's JSON mapping (batch/pose_record.hpp).
// Every field is checked for presence, type and range as it is read, and a defect is named by
// its path in the record ("models.fe_beam.indices.ksi is \"x\", not a finite number").
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "analytic/model_options.hpp"
#include "batch/pose_record.hpp"
#include "batch/record_values.hpp"
#include "casefile/fe_section.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

core::Error defect(const std::string& where, const json& v, const char* expected) {
  return core::Error(core::ErrorKind::io, fmt::format("{} is {}, not {}", where, brief(v), expected));
}

// The fields of one JSON object of the record, read with their paths.
class Fields {
 public:
  Fields(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) throw defect(where_.empty() ? "the record" : where_, j_, "an object");
  }

  [[nodiscard]] std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  [[nodiscard]] bool has(const char* key) const { return j_.contains(key); }
  [[nodiscard]] const std::string& where() const { return where_; }

  [[nodiscard]] const json& at(const char* key) const {
    if (!j_.contains(key)) {
      throw core::Error(core::ErrorKind::io, where_.empty() ? fmt::format("missing \"{}\"", key)
                                                            : fmt::format("{} has no \"{}\"", where_, key));
    }
    return j_[key];
  }
  [[nodiscard]] Fields object(const char* key) const { return {at(key), path(key)}; }

  /// A finite number; with `null_is_inf`, null reads as +inf (how JSON stores an infinite value).
  [[nodiscard]] double number(const char* key, bool null_is_inf = false) const {
    const json& v = at(key);
    if (null_is_inf && v.is_null()) return std::numeric_limits<double>::infinity();
    if (!finite_number(v)) throw defect(path(key), v, "a finite number");
    return v.get<double>();
  }
  /// A whole number within [lo, hi] (a JSON integer, so 2.0 or 1e300 is refused).
  [[nodiscard]] std::int64_t integer(const char* key, std::int64_t lo, std::int64_t hi) const {
    const json& v = at(key);
    const bool whole =
        v.is_number_integer() && (v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                                                         : v.get<std::int64_t>() <= hi);
    if (!whole || v.get<std::int64_t>() < lo) {
      throw defect(path(key), v, fmt::format("a whole number from {} to {}", lo, hi).c_str());
    }
    return v.get<std::int64_t>();
  }
  [[nodiscard]] bool flag(const char* key) const {
    const json& v = at(key);
    if (!v.is_boolean()) throw defect(path(key), v, "true or false");
    return v.get<bool>();
  }
  [[nodiscard]] std::string text(const char* key) const {
    const json& v = at(key);
    if (!v.is_string()) throw defect(path(key), v, "a string");
    return v.get<std::string>();
  }
  /// The enumerator that `find` (string -> optional enumerator) reads from the string at
  /// `key`; `names` lists the names it knows, for the message.
  template <class Find>
  [[nodiscard]] auto name(const char* key, Find find, const std::vector<std::string>& names) const {
    const json& v = at(key);
    const auto e = v.is_string() ? find(v.get<std::string>()) : std::nullopt;
    if (!e) throw defect(path(key), v, fmt::format("one of: {}", fmt::join(names, ", ")).c_str());
    return *e;
  }
  /// Exactly N finite numbers.
  template <std::size_t N>
  [[nodiscard]] std::array<double, N> numbers(const char* key) const {
    const json& v = at(key);
    if (!v.is_array() || v.size() != N) throw defect(path(key), v, fmt::format("{} numbers", N).c_str());
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      if (!finite_number(v[i])) throw defect(fmt::format("{}[{}]", path(key), i), v[i], "a finite number");
      out[i] = v[i].get<double>();
    }
    return out;
  }
  [[nodiscard]] core::Matrix6 matrix6(const char* key) const {
    const json& v = at(key);
    if (!v.is_array() || v.size() != 6) throw defect(path(key), v, "6 rows");
    core::Matrix6 m;
    for (std::size_t i = 0; i < 6; ++i) {
      const json& row = v[i];
      if (!row.is_array() || row.size() != 6) {
        throw core::Error(core::ErrorKind::io, fmt::format("{} row {} is not 6 entries", path(key), i + 1));
      }
      for (std::size_t j = 0; j < 6; ++j) {
        if (!finite_number(row[j])) {
          throw defect(fmt::format("{} entry ({}, {})", path(key), i + 1, j + 1), row[j], "a finite number");
        }
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j].get<double>();
      }
    }
    return m;
  }

 private:
  const json& j_;
  std::string where_;
};

// The parsers of case files and options throw on an unknown name; here it is a defect of the
// record, named with its path.
template <class Parse>
auto found_by(Parse parse) {
  return [parse](const std::string& s) -> std::optional<decltype(parse(s))> {
    try {
      return parse(s);
    } catch (const core::Error&) {
      return std::nullopt;
    }
  };
}

constexpr std::int64_t kMaxCount = 9007199254740992;  // 2^53: every count is exact in a double too

analytic::StiffnessIndices indices_from(const Fields& f) {
  analytic::StiffnessIndices ix;
  ix.diagonal = f.numbers<6>("diagonal");
  ix.eigenvalues = f.numbers<6>("eigenvalues");
  ix.determinant = f.number("determinant");
  ix.compliance_trace = f.number("compliance_trace", true);  // +inf: K not positive definite
  ix.ksi = f.number("ksi");
  ix.symmetry_error = f.number("symmetry_error");
  ix.positive_definite = f.flag("positive_definite");
  return ix;
}

RecordConvention convention_from(const Fields& f) {
  RecordConvention c;
  c.reference = f.name("reference", found_by([](const std::string& s) { return analytic::parse_reference_point(s); }),
                       analytic::reference_point_names());
  const auto p = f.numbers<3>("reference_point_m");
  c.reference_point_m = {p[0], p[1], p[2]};
  c.homogenisation =
      f.name("homogenisation", found_by([](const std::string& s) { return analytic::parse_homogenisation(s); }),
             analytic::homogenisation_names());
  c.characteristic_length_m = f.number("characteristic_length_m");
  return c;
}

RecordedError error_from(const Fields& f) {
  RecordedError e{f.text("model"), std::nullopt, f.text("type"), f.text("message")};
  if (f.has("kind")) {
    e.kind = f.name(
        "kind", [](const std::string& s) { return core::find_error_kind(s); }, core::error_kind_names());
  }
  return e;
}

// An FE leg's block has "beam_theory"; the extrapolated model's has "richardson"; an analytic
// model's neither.
ModelResult model_from(const Fields& f) {
  ModelResult m;
  m.k = f.matrix6("k");
  m.indices = indices_from(f.object("indices"));
  const auto joint_springs = [&] {
    return f.name(
        "joint_springs", [](const std::string& s) { return mesh::find_joint_representation(s); },
        mesh::joint_representation_names());
  };
  if (f.has("beam_theory") && f.has("richardson")) {
    throw core::Error(core::ErrorKind::io,
                      fmt::format("{} has both \"beam_theory\" (an FE leg) and \"richardson\" (the extrapolated "
                                  "model)",
                                  f.where()));
  }
  if (f.has("beam_theory")) {
    m.figures =
        FeLegFigures{f.integer("dofs", 0, kMaxCount),
                     f.number("symmetry_error"),
                     f.number("equilibrium_residual"),
                     f.name("beam_theory", found_by(casefile::parse_beam_theory), casefile::beam_theory_names()),
                     static_cast<int>(f.integer("elements_per_link", 1, 10000)),
                     joint_springs()};
  } else if (f.has("richardson")) {
    m.figures = ExtrapolatedFigures{f.integer("dofs", 0, kMaxCount), joint_springs(),
                                    extrapolation_record_from_json(f.at("richardson"), f.path("richardson"))};
  }
  if (f.has("sensitivity")) {
    m.sensitivity = sensitivity_record_from_json(f.at("sensitivity"), f.path("sensitivity"));
  }
  return m;
}

ComparisonResult comparison_from(const Fields& f) {
  return {f.text("fe"),
          f.text("analytic"),
          f.number("relative_tolerance"),
          f.matrix6("relative_difference"),
          static_cast<int>(f.integer("significant_entries", 0, 36)),
          static_cast<int>(f.integer("disagreeing_entries", 0, 36)),
          f.number("max_relative_difference"),
          f.flag("all_agree")};
}

}  // namespace

PoseRecord pose_record_from_json(const json& j) {
  const Fields f(j, "");
  PoseRecord r;
  r.key = f.text("key");
  r.case_hash = f.text("case_hash");
  r.configuration = f.name(
      "configuration", [](const std::string& s) { return geometry::find_configuration(s); },
      geometry::configuration_names());
  r.q = f.numbers<3>("q");
  const json& names = f.at("coordinate_names");
  if (!names.is_array() || names.size() != 3 ||
      !std::all_of(names.begin(), names.end(), [](const json& n) { return n.is_string(); })) {
    throw defect(f.path("coordinate_names"), names, "three strings");
  }
  r.coordinate_names = names.get<std::array<std::string, 3>>();
  if (f.has("convention")) r.convention = convention_from(f.object("convention"));
  const json& errors = f.at("errors");
  if (!errors.is_array()) throw defect(f.path("errors"), errors, "an array");
  for (std::size_t i = 0; i < errors.size(); ++i)
    r.errors.push_back(error_from({errors[i], fmt::format("errors[{}]", i)}));
  const Fields models = f.object("models");
  for (const auto& [name, m] : f.at("models").items()) r.models.emplace(name, model_from({m, models.path(name)}));
  const Fields comparisons = f.object("comparisons");
  for (const auto& [name, c] : f.at("comparisons").items()) {
    r.comparisons.emplace(name, comparison_from({c, comparisons.path(name)}));
  }
  r.status = f.name(
      "status", [](const std::string& s) { return find_pose_status(s); }, pose_status_names());
  if (f.has("timings")) {
    const Fields t = f.object("timings");
    std::map<std::string, double> seconds;
    for (const auto& [name, v] : f.at("timings").items()) seconds[name] = t.number(name.c_str());
    r.timings = std::move(seconds);
  }
  return r;
}

}  // namespace pkm::batch
