#include "cases/joint_stiffness_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <fstream>
#include <sstream>

#include "cases/case_error.hpp"
#include "cases/table_reader.hpp"
#include "postproc/atomic_file.hpp"

namespace pkm::cases {

const std::vector<std::pair<std::string, std::string>>& joint_direction_keys() {
  static const std::vector<std::pair<std::string, std::string>> keys{{"spherical", "radial"},
                                                                     {"spherical", "axial"},
                                                                     {"revolute", "radial_along_link"},
                                                                     {"revolute", "radial_across_clevis"},
                                                                     {"revolute", "axial"}};
  return keys;
}

std::string fnv1a64_hex(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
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

void write_value(std::ostream& o, const char* table, const char* replaces, const JointStiffnessValue& v) {
  o << fmt::format("[{}]  # replaces [physical] {}\n", table, replaces);
  o << fmt::format("value_n_per_m = {:.17g}\n", v.value_n_per_m);
  o << fmt::format("joint = {}\n", quoted(v.joint));
  o << fmt::format("direction = {}\n", quoted(v.direction));
  o << fmt::format("value_source = {}  # richardson: extrapolated; finest: the finest level's k\n",
                   quoted(v.value_source));
  o << fmt::format("meaning = {}\n\n", quoted(v.meaning));
}

JointStiffnessValue read_value(TableReader r, const char* joint, const std::vector<std::string>& directions) {
  JointStiffnessValue v;
  v.value_n_per_m = r.number("value_n_per_m");
  if (!(v.value_n_per_m > 0.0)) {
    throw CaseError(fmt::format("{}: value {} N/m must be > 0", r.where("value_n_per_m"), v.value_n_per_m));
  }
  v.joint = r.string("joint", {joint});
  v.direction = r.string("direction", directions);
  v.value_source = r.string("value_source", {"richardson", "finest"});
  v.meaning = r.string("meaning");
  r.finish();
  return v;
}

}  // namespace

void write_joint_stiffness_file(const std::string& path, const JointStiffnessFile& f) {
  postproc::write_file_atomically(path, [&](std::ostream& o) {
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
      o << fmt::format("\n[convergence.{}_{}]\n", c.joint, c.direction);
      o << "element_size_m = " << array(c.element_size_m) << '\n';
      o << "interface_element_size_m = " << array(c.interface_element_size_m) << '\n';
      o << "dofs = " << int_array(c.dofs) << '\n';
      o << "k_n_per_m = " << array(c.k_n_per_m) << '\n';
      o << fmt::format("monotone = {}\n", c.monotone ? "true" : "false");
      if (c.monotone) o << fmt::format("observed_order = {:.17g}\n", c.observed_order);
      o << fmt::format("extrapolated = {}  # Richardson used: monotone and observed_order > 0\n",
                       c.extrapolated ? "true" : "false");
      o << fmt::format("value_n_per_m = {:.17g}  # {}\n", c.extrapolated_n_per_m, c.value_source());
    }
  });
}

JointStiffnessFile read_joint_stiffness_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(fmt::format("{}: cannot open the joint stiffness file", path));
  std::stringstream buf;
  buf << in.rdbuf();
  toml::table root;
  try {
    root = toml::parse(buf.str(), path);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", path, e.source().begin.line, e.source().begin.column,
                                e.description()));
  }
  TableReader r(root, path, "");
  JointStiffnessFile f;
  {
    auto t = r.table("file");
    if (!t) throw CaseError(fmt::format("{}: missing table [file]: not a {} file", path, kJointStiffnessFormat));
    const std::string format = t->string("format");
    if (format != kJointStiffnessFormat) {
      throw CaseError(
          fmt::format("{}: format \"{}\" is not \"{}\"", t->where("format"), format, kJointStiffnessFormat));
    }
    const auto version = t->integer("version", 0, 1'000'000);
    if (version != kJointStiffnessVersion) {
      throw CaseError(fmt::format("{}: version {} is not supported (this pkmfem reads version {})", t->where("version"),
                                  version, kJointStiffnessVersion));
    }
    t->finish();
  }
  auto required = [&](const char* name) {
    auto t = r.table(name);
    if (!t) throw CaseError(fmt::format("{}: missing required table [{}]", path, name));
    return *t;
  };
  f.ksp = read_value(required("ksp"), "spherical", {"radial", "axial"});
  f.krp = read_value(required("krp"), "revolute", {"radial_along_link", "radial_across_clevis", "axial"});
  {
    auto t = required("model");
    f.interface_model = t.string("interface", {"bonded"});
    f.loading = t.string("loading");
    f.levels = static_cast<int>(t.integer("levels", 1, 100));
    f.refinement_ratio = t.number("refinement_ratio");
    t.finish();
  }
  {
    auto t = required("provenance");
    f.case_file = t.string("case_file");
    f.case_fnv1a64 = t.string("case_fnv1a64");
    f.case_overrides = t.optional_string("case_overrides").value_or("");
    f.pkmfem_version = t.string("pkmfem_version");
    t.finish();
  }
  auto conv = required("convergence");
  const auto n = static_cast<std::size_t>(f.levels);
  for (const auto& [joint, direction] : joint_direction_keys()) {
    auto t = conv.table(joint + "_" + direction);
    if (!t) throw CaseError(fmt::format("{}: missing required table [convergence.{}_{}]", path, joint, direction));
    JointDirectionConvergence c;
    c.joint = joint;
    c.direction = direction;
    c.element_size_m = t->numbers("element_size_m", n);
    c.interface_element_size_m = t->numbers("interface_element_size_m", n);
    for (double d : t->numbers("dofs", n)) c.dofs.push_back(static_cast<std::int64_t>(d));
    c.k_n_per_m = t->numbers("k_n_per_m", n);
    c.monotone = t->optional_bool("monotone").value_or(false);
    if (c.monotone) c.observed_order = t->number("observed_order");
    c.extrapolated = t->optional_bool("extrapolated").value_or(false);
    c.extrapolated_n_per_m = t->number("value_n_per_m");
    t->finish();
    f.convergence.push_back(std::move(c));
  }
  conv.finish();
  r.finish();
  return f;
}

}  // namespace pkm::cases
