// read_joint_stiffness_file: the joint stiffness file read and validated (format:
// docs/joints.md). Every refusal names the file, the table, the key and the value.
#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "casefile/case_error.hpp"
#include "casefile/detail/joint_curve_columns.hpp"
#include "casefile/detail/table_reader.hpp"
#include "casefile/joint_stiffness_file.hpp"

namespace pkm::casefile {

namespace {

// The value of one joint's table; `directions` are those the file's version and interface allow.
JointStiffnessValue read_value(TableReader r, mesh::JointType joint,
                               const std::vector<mesh::JointDirection>& directions,
                               const std::vector<ValueSource>& value_sources) {
  JointStiffnessValue v;
  v.value_n_per_m = r.number("value_n_per_m");
  if (!(v.value_n_per_m > 0.0)) {
    throw CaseError(fmt::format("{}: value {} N/m must be > 0", r.where("value_n_per_m"), v.value_n_per_m));
  }
  (void)r.string("joint", {mesh::name(joint)});
  std::vector<std::string> names;
  for (const auto d : directions) names.emplace_back(mesh::name(d));
  v.direction = *mesh::find_direction(joint, r.string("direction", names));
  std::vector<std::string> source_names;
  for (const auto s : value_sources) source_names.emplace_back(name(s));
  v.value_source = *find_value_source(r.string("value_source", source_names));
  v.meaning = r.string("meaning");
  r.finish();
  return v;
}

toml::table parse_document(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(fmt::format("{}: cannot open the joint stiffness file", path));
  std::stringstream buf;
  buf << in.rdbuf();
  try {
    return toml::parse(buf.str(), path);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", path, e.source().begin.line, e.source().begin.column,
                                e.description()));
  }
}

TableReader required(TableReader& r, const char* name) {
  auto t = r.table(name);
  if (!t) throw CaseError(fmt::format("{}: missing required table [{}]", r.file(), name));
  return *t;
}

// [file]: the format's name and a version this pkmfem reads.
int read_version(TableReader& r) {
  auto t = r.table("file");
  if (!t) throw CaseError(fmt::format("{}: missing table [file]: not a {} file", r.file(), kJointStiffnessFormat));
  const std::string format = t->string("format");
  if (format != kJointStiffnessFormat) {
    throw CaseError(fmt::format("{}: format \"{}\" is not \"{}\"", t->where("format"), format, kJointStiffnessFormat));
  }
  const auto version = t->integer("version", 0, 1'000'000);
  if (version < 1 || version > kJointStiffnessVersion) {
    throw CaseError(fmt::format("{}: version {} is not supported (this pkmfem reads versions 1 to {})",
                                t->where("version"), version, kJointStiffnessVersion));
  }
  t->finish();
  return static_cast<int>(version);
}

// [model], [ksp], [krp] and [provenance]. Version 1 knows the bonded interface only; the
// model's interface is read first, so that the value sources can be checked against it.
void read_values(TableReader& r, JointStiffnessFile& f) {
  {
    auto t = required(r, "model");
    f.interface_model = t.string("interface", f.version == 1 ? std::vector<std::string>{"bonded"}
                                                             : std::vector<std::string>{"bonded", "contact"});
  }
  const bool contact = f.interface_model == "contact";
  const std::vector<ValueSource> sources =
      contact ? std::vector<ValueSource>{ValueSource::contact_secant, ValueSource::contact_tangent}
              : std::vector<ValueSource>{ValueSource::richardson, ValueSource::finest};
  using mesh::JointType;
  f.ksp = read_value(required(r, "ksp"), JointType::spherical, mesh::directions_of(JointType::spherical), sources);
  std::vector<mesh::JointDirection> r_directions = mesh::directions_of(JointType::revolute);
  if (contact && f.version == 2) std::erase(r_directions, mesh::JointDirection::revolute_axial);  // no curve there
  f.krp = read_value(required(r, "krp"), JointType::revolute, r_directions, sources);
  {
    auto t = required(r, "model");
    (void)t.string("interface");
    f.loading = t.string("loading");
    f.levels = static_cast<int>(t.integer("levels", 1, 100));
    f.refinement_ratio = t.number("refinement_ratio");
    if (!(f.refinement_ratio > 1.0)) {
      throw CaseError(fmt::format("{}: value {} must be > 1 (the element sizes shrink from level to level)",
                                  t.where("refinement_ratio"), f.refinement_ratio));
    }
    t.finish();
  }
  auto t = required(r, "provenance");
  f.case_file = t.string("case_file");
  f.case_fnv1a64 = t.string("case_fnv1a64");
  f.case_overrides = t.optional_string("case_overrides").value_or("");
  f.pkmfem_version = t.string("pkmfem_version");
  t.finish();
}

// Every entry of the array `key` > 0 (sizes, stiffnesses).
void require_positive(const TableReader& t, const char* key, const std::vector<double>& values, const char* unit) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0.0)) {
      throw CaseError(fmt::format("{}: entry {} is {} {}, must be > 0", t.where(key), i, values[i], unit));
    }
  }
}

// The array `key` of counts: every entry a positive integer.
std::vector<std::int64_t> positive_counts(TableReader& t, const char* key, std::size_t n) {
  std::vector<std::int64_t> out;
  for (double v : t.numbers(key, n)) {
    if (!(v >= 1.0 && v == std::floor(v)))
      throw CaseError(fmt::format("{}: value {} is not a positive integer", t.where(key), v));
    out.push_back(static_cast<std::int64_t>(v));
  }
  return out;
}

// [convergence.<joint>_<direction>]: the bonded levels of every direction.
void read_convergence(TableReader& r, JointStiffnessFile& f) {
  auto conv = required(r, "convergence");
  const auto n = static_cast<std::size_t>(f.levels);
  for (const auto direction : joint_direction_keys()) {
    auto t = conv.table(mesh::key(direction));
    if (!t) throw CaseError(fmt::format("{}: missing required table [convergence.{}]", r.file(), mesh::key(direction)));
    JointDirectionConvergence c;
    c.direction = direction;
    c.element_size_m = t->numbers("element_size_m", n);
    require_positive(*t, "element_size_m", c.element_size_m, "m");
    c.interface_element_size_m = t->numbers("interface_element_size_m", n);
    require_positive(*t, "interface_element_size_m", c.interface_element_size_m, "m");
    c.dofs = positive_counts(*t, "dofs", n);
    c.k_n_per_m = t->numbers("k_n_per_m", n);
    require_positive(*t, "k_n_per_m", c.k_n_per_m, "N/m");
    c.monotone = t->optional_bool("monotone").value_or(false);
    if (c.monotone) c.observed_order = t->number("observed_order");
    c.extrapolated = t->optional_bool("extrapolated").value_or(false);
    if (c.extrapolated && !c.monotone) {
      throw CaseError(
          fmt::format("{}: true, but monotone is not: Richardson needs monotone levels", t->where("extrapolated")));
    }
    c.extrapolated_n_per_m = t->number("value_n_per_m");
    if (!(c.extrapolated_n_per_m > 0.0)) {
      throw CaseError(fmt::format("{}: value {} N/m must be > 0", t->where("value_n_per_m"), c.extrapolated_n_per_m));
    }
    t->finish();
    f.convergence.push_back(std::move(c));
  }
  conv.finish();
}

// A 6 x 6 joint stiffness: finite, non-negative diagonal, symmetric to 1e-9 of its largest entry.
void check_joint_matrix(const TableReader& t, const std::vector<double>& k) {
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (!std::isfinite(k[i]))
      throw CaseError(fmt::format("{}: entry ({}, {}) is {}, not finite", t.where("stiffness"), i / 6, i % 6, k[i]));
  }
  double big = 0.0;
  for (double v : k) big = std::max(big, std::abs(v));
  for (int i = 0; i < 6; ++i) {
    const double d = k[static_cast<std::size_t>(7 * i)];
    if (!(d >= 0.0)) throw CaseError(fmt::format("{}: diagonal entry {} is {}, not >= 0", t.where("stiffness"), i, d));
    for (int j = 0; j < i; ++j) {
      const double a = k[static_cast<std::size_t>(6 * i + j)], b = k[static_cast<std::size_t>(6 * j + i)];
      if (std::abs(a - b) > 1e-9 * big) {
        throw CaseError(fmt::format("{}: not symmetric: entry ({}, {}) = {} but ({}, {}) = {}", t.where("stiffness"), i,
                                    j, a, j, i, b));
      }
    }
  }
}

// [matrices.spherical], [matrices.revolute] (version 4 on).
void read_matrices(TableReader& r, JointStiffnessFile& f) {
  auto mt = required(r, "matrices");
  for (const auto joint : {mesh::JointType::spherical, mesh::JointType::revolute}) {
    auto t = mt.table(mesh::name(joint));
    if (!t) throw CaseError(fmt::format("{}: missing required table [matrices.{}]", r.file(), mesh::name(joint)));
    JointMatrixRecord m;
    m.joint = joint;
    m.level = static_cast<int>(t->integer("level", 0, f.levels - 1));
    m.dofs = t->integer("dofs", 1, 1'000'000'000'000);
    m.frame = t->string("frame");
    m.freedoms = t->string("freedoms", {joint_freedom_names(joint)});
    m.relative_angle_deg = t->number("relative_angle_deg");
    t->require_range("relative_angle_deg", m.relative_angle_deg, joint == mesh::JointType::revolute ? -90.0 : 0.0,
                     joint == mesh::JointType::revolute ? 90.0 : 0.0, "deg");
    m.stiffness = t->numbers("stiffness", 36);
    check_joint_matrix(*t, m.stiffness);
    t->finish();
    f.matrices.push_back(std::move(m));
  }
  mt.finish();
}

// [contact.<joint>_<direction>]: one load-deflection curve of the finest contact level, and
// (version 3 on) the measure per contact level.
JointContactCurveRecord read_contact_curve(TableReader& k, mesh::JointDirection direction,
                                           const JointContactSettings& c, int version) {
  const auto m = static_cast<std::size_t>(c.load_steps + 1);
  JointContactCurveRecord cr;
  cr.direction = direction;
  cr.load_direction = k.numbers("load_direction", 3);
  cr.steps.resize(m);
  for (const auto& col : detail::curve_columns()) {
    const std::vector<double> v = k.numbers(col.key, m);
    for (std::size_t i = 0; i < m; ++i) {
      if (col.number == nullptr && !(v[i] >= 0.0 && v[i] == std::floor(v[i]) && v[i] < 2e9))
        throw CaseError(
            fmt::format("{}: value {} is not a count (a whole number from 0 to 2e9)", k.where(col.key), v[i]));
      auto& st = cr.steps[i];
      if (col.number != nullptr)
        st.*col.number = v[i];
      else if (col.count != nullptr)
        st.*col.count = static_cast<std::size_t>(v[i]);
      else
        st.*col.small_count = static_cast<int>(v[i]);
    }
  }
  cr.paired_nodes = k.integer("paired_nodes", 1, 1'000'000'000);
  cr.dofs = k.integer("dofs", 1, 1'000'000'000'000);
  cr.bonded_n_per_m = k.number("bonded_n_per_m");
  cr.value_n_per_m = k.number("value_n_per_m");
  if (version >= 3) {
    const auto nl = static_cast<std::size_t>(c.levels);
    cr.level_k_n_per_m = k.numbers("level_k_n_per_m", nl);
    require_positive(k, "level_k_n_per_m", cr.level_k_n_per_m, "N/m");
    cr.level_dofs = positive_counts(k, "level_dofs", nl);
    cr.monotone = k.optional_bool("monotone").value_or(false);
    if (cr.monotone) cr.observed_order = k.number("observed_order");
    cr.extrapolated = k.optional_bool("extrapolated").value_or(false);
    if (cr.extrapolated && !cr.monotone) {
      throw CaseError(
          fmt::format("{}: true, but monotone is not: Richardson needs monotone levels", k.where("extrapolated")));
    }
    if (!cr.extrapolated && cr.value_n_per_m != cr.level_k_n_per_m.back()) {
      throw CaseError(fmt::format("{}: value {} N/m is not extrapolated, so it must be the finest level's {} N/m",
                                  k.where("value_n_per_m"), cr.value_n_per_m, cr.level_k_n_per_m.back()));
    }
  } else {
    cr.level_k_n_per_m = {cr.value_n_per_m};
    cr.level_dofs = {cr.dofs};
  }
  if (!(cr.value_n_per_m > 0.0)) {
    throw CaseError(fmt::format("{}: value {} N/m must be > 0", k.where("value_n_per_m"), cr.value_n_per_m));
  }
  k.finish();
  return cr;
}

// Ksp and Krp are the measure of their direction's curve.
void check_contact_values(const JointStiffnessFile& f, const std::string& path) {
  for (const auto* v : {&f.ksp, &f.krp}) {
    if (v->value_source != contact_value_source(f.contact.stiffness)) {
      throw CaseError(fmt::format("{}: [{}] value_source \"{}\" does not match [contact] stiffness \"{}\"", path,
                                  v == &f.ksp ? "ksp" : "krp", name(v->value_source), mesh::name(f.contact.stiffness)));
    }
    for (const auto& cr : f.contact_curves) {
      if (cr.direction == v->direction && cr.value_n_per_m != v->value_n_per_m) {
        throw CaseError(fmt::format("{}: [{}] value_n_per_m = {} differs from [contact.{}] value_n_per_m = {}", path,
                                    v == &f.ksp ? "ksp" : "krp", v->value_n_per_m, mesh::key(cr.direction),
                                    cr.value_n_per_m));
      }
    }
  }
}

// [contact] and its curves (a contact interface only).
void read_contact(TableReader& r, JointStiffnessFile& f) {
  auto t = required(r, "contact");
  auto& c = f.contact;
  c.clearance_m = t.number("clearance_m");
  t.require_range("clearance_m", c.clearance_m, 0.0, 1e-3, "m");
  c.preload_n = t.number("preload_n");
  c.load_n = t.number("load_n");
  if (!(c.preload_n > 0.0 && c.load_n > c.preload_n)) {
    throw CaseError(
        fmt::format("{}: value {} N must exceed preload_n = {} N > 0", t.where("load_n"), c.load_n, c.preload_n));
  }
  c.load_steps = static_cast<int>(t.integer("load_steps", 1, 50));
  c.stiffness = *mesh::find_contact_measure(t.string("stiffness", mesh::contact_measure_names()));
  c.penalty_factor = t.number("penalty_factor");
  if (!(c.penalty_factor > 0.0))
    throw CaseError(fmt::format("{}: value {} must be > 0", t.where("penalty_factor"), c.penalty_factor));
  c.level = static_cast<int>(t.integer("level", 0, 5));
  c.levels = f.version >= 3 ? static_cast<int>(t.integer("levels", 1, 4)) : 1;
  if (c.levels - 1 > c.level) {  // [contact] level is the finest: the first is level - levels + 1 >= 0
    throw CaseError(fmt::format("{}: value {} with the finest level = {} starts below level 0 (at {})",
                                t.where("levels"), c.levels, c.level, c.level - c.levels + 1));
  }
  c.element_size_m = t.number("element_size_m");
  c.interface_element_size_m = t.number("interface_element_size_m");
  for (const auto& [key, value] : {std::pair{"element_size_m", c.element_size_m},
                                   std::pair{"interface_element_size_m", c.interface_element_size_m}}) {
    if (!(value > 0.0)) throw CaseError(fmt::format("{}: value {} m must be > 0", t.where(key), value));
  }
  for (const auto direction : joint_contact_direction_keys(f.version)) {
    auto k = t.table(mesh::key(direction));
    if (!k) throw CaseError(fmt::format("{}: missing required table [contact.{}]", r.file(), mesh::key(direction)));
    f.contact_curves.push_back(read_contact_curve(*k, direction, c, f.version));
  }
  t.finish();
  check_contact_values(f, r.file());
}

// [contact_tangents.<joint>_<link load>] (version 5 on, a contact interface only): each one
// either a tangent (its models' contact counts, asymmetries and the 6 x 6) or the reason for
// none; the preload is [contact] preload_n's, the level within the contact levels.
void read_contact_tangents(TableReader& r, JointStiffnessFile& f) {
  auto tt = required(r, "contact_tangents");
  for (const auto& [joint, link] : joint_contact_tangent_order()) {
    const std::string key = contact_tangent_key(joint, link);
    auto t = tt.table(key);
    if (!t) throw CaseError(fmt::format("{}: missing required table [contact_tangents.{}]", r.file(), key));
    JointContactTangentRecord c;
    c.joint = joint;
    c.link = link;
    c.preload_n = t->number("preload_n");
    if (c.preload_n != f.contact.preload_n) {
      throw CaseError(fmt::format("{}: value {} N differs from [contact] preload_n = {} N", t->where("preload_n"),
                                  c.preload_n, f.contact.preload_n));
    }
    (void)t->string("link_load", {mesh::name(link)});
    const int first = f.contact.level - f.contact.levels + 1;  // [joints.contact] level: the leg's
    c.level = static_cast<int>(t->integer("level", first, first));
    c.frame = t->string("frame");
    c.freedoms = t->string("freedoms", {joint_freedom_names(joint)});
    c.models = t->string("models");
    if (const auto why = t->optional_string("no_tangent")) {
      c.no_tangent = *why;
      if (c.no_tangent.empty())
        throw CaseError(fmt::format("{}: an empty reason; give the reason or the tangent", t->where("no_tangent")));
    } else {
      const std::size_t parts = 1;  // one contact model per joint
      for (double v : t->numbers("active_nodes", parts)) {
        if (!(v >= 1.0 && v == std::floor(v)))
          throw CaseError(fmt::format("{}: value {} is not a positive integer", t->where("active_nodes"), v));
        c.active_nodes.push_back(static_cast<std::int64_t>(v));
      }
      c.paired_nodes = positive_counts(*t, "paired_nodes", parts);
      for (std::size_t i = 0; i < parts; ++i) {
        if (c.active_nodes[i] > c.paired_nodes[i])
          throw CaseError(fmt::format("{}: {} nodes in contact of {} paired", t->where("active_nodes"),
                                      c.active_nodes[i], c.paired_nodes[i]));
      }
      c.asymmetry = t->numbers("asymmetry", parts);
      for (double a : c.asymmetry) {
        if (!(a >= 0.0 && a < 1e-6))
          throw CaseError(fmt::format("{}: value {} is not in [0, 1e-6): a compliance that breaks reciprocity",
                                      t->where("asymmetry"), a));
      }
      c.stiffness = t->numbers("stiffness", 36);
      check_joint_matrix(*t, c.stiffness);
    }
    t->finish();
    f.contact_tangents.push_back(std::move(c));
  }
  tt.finish();
}

}  // namespace

JointStiffnessFile read_joint_stiffness_file(const std::string& path) {
  const toml::table root = parse_document(path);
  TableReader r(root, path, "");
  JointStiffnessFile f;
  f.version = read_version(r);
  read_values(r, f);
  read_convergence(r, f);
  if (f.version >= 4) read_matrices(r, f);
  if (f.interface_model == "contact") read_contact(r, f);
  if (f.interface_model == "contact" && f.version >= 5) read_contact_tangents(r, f);
  r.finish();
  return f;
}

}  // namespace pkm::casefile
