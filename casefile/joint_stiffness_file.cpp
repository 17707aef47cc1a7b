#include "casefile/joint_stiffness_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "casefile/case_error.hpp"
#include "casefile/detail/joint_curve_columns.hpp"
#include "core/atomic_file.hpp"
#include "core/hash.hpp"
#include "core/name_table.hpp"

namespace pkm::casefile {

const std::vector<mesh::JointDirection>& joint_direction_keys() {
  return mesh::all_joint_directions();
}

std::vector<mesh::JointDirection> joint_contact_direction_keys(int version) {
  std::vector<mesh::JointDirection> keys = joint_direction_keys();
  if (version == 2) std::erase(keys, mesh::JointDirection::revolute_axial);  // the thrust face came with version 3
  return keys;
}

namespace {
constexpr core::NameTable<ValueSource, 4> kValueSources{{{ValueSource::richardson, "richardson"},
                                                         {ValueSource::finest, "finest"},
                                                         {ValueSource::contact_secant, "contact_secant"},
                                                         {ValueSource::contact_tangent, "contact_tangent"}}};
}  // namespace

const char* name(ValueSource s) noexcept {
  return core::name_in(kValueSources, s);
}

std::optional<ValueSource> find_value_source(std::string_view name) noexcept {
  return core::find_in(kValueSources, name);
}

ValueSource contact_value_source(mesh::ContactMeasure m) noexcept {
  return m == mesh::ContactMeasure::tangent ? ValueSource::contact_tangent : ValueSource::contact_secant;
}

const char* joint_freedom_names(mesh::JointType joint) noexcept {
  return joint == mesh::JointType::spherical ? "rx ry rz" : "ry";
}

const std::vector<std::pair<mesh::JointType, mesh::LinkLoad>>& joint_contact_tangent_order() {
  using J = mesh::JointType;
  using L = mesh::LinkLoad;
  static const std::vector<std::pair<J, L>> order{{J::spherical, L::compression},
                                                  {J::spherical, L::tension},
                                                  {J::revolute, L::compression},
                                                  {J::revolute, L::tension}};
  return order;
}

std::string contact_tangent_key(mesh::JointType joint, mesh::LinkLoad link) {
  return fmt::format("{}_{}", mesh::name(joint), mesh::name(link));
}

core::Matrix6 joint_matrix(const std::vector<double>& row_major) {
  core::Matrix6 k;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) k(i, j) = row_major.at(static_cast<std::size_t>(6 * i + j));
  return k;
}

std::vector<double> joint_matrix_entries(const core::Matrix6& k) {
  std::vector<double> out;
  out.reserve(36);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out.push_back(k(i, j));
  return out;
}

std::string fnv1a64_hex(std::string_view bytes) {
  return core::hex64(core::fnv1a64(bytes));
}

namespace {

// A TOML basic string with the characters TOML requires escaped.
std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <class T>
std::string array(const std::vector<T>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + fmt::format("{:.17g}", static_cast<double>(v[i]));
  return out + "]";
}
std::string int_array(const std::vector<std::int64_t>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

using detail::curve_columns;
using detail::CurveColumn;
using fem::LoadDeflectionPoint;

std::string column_array(const std::vector<LoadDeflectionPoint>& steps, const CurveColumn& c) {
  if (c.number != nullptr) {
    std::vector<double> v;
    for (const auto& st : steps) v.push_back(st.*c.number);
    return array(v);
  }
  std::vector<std::int64_t> v;
  for (const auto& st : steps)
    v.push_back(c.count != nullptr ? static_cast<std::int64_t>(st.*c.count) : st.*c.small_count);
  return int_array(v);
}

void write_value(std::ostream& o, const char* table, const char* replaces, const JointStiffnessValue& v) {
  o << fmt::format("[{}]  # replaces [physical] {}\n", table, replaces);
  o << fmt::format("value_n_per_m = {:.17g}\n", v.value_n_per_m);
  o << fmt::format("joint = {}\n", quoted(mesh::name(mesh::joint_of(v.direction))));
  o << fmt::format("direction = {}\n", quoted(mesh::name(v.direction)));
  o << fmt::format(
      "value_source = {}  # richardson: extrapolated; finest: the finest level's k; contact_*: the contact measure\n",
      quoted(name(v.value_source)));
  o << fmt::format("meaning = {}\n\n", quoted(v.meaning));
}

}  // namespace

void write_joint_stiffness_file(const std::string& path, const JointStiffnessFile& f) {
  core::write_file_atomically(path, [&](std::ostream& o) {
    o << "# Joint stiffnesses extracted by `pkmfem joints` from solid FE models of the S and R joints\n"
         "# (docs/joints.md). A case reads them with [physical] joint_stiffness_file = \"<this file>\".\n";
    o << fmt::format("[file]\nformat = {}\nversion = {}\n\n", quoted(kJointStiffnessFormat), kJointStiffnessVersion);
    write_value(o, "ksp", "s_joint_stiffness_n_per_m", f.ksp);
    write_value(o, "krp", "r_joint_stiffness_n_per_m", f.krp);
    o << fmt::format("[model]\ninterface = {}\nloading = {}\nlevels = {}\nrefinement_ratio = {:.17g}\n\n",
                     quoted(f.interface_model), quoted(f.loading), f.levels, f.refinement_ratio);
    o << fmt::format("[provenance]\ncase_file = {}\ncase_fnv1a64 = {}\ncase_overrides = {}\npkmfem_version = {}\n",
                     quoted(f.case_file), quoted(f.case_fnv1a64), quoted(f.case_overrides), quoted(f.pkmfem_version));
    for (const auto& c : f.convergence) {
      o << fmt::format("\n[convergence.{}]\n", mesh::key(c.direction));
      o << "element_size_m = " << array(c.element_size_m) << '\n';
      o << "interface_element_size_m = " << array(c.interface_element_size_m) << '\n';
      o << "dofs = " << int_array(c.dofs) << '\n';
      o << "k_n_per_m = " << array(c.k_n_per_m) << '\n';
      o << fmt::format("monotone = {}\n", c.monotone ? "true" : "false");
      if (c.monotone) o << fmt::format("observed_order = {:.17g}\n", c.observed_order);
      o << fmt::format("extrapolated = {}  # Richardson used: monotone and observed_order > 0\n",
                       c.extrapolated ? "true" : "false");
      o << fmt::format("value_n_per_m = {:.17g}  # {}\n", c.extrapolated_n_per_m, name(c.value_source()));
    }
    for (const auto& m : f.matrices) {
      o << fmt::format(
          "\n[matrices.{}]  # the bonded joint's stiffness in its constrained directions, freedoms released\n"
          "level = {}\ndofs = {}\nframe = {}\nfreedoms = {}\nrelative_angle_deg = {:.17g}\n"
          "stiffness = {}  # 6 x 6 row-major, ux uy uz rx ry rz about the centre: N/m, N/rad, N m/rad\n",
          mesh::name(m.joint), m.level, m.dofs, quoted(m.frame), quoted(m.freedoms), m.relative_angle_deg,
          array(m.stiffness));
    }
    if (f.interface_model == "contact") {
      const auto& c = f.contact;
      o << fmt::format(
          "\n[contact]  # frictionless contact interface (docs/joints.md section 9)\nclearance_m = {:.17g}\n"
          "preload_n = {:.17g}\nload_n = {:.17g}  # the stated load: the measure is taken here\nload_steps = {}\n"
          "stiffness = {}  # the measure that became Ksp, Krp\npenalty_factor = {:.17g}\n"
          "level = {}  # the finest contact level: the curves below are its\nlevels = {}\n"
          "element_size_m = {:.17g}\ninterface_element_size_m = {:.17g}\n",
          c.clearance_m, c.preload_n, c.load_n, c.load_steps, quoted(mesh::name(c.stiffness)), c.penalty_factor,
          c.level, c.levels, c.element_size_m, c.interface_element_size_m);
      for (const auto& k : f.contact_curves) {
        o << fmt::format("\n[contact.{}]\n", mesh::key(k.direction));
        o << "load_direction = " << array(k.load_direction) << '\n';
        for (const auto& col : curve_columns()) o << col.key << " = " << column_array(k.steps, col) << '\n';
        o << fmt::format("paired_nodes = {}\ndofs = {}\n", k.paired_nodes, k.dofs);
        o << fmt::format("bonded_n_per_m = {:.17g}  # bonded, same boundary conditions\n", k.bonded_n_per_m);
        o << "level_k_n_per_m = " << array(k.level_k_n_per_m) << "  # the measure at load_n per contact level\n";
        o << "level_dofs = " << int_array(k.level_dofs) << '\n';
        o << fmt::format("monotone = {}\n", k.monotone ? "true" : "false");
        if (k.monotone) o << fmt::format("observed_order = {:.17g}\n", k.observed_order);
        o << fmt::format("extrapolated = {}\n", k.extrapolated ? "true" : "false");
        o << fmt::format("value_n_per_m = {:.17g}  # {} at load_n, {}\n", k.value_n_per_m, mesh::name(c.stiffness),
                         k.extrapolated ? "Richardson over the contact levels" : "the finest contact level");
      }
      for (const auto& t : f.contact_tangents) {
        o << fmt::format(
            "\n[contact_tangents.{}]  # the contact tangent stiffness at the preload, freedoms released\n"
            "link_load = {}\npreload_n = {:.17g}\nlevel = {}  # the contact mesh level\nframe = {}\nfreedoms = {}\n"
            "models = {}\n",
            contact_tangent_key(t.joint, t.link), quoted(mesh::name(t.link)), t.preload_n, t.level, quoted(t.frame),
            quoted(t.freedoms), quoted(t.models));
        if (!t.has_tangent()) {
          o << "no_tangent = " << quoted(t.no_tangent) << '\n';
          continue;
        }
        o << "active_nodes = " << int_array(t.active_nodes) << "  # of the contact model, at the preload\n";
        o << "paired_nodes = " << int_array(t.paired_nodes) << '\n';
        o << "asymmetry = " << array(t.asymmetry) << "  # of each frozen-set compliance, of its diagonal\n";
        o << "stiffness = " << array(t.stiffness)
          << "  # 6 x 6 row-major, ux uy uz rx ry rz about the centre: N/m, N/rad, N m/rad\n";
      }
    }
  });
}

}  // namespace pkm::casefile
