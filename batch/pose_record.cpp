#include "batch/pose_record.hpp"

#include <fmt/format.h>

#include "analytic/model_options.hpp"
#include "casefile/fe_section.hpp"
#include "core/name_table.hpp"
#include "postproc/matrix_json.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

constexpr core::NameTable<PoseStatus, 3> kStatusNames{
    {{PoseStatus::ok, "ok"}, {PoseStatus::partial, "partial"}, {PoseStatus::failed, "failed"}}};

// The words of the record's "convention" that hold for every record.
constexpr const char* kFrame = "O";
constexpr const char* kOrder = "x, y, z, u, v, w (forces then moments; translations then rotations)";

core::Error unknown_name(const char* what, const std::string& name) {
  return core::Error(core::ErrorKind::io, fmt::format("{} \"{}\" is not one this pkmfem writes", what, name));
}

core::Matrix6 matrix_from_json(const json& m) {
  core::Matrix6 k;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      k(i, j) = m.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j)).get<double>();
  return k;
}

json indices_json(const analytic::StiffnessIndices& ix) {
  return {{"diagonal", ix.diagonal},
          {"eigenvalues", ix.eigenvalues},
          {"determinant", ix.determinant},
          {"compliance_trace", ix.compliance_trace},
          {"ksi", ix.ksi},
          {"symmetry_error", ix.symmetry_error},
          {"positive_definite", ix.positive_definite}};
}

analytic::StiffnessIndices indices_from_json(const json& j) {
  analytic::StiffnessIndices ix;
  ix.diagonal = j.at("diagonal").get<std::array<double, 6>>();
  ix.eigenvalues = j.at("eigenvalues").get<std::array<double, 6>>();
  ix.determinant = j.at("determinant").get<double>();
  ix.compliance_trace = j.at("compliance_trace").get<double>();
  ix.ksi = j.at("ksi").get<double>();
  ix.symmetry_error = j.at("symmetry_error").get<double>();
  ix.positive_definite = j.at("positive_definite").get<bool>();
  return ix;
}

}  // namespace

json to_json(const RecordConvention& c) {
  return {{"reference", analytic::to_string(c.reference)},
          {"reference_point_m", {c.reference_point_m.x(), c.reference_point_m.y(), c.reference_point_m.z()}},
          {"homogenisation", analytic::to_string(c.homogenisation)},
          {"characteristic_length_m", c.characteristic_length_m},
          {"frame", kFrame},
          {"order", kOrder}};
}

namespace {

RecordConvention convention_from_json(const json& j) {
  RecordConvention c;
  c.reference = analytic::parse_reference_point(j.at("reference").get<std::string>());
  const auto& p = j.at("reference_point_m");
  c.reference_point_m = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
  c.homogenisation = analytic::parse_homogenisation(j.at("homogenisation").get<std::string>());
  c.characteristic_length_m = j.at("characteristic_length_m").get<double>();
  return c;
}

}  // namespace

json to_json(const RecordedError& e) {
  json j = {{"model", e.model}, {"type", e.type}, {"message", e.message}};
  if (e.kind) j["kind"] = core::to_string(*e.kind);
  return j;
}

namespace {

RecordedError error_from_json(const json& j) {
  RecordedError e{j.at("model").get<std::string>(), std::nullopt, j.at("type").get<std::string>(),
                  j.at("message").get<std::string>()};
  if (j.contains("kind")) {
    const auto name = j["kind"].get<std::string>();
    e.kind = core::find_error_kind(name);
    if (!e.kind) throw unknown_name("error kind", name);
  }
  return e;
}

json model_json(const ModelResult& m) {
  json j = {{"k", postproc::matrix_json(m.k)}, {"indices", indices_json(m.indices)}};
  if (m.fe_leg) {
    j["dofs"] = m.fe_leg->dofs;
    j["symmetry_error"] = m.fe_leg->symmetry_error;
    j["equilibrium_residual"] = m.fe_leg->equilibrium_residual;
    j["beam_theory"] = casefile::to_string(m.fe_leg->beam_theory);
    j["elements_per_link"] = m.fe_leg->elements_per_link;
    j["joint_springs"] = mesh::to_string(m.fe_leg->joint_springs);
  }
  if (m.extrapolated) {
    j["dofs"] = m.extrapolated->dofs;
    j["joint_springs"] = mesh::to_string(m.extrapolated->joint_springs);
    j["richardson"] = m.extrapolated->richardson;
  }
  if (!m.sensitivity.is_null()) j["sensitivity"] = m.sensitivity;
  return j;
}

// An FE leg's block has "beam_theory"; the extrapolated model's has "richardson"; an analytic
// model's neither.
ModelResult model_from_json(const json& j) {
  ModelResult m;
  m.k = matrix_from_json(j.at("k"));
  m.indices = indices_from_json(j.at("indices"));
  if (j.contains("beam_theory")) {
    m.fe_leg = FeLegFigures{j.at("dofs").get<std::int64_t>(),
                            j.at("symmetry_error").get<double>(),
                            j.at("equilibrium_residual").get<double>(),
                            casefile::parse_beam_theory(j["beam_theory"].get<std::string>()),
                            j.at("elements_per_link").get<int>(),
                            casefile::parse_joint_springs(j.at("joint_springs").get<std::string>())};
  }
  if (j.contains("richardson")) {
    m.extrapolated =
        ExtrapolatedFigures{j.at("dofs").get<std::int64_t>(),
                            casefile::parse_joint_springs(j.at("joint_springs").get<std::string>()), j["richardson"]};
  }
  if (j.contains("sensitivity")) m.sensitivity = j["sensitivity"];
  return m;
}

json comparison_json(const ComparisonResult& c) {
  return {{"fe", c.fe},
          {"analytic", c.analytic},
          {"relative_tolerance", c.relative_tolerance},
          {"relative_difference", postproc::matrix_json(c.relative_difference)},
          {"significant_entries", c.significant_entries},
          {"disagreeing_entries", c.disagreeing_entries},
          {"max_relative_difference", c.max_relative_difference},
          {"all_agree", c.all_agree}};
}

ComparisonResult comparison_from_json(const json& j) {
  return {j.at("fe").get<std::string>(),
          j.at("analytic").get<std::string>(),
          j.at("relative_tolerance").get<double>(),
          matrix_from_json(j.at("relative_difference")),
          j.at("significant_entries").get<int>(),
          j.at("disagreeing_entries").get<int>(),
          j.at("max_relative_difference").get<double>(),
          j.at("all_agree").get<bool>()};
}

}  // namespace

const char* to_string(PoseStatus s) noexcept {
  return core::name_in(kStatusNames, s);
}

std::optional<PoseStatus> find_pose_status(std::string_view s) noexcept {
  return core::find_in(kStatusNames, s);
}

const char* configuration_name(geometry::Configuration c) noexcept {
  return c == geometry::Configuration::I ? "I" : "III";
}

RecordConvention record_convention(const analytic::StiffnessMatrix& k) noexcept {
  return {k.reference, k.reference_point_m, k.homogenisation, k.characteristic_length_m};
}

json to_json(const PoseRecord& r) {
  json j;
  j["format"] = kRecordFormat;
  j["format_version"] = kRecordFormatVersion;
  j["key"] = r.key;
  j["case_hash"] = r.case_hash;
  j["configuration"] = configuration_name(r.configuration);
  j["q"] = r.q;
  j["coordinate_names"] = r.coordinate_names;
  if (r.convention) j["convention"] = to_json(*r.convention);
  j["errors"] = json::array();
  for (const auto& e : r.errors) j["errors"].push_back(to_json(e));
  j["models"] = json::object();
  for (const auto& [name, m] : r.models) j["models"][name] = model_json(m);
  j["comparisons"] = json::object();
  for (const auto& [name, c] : r.comparisons) j["comparisons"][name] = comparison_json(c);
  j["status"] = to_string(r.status);
  if (r.timings) j["timings"] = *r.timings;
  return j;
}

PoseRecord pose_record_from_json(const json& j) {
  PoseRecord r;
  r.key = j.at("key").get<std::string>();
  r.case_hash = j.at("case_hash").get<std::string>();
  const auto configuration = j.at("configuration").get<std::string>();
  if (configuration != "I" && configuration != "III") throw unknown_name("configuration", configuration);
  r.configuration = configuration == "I" ? geometry::Configuration::I : geometry::Configuration::III;
  r.q = j.at("q").get<std::array<double, 3>>();
  r.coordinate_names = j.at("coordinate_names").get<std::array<std::string, 3>>();
  if (j.contains("convention")) r.convention = convention_from_json(j["convention"]);
  for (const auto& e : j.at("errors")) r.errors.push_back(error_from_json(e));
  for (const auto& [name, m] : j.at("models").items()) r.models.emplace(name, model_from_json(m));
  for (const auto& [name, c] : j.at("comparisons").items()) r.comparisons.emplace(name, comparison_from_json(c));
  const auto status = j.at("status").get<std::string>();
  const auto s = find_pose_status(status);
  if (!s) throw unknown_name("status", status);
  r.status = *s;
  if (j.contains("timings")) r.timings = j["timings"].get<std::map<std::string, double>>();
  return r;
}

PoseRecord without_timings(PoseRecord r) {
  r.timings.reset();
  return r;
}

}  // namespace pkm::batch
