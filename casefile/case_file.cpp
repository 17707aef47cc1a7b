#include "casefile/case_file.hpp"

#include <cstring>

#include <fmt/format.h>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "casefile/case_error.hpp"
#include "casefile/detail/sections.hpp"
#include "casefile/detail/table_reader.hpp"
#include "core/hash.hpp"
#include "core/units.hpp"
#include "geometry/errors.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::casefile {

namespace {

using core::kPi;

// The components of a --set key, TOML's dotted key: bare parts, or parts in double or single
// quotes that may hold dots, spaces and '=' ("sensitivity.uncertain.\"R E_eye\""; no escapes).
// Returns the components and the key's length in `text` (where its '=' is).
std::pair<std::vector<std::string>, std::size_t> override_key(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '"' || ch == '\'') {
      const auto close = text.find(ch, i + 1);
      if (close == std::string::npos)
        throw CaseError(fmt::format("--set \"{}\": the quote at {} of the key is not closed", text, i + 1));
      part += text.substr(i + 1, close - i - 1);
      quoted = true;
      i = close;
    } else if (ch == '.' || ch == '=') {
      if (part.empty() && !quoted) {
        throw CaseError(
            fmt::format("--set \"{}\": empty component in key \"{}\"", text, text.substr(0, text.find('='))));
      }
      parts.push_back(part);
      part.clear();
      quoted = false;
      if (ch == '=') return {parts, i};
    } else {
      part += ch;
    }
  }
  throw CaseError(fmt::format("--set \"{}\": expected key=value (for example pose.beta_deg=5)", text));
}

// Applies one "a.b.c=value" override to the parsed document.
void apply_override(toml::table& root, const std::string& text) {
  if (text.empty() || text.front() == '=') {
    throw CaseError(fmt::format("--set \"{}\": expected key=value (for example pose.beta_deg=5)", text));
  }
  const auto [parts, eq] = override_key(text);
  const std::string value = text.substr(eq + 1);
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (n == nullptr) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    t = n->as_table();
    if (t == nullptr) throw CaseError(fmt::format("--set \"{}\": \"{}\" is not a table", text, parts[i]));
  }
  try {
    const std::string source = "v = " + value;
    toml::table parsed = toml::parse(std::string_view(source), std::string_view("--set"));
    t->insert_or_assign(parts.back(), *parsed.get("v"));
  } catch (const toml::parse_error&) {
    // Digits that TOML cannot read are an integer beyond 64 bits, not a word.
    const bool digits = value.find_first_not_of("+-0123456789_") == std::string::npos &&
                        value.find_first_of("0123456789") != std::string::npos;
    if (digits) {
      throw CaseError(
          fmt::format("--set \"{}\": {} is outside the range of a 64-bit integer (-2^63 to 2^63-1)", text, value));
    }
    t->insert_or_assign(parts.back(), value);  // a bare word, e.g. pose.configuration=III
  }
}

geometry::LegParameters parse_mechanism(TableReader r) {
  geometry::LegParameters p;
  p.platform_side_m = r.length_mm("platform_side_mm");
  p.link_length_prrs_m = r.length_mm("link_length_prrs_mm");
  p.link_length_prps_config1_m = r.length_mm("link_length_prps_config1_mm");
  p.link_length_prps_config3_m = r.length_mm("link_length_prps_config3_mm");
  p.dc_m = r.length_mm("dc_mm");
  p.end_link_m = r.length_mm("end_link_mm");
  p.actuator_zero_length_m = r.length_mm("actuator_zero_length_mm");
  p.stroke_max_m = r.length_mm("stroke_max_mm");
  p.segment_initial_m = r.length_mm("segment_initial_mm");
  p.segment_middle_m = r.length_mm("segment_middle_mm");
  p.segment_end_m = r.length_mm("segment_end_mm");
  p.s_joint_min_rad = r.angle_deg("s_joint_min_deg");
  p.s_joint_max_rad = r.angle_deg("s_joint_max_deg");
  p.r_joint_min_rad = r.angle_deg("r_joint_min_deg");
  p.r_joint_max_rad = r.angle_deg("r_joint_max_deg");
  p.link_diameter_m = r.length_mm("link_diameter_mm");
  p.zero_stroke_position_prrs_m = r.length_mm("zero_stroke_position_prrs_mm");
  p.zero_stroke_position_prps_m = r.length_mm("zero_stroke_position_prps_mm");
  for (const char* key :
       {"platform_side_mm", "link_length_prrs_mm", "link_length_prps_config1_mm", "link_length_prps_config3_mm",
        "dc_mm", "end_link_mm", "actuator_zero_length_mm", "stroke_max_mm", "segment_initial_mm", "segment_middle_mm",
        "segment_end_mm", "link_diameter_mm", "zero_stroke_position_prrs_mm", "zero_stroke_position_prps_mm"}) {
    r.require_range(key, r.number(key), 1e-3, 1e5, "mm");
  }
  for (const char* key : {"s_joint_min_deg", "s_joint_max_deg", "r_joint_min_deg", "r_joint_max_deg"}) {
    r.require_range(key, r.number(key), 0.0, 180.0, "deg");
  }
  r.finish();
  try {
    geometry::validate(p);
  } catch (const geometry::ParameterError& e) {
    throw CaseError(fmt::format("{}: [mechanism]: {}", r.file(), e.what()));
  }
  return p;
}

PoseSpec parse_pose(TableReader r) {
  PoseSpec s;
  const std::string conf = r.string("configuration", {"I", "III"});
  s.configuration = conf == "I" ? geometry::Configuration::I : geometry::Configuration::III;
  const bool c1 = s.configuration == geometry::Configuration::I;
  const std::array<const char*, 3> keys = c1 ? std::array<const char*, 3>{"alpha_deg", "beta_deg", "zc_mm"}
                                             : std::array<const char*, 3>{"alpha_prime_deg", "gamma_deg", "yc_mm"};
  const std::array<const char*, 3> other = c1 ? std::array<const char*, 3>{"alpha_prime_deg", "gamma_deg", "yc_mm"}
                                              : std::array<const char*, 3>{"alpha_deg", "beta_deg", "zc_mm"};
  for (const char* k : other) {
    if (r.has(k)) {
      throw CaseError(fmt::format("{}: is a coordinate of the other configuration; configuration {} uses {}, {}, {}",
                                  r.where(k), conf, keys[0], keys[1], keys[2]));
    }
  }
  if (r.has("strokes_mm")) {
    for (const char* k : keys) {
      if (r.has(k))
        throw CaseError(fmt::format("{}: give either strokes_mm or the pose coordinates, not both", r.where(k)));
    }
    s.kind = PoseSpec::Kind::strokes;
    const auto v = r.numbers("strokes_mm", 3);
    for (std::size_t i = 0; i < 3; ++i) s.strokes_m[i] = core::mm_to_m(v[i]);
  } else {
    s.kind = PoseSpec::Kind::coordinates;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto v = r.number_or_word(keys[i], "home");
      if (!v) continue;
      if (i < 2) {
        r.require_range(keys[i], *v, -180.0, 180.0, "deg");
        s.q[i] = core::deg_to_rad(*v);
      } else {
        r.require_range(keys[i], *v, -1e4, 1e4, "mm");
        s.q[i] = core::mm_to_m(*v);
      }
    }
  }
  s.allow_limit_violations = r.optional_bool("allow_limit_violations").value_or(false);
  r.finish();
  return s;
}

WorkspaceSpec parse_workspace(TableReader r, geometry::Configuration c) {
  WorkspaceSpec w;
  if (auto n = r.optional_integer("samples", 1, 1'000'000'000)) w.samples = static_cast<std::size_t>(*n);
  if (auto s = r.optional_integer("seed", 0, INT64_MAX)) w.seed = static_cast<std::uint64_t>(*s);
  w.box = parse_coordinate_box(r, c);
  r.finish();
  return w;
}

}  // namespace

CaseFile parse_case(std::string_view text, const std::string& origin, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", origin, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
  for (const auto& o : overrides) apply_override(root, o);

  TableReader r(root, origin, "");
  CaseFile c;
  c.path = origin;
  auto meta = r.table("case");
  if (!meta) throw CaseError(fmt::format("{}: missing required table [case]", origin));
  c.name = meta->string("name");
  c.description = meta->optional_string("description").value_or("");
  meta->finish();

  auto mech = r.table("mechanism");
  if (!mech) throw CaseError(fmt::format("{}: missing required table [mechanism]", origin));
  c.mechanism = parse_mechanism(*mech);
  auto pose = r.table("pose");
  if (!pose) throw CaseError(fmt::format("{}: missing required table [pose]", origin));
  c.pose = parse_pose(*pose);
  if (auto ws = r.table("workspace")) c.workspace = parse_workspace(*ws, c.pose.configuration);
  if (auto ph = r.table("physical"))
    c.physical = parse_physical(*ph, &c.joint_stiffness_file, &c.joint_matrices, &c.joint_contact_tangents);
  if (auto an = r.table("analytic")) c.analytic = parse_analytic_options(*an);
  if (auto fe = r.table("fe")) c.fe = parse_fe(*fe);
  if (c.fe.joint_matrices == JointMatrixSource::joint_stiffness_file) {
    if (c.joint_stiffness_file.empty()) {
      throw CaseError(
          fmt::format("{}: [fe] joint_matrices = \"joint_stiffness_file\" needs [physical] "
                      "joint_stiffness_file (a file `pkmfem joints` wrote); the case gives Ksp and Krp "
                      "inline",
                      origin));
    }
    if (c.joint_matrices.size() != 2) {
      throw CaseError(
          fmt::format("{}: [fe] joint_matrices = \"joint_stiffness_file\": {} has no [matrices.spherical] "
                      "and [matrices.revolute] (written from version 4 on: run `pkmfem joints` again)",
                      origin, c.joint_stiffness_file));
    }
    if (c.fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids) {
      // The tangents of the case's link load; the others are not used.
      std::erase_if(c.joint_contact_tangents,
                    [&](const JointContactTangentRecord& t) { return t.link != c.fe.joint_contact_link_load; });
      if (c.joint_contact_tangents.size() != 2) {
        throw CaseError(fmt::format(
            "{}: [fe] joint_matrices = \"joint_stiffness_file\" with joint_springs = \"contact_tangent_solids\": {} "
            "has no [contact_tangents] (written from version 5 on, with [joints.contact] interface = \"contact\": run "
            "`pkmfem joints` with it)",
            origin, c.joint_stiffness_file));
      }
      for (const auto& t : c.joint_contact_tangents) {
        if (!t.has_tangent()) {
          throw CaseError(fmt::format(
              "{}: [fe] joint_matrices = \"joint_stiffness_file\", joint_springs = \"contact_tangent_solids\" and "
              "joint_contact_link_load = \"{}\": {} [contact_tangents.{}] has no tangent: {}",
              origin, mesh::name(t.link), c.joint_stiffness_file, contact_tangent_key(t.joint, t.link), t.no_tangent));
        }
      }
    } else {
      c.joint_contact_tangents.clear();
    }
  } else {
    c.joint_contact_tangents.clear();
  }
  if (auto j = r.table("joints")) c.joints = parse_joints(*j);
  if (auto sens = r.table("sensitivity")) c.uncertainty = parse_sensitivity(*sens);
  if (c.uncertainty) check_joint_spread(*c.uncertainty, c.joints);
  if (r.table("study")) c.study = parse_study(root, origin);
  if (c.study && c.study->monte_carlo_samples > 0 &&
      (!c.study->sensitivity || !c.uncertainty || c.uncertainty->inputs.empty())) {
    throw CaseError(fmt::format(
        "{}: [study] monte_carlo_samples = {} samples the case's [sensitivity.uncertain] inputs at every pose: it "
        "needs [study] sensitivity = true (here {}) and at least one uncertain input (here {})",
        origin, c.study->monte_carlo_samples, c.study->sensitivity,
        c.uncertainty ? fmt::format("{}", c.uncertainty->inputs.size()) : std::string("no [sensitivity] section")));
  }
  // The models that sample: those that record their sensitivity (batch::why_no_monte_carlo
  // checks the spread against each model: the reduced solid legs' links, the joint solids).
  const auto samples = [](StudyModel m) { return records_sensitivity(m); };
  if (c.study && c.study->monte_carlo_samples > 0 &&
      std::none_of(c.study->models.begin(), c.study->models.end(), samples)) {
    throw CaseError(fmt::format(
        "{}: [study] monte_carlo_samples = {} samples the models that record their sensitivity, and [study] "
        "models has none (analytic_paper, analytic_consistent, fe_beam, fe_solid_reduced, fe_beam_joint_solids, "
        "fe_solid_reduced_joint_solids)",
        origin, c.study->monte_carlo_samples));
  }
  if (c.study && !c.joint_stiffness_file.empty()) {
    // The hash covers the case text, where a joint stiffness file is only a path: fold in the
    // Ksp and Krp read from it, so that a rewritten file does not reuse the stored records.
    // With [fe] joint_matrices from the file, its joint matrices too.
    std::uint64_t h = c.study->content_hash;
    std::vector<double> folded{c.physical.s_joint_stiffness_n_per_m, c.physical.r_joint_stiffness_n_per_m};
    if (c.fe.joint_matrices == JointMatrixSource::joint_stiffness_file) {
      for (const auto& m : c.joint_matrices) folded.insert(folded.end(), m.stiffness.begin(), m.stiffness.end());
      for (const auto& t : c.joint_contact_tangents)
        folded.insert(folded.end(), t.stiffness.begin(), t.stiffness.end());
    }
    for (const double v : folded) {
      char bytes[sizeof(double)];
      std::memcpy(bytes, &v, sizeof v);
      h = core::fnv1a64(std::string_view(bytes, sizeof bytes), h);
    }
    c.study->content_hash = h;
  }
  r.finish();
  return c;
}

CaseFile load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw CaseError(fmt::format("{}: cannot open the case file", path));
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_case(buf.str(), path, overrides);
}

geometry::PoseCoordinates resolve_pose(const CaseFile& c) {
  const auto home = geometry::home_pose(c.mechanism, c.pose.configuration);
  if (c.pose.kind == PoseSpec::Kind::strokes) {
    return geometry::forward_kinematics_from_home(c.mechanism, c.pose.configuration, c.pose.strokes_m)
        .state.coordinates;
  }
  geometry::PoseCoordinates q = home;
  for (std::size_t i = 0; i < 3; ++i) {
    if (c.pose.q[i]) q.q[i] = *c.pose.q[i];
  }
  return q;
}

geometry::LegState resolve_state(const CaseFile& c) {
  try {
    return geometry::inverse_kinematics(c.mechanism, resolve_pose(c));
  } catch (const geometry::PoseError& e) {
    throw geometry::PoseError(fmt::format("{}: [pose]: {}", c.path, e.what()), e.limb());
  }
}

}  // namespace pkm::casefile
