#include "batch/pose_record.hpp"

#include "analytic/model_options.hpp"
#include "casefile/fe_section.hpp"
#include "core/name_table.hpp"
#include "core/units.hpp"
#include "postproc/matrix_json.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

constexpr core::NameTable<PoseStatus, 3> kStatusNames{
    {{PoseStatus::ok, "ok"}, {PoseStatus::partial, "partial"}, {PoseStatus::failed, "failed"}}};

// The words of the record's "convention" that hold for every record.
constexpr const char* kFrame = "O";
constexpr const char* kOrder = "x, y, z, u, v, w (forces then moments; translations then rotations)";

// compliance_trace is +inf for a K that is not positive definite: JSON writes it as null.
json indices_json(const analytic::StiffnessIndices& ix) {
  return {{"diagonal", ix.diagonal},
          {"eigenvalues", ix.eigenvalues},
          {"determinant", ix.determinant},
          {"compliance_trace", ix.compliance_trace},
          {"ksi", ix.ksi},
          {"symmetry_error", ix.symmetry_error},
          {"positive_definite", ix.positive_definite}};
}

json model_json(const ModelResult& m) {
  json j = {{"k", postproc::matrix_json(m.k)}, {"indices", indices_json(m.indices)}};
  if (const auto* fe = std::get_if<FeLegFigures>(&m.figures)) {
    j["dofs"] = fe->dofs;
    j["symmetry_error"] = fe->symmetry_error;
    j["equilibrium_residual"] = fe->equilibrium_residual;
    j["beam_theory"] = casefile::to_string(fe->beam_theory);
    j["elements_per_link"] = fe->elements_per_link;
    j["joint_springs"] = mesh::to_string(fe->joint_springs);
  }
  if (const auto* x = std::get_if<ExtrapolatedFigures>(&m.figures)) {
    j["dofs"] = x->dofs;
    j["joint_springs"] = mesh::to_string(x->joint_springs);
    j["richardson"] = to_json(x->richardson);
  }
  if (m.sensitivity) j["sensitivity"] = to_json(*m.sensitivity);
  return j;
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

}  // namespace

const char* to_string(PoseStatus s) noexcept {
  return core::name_in(kStatusNames, s);
}

std::vector<std::string> pose_status_names() {
  return core::names_in(kStatusNames);
}

std::optional<PoseStatus> find_pose_status(std::string_view s) noexcept {
  return core::find_in(kStatusNames, s);
}

RecordConvention record_convention(const analytic::StiffnessMatrix& k) noexcept {
  return {k.reference, k.reference_point_m, k.homogenisation, k.characteristic_length_m};
}

json to_json(const RecordConvention& c) {
  return {{"reference", analytic::to_string(c.reference)},
          {"reference_point_m", {c.reference_point_m.x(), c.reference_point_m.y(), c.reference_point_m.z()}},
          {"homogenisation", analytic::to_string(c.homogenisation)},
          {"characteristic_length_m", c.characteristic_length_m},
          {"frame", kFrame},
          {"order", kOrder}};
}

json to_json(const RecordedError& e) {
  json j = {{"model", e.model}, {"type", e.type}, {"message", e.message}};
  if (e.kind) j["kind"] = core::to_string(*e.kind);
  return j;
}

std::array<double, 3> q_display(const PoseRecord& r) noexcept {
  return {r.q[0] * 180.0 / core::kPi, r.q[1] * 180.0 / core::kPi, r.q[2] * 1e3};
}

json to_json(const PoseRecord& r) {
  json j;
  j["format"] = kRecordFormat;
  j["format_version"] = kRecordFormatVersion;
  j["key"] = r.key;
  j["case_hash"] = r.case_hash;
  j["configuration"] = geometry::to_string(r.configuration);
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

}  // namespace pkm::batch
