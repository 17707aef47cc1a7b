// `pkmfem joints CASE [--levels N] [--out FILE] [--vtk DIR] [--json]`: the bonded stiffness
// of the case's S and R joint solids ([joints], docs/joints.md) over mesh refinement levels,
// the observed order and Richardson value per direction, the joint stiffness file (Ksp, Krp)
// that [physical] joint_stiffness_file reads, a markdown report beside it with the paper
// comparison and the change of K10, and VTK of the finest meshes' unit-load fields.
#include <fmt/core.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/joint_value_json.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "core/atomic_file.hpp"
#include "core/stopwatch.hpp"
#include "joints/joint_extraction.hpp"
#include "joints/joint_k10_change.hpp"
#include "mesh/joint_drawing.hpp"
#include "postproc/joint_vtk.hpp"
#include "postproc/leg_vtk.hpp"
#include "postproc/matrix_json.hpp"
#include "postproc/text_table.hpp"

namespace pkm::apps {

namespace {

struct JointsCliOptions {
  CaseOptions cases;
  std::string out = "joint_stiffness.toml";
  std::string vtk;
  int levels = 0;  // 0: the case's [joints] levels
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw casefile::CaseError(fmt::format("{}: cannot open the case file", path));
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// A relative change in percent; "—" for NaN (an entry zero by symmetry).
std::string cell(double v) {
  return std::isnan(v) ? std::string("—") : fmt::format("{:+.3f} %", 100.0 * v);
}

// Everything the text, markdown and JSON outputs show.
struct Summary {
  const casefile::CaseFile* c = nullptr;
  const joints::JointExtraction* x = nullptr;
  const casefile::JointStiffnessFile* file = nullptr;
  const joints::K10Change* k10 = nullptr;
  double total_seconds = 0.0;
  std::vector<std::string> files;
};

std::string rendered(const postproc::TextTable& t, bool md) {
  return md ? postproc::render_markdown(t) : postproc::render_text(t);
}

// The convergence table: one row per joint, direction and level.
postproc::TextTable convergence_table(const Summary& s) {
  postproc::TextTable t;
  t.columns = {{"joint", "joint", 10, false},
               {"direction", "direction", 21, false},
               {"level", "level", 5},
               {"h [mm]", "h_mm", 7},
               {"h_interface [mm]", "h_if_mm", 9},
               {"DOFs", "DOFs", 9},
               {"k [N/m]", "k [N/m]", 12},
               {"mesh [s]", "mesh s", 7},
               {"solve [s]", "solve s", 8}};
  for (const auto* j : {&s.x->spherical, &s.x->revolute}) {
    for (std::size_t d = 0; d < j->direction_ids.size(); ++d) {
      for (std::size_t l = 0; l < j->levels.size(); ++l) {
        const auto& lv = j->levels[l];
        t.rows.push_back({mesh::name(j->joint), mesh::name(j->direction_ids[d]), std::to_string(l),
                          fmt::format("{:.4g}", lv.element_size_m * 1e3),
                          fmt::format("{:.4g}", lv.interface_element_size_m * 1e3), std::to_string(lv.dofs),
                          fmt::format("{:.5e}", lv.k_n_per_m[d]), fmt::format("{:.1f}", lv.mesh_seconds),
                          fmt::format("{:.1f}", lv.solve_seconds)});
      }
    }
  }
  return t;
}

// Per joint and direction: the observed order, the Richardson value and the value used.
postproc::TextTable estimates_table(const Summary& s) {
  postproc::TextTable t;
  t.columns = {{"joint", "joint", 10, false},    {"direction", "direction", 21, false},
               {"observed order", "order", 8},   {"extrapolated k [N/m]", "extrapolated", 14},
               {"finest k [N/m]", "finest", 12}, {"value used [N/m]", "value", 12},
               {"source", "source", 0}};
  for (const auto& d : s.file->convergence) {
    const std::string order = d.monotone ? fmt::format("{:.2f}", d.observed_order) : std::string("n/a");
    const std::string extra = d.extrapolated ? fmt::format("{:.5e}", d.extrapolated_n_per_m)
                              : d.monotone   ? std::string("p <= 0: unused")
                                             : std::string("n/a");
    t.rows.push_back({mesh::name(mesh::joint_of(d.direction)), mesh::name(d.direction), order, extra,
                      fmt::format("{:.5e}", d.k_n_per_m.back()), fmt::format("{:.5e}", d.value_n_per_m()),
                      casefile::name(d.value_source())});
  }
  return t;
}

std::string paper_lines(const Summary& s, bool md) {
  const auto& f = *s.file;
  const std::string b = md ? "- " : "";
  return fmt::format(
      "{}Ksp = {:.4e} N/m ({} joint, {} direction, {}); paper 2.5e8 N/m; ratio extracted/paper {:.3f}\n"
      "{}Krp = {:.4e} N/m ({} joint, {} direction, {}); paper 0.8e8 N/m; ratio extracted/paper {:.3f}\n",
      b, f.ksp.value_n_per_m, mesh::name(mesh::joint_of(f.ksp.direction)), mesh::name(f.ksp.direction),
      casefile::name(f.ksp.value_source), f.ksp.value_n_per_m / joints::kPaperKsp, b, f.krp.value_n_per_m,
      mesh::name(mesh::joint_of(f.krp.direction)), mesh::name(f.krp.direction), casefile::name(f.krp.value_source),
      f.krp.value_n_per_m / joints::kPaperKrp);
}

// A 6 x 6 matrix: rows labelled 1..6 in Markdown, bare in the text.
postproc::TextTable matrix_table(const Eigen::Matrix<double, 6, 6>& m, bool relative) {
  postproc::TextTable t;
  t.columns.push_back({"", "", 0, true, false});
  for (int j = 0; j < 6; ++j) t.columns.push_back({std::to_string(j + 1), "", 12});
  t.text_indent = "   ";
  t.text_header = false;
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> row{std::to_string(i + 1)};
    for (int j = 0; j < 6; ++j) row.push_back(relative ? cell(m(i, j)) : fmt::format("{:.4e}", m(i, j)));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string k10_text(const Summary& s, bool md) {
  const auto& k = *s.k10;
  std::string t;
  auto matrix = [&](const char* title, const Eigen::Matrix<double, 6, 6>& m, bool relative) {
    t += (md ? fmt::format("\n{}\n\n", title) : fmt::format("{}\n", title)) + rendered(matrix_table(m, relative), md);
  };
  matrix("K10 with the paper's Ksp, Krp (N/m, homogenised: divide, reference point origin):", k.paper, false);
  matrix("K10 with the extracted Ksp, Krp:", k.extracted, false);
  matrix("relative change extracted/paper - 1 (— : an entry zero by symmetry):", k.relative_change, true);
  postproc::TextTable e;
  e.columns = {{"eigenvalue", "", 0}, {"paper", "", 12}, {"extracted", "", 12}, {"change", "", 9}};
  e.text_indent = "  ";
  e.text_header = false;
  for (std::size_t i = 0; i < 6; ++i) {
    const double p = k.eigenvalues_paper[i], x = k.eigenvalues_extracted[i];
    e.rows.push_back({std::to_string(i + 1), fmt::format("{:.5e}", p), fmt::format("{:.5e}", x), cell(x / p - 1.0)});
  }
  t += (md ? "\n" : "eigenvalues (symmetric part, ascending):\n") + rendered(e, md);
  return t;
}

std::string finest_line(const Summary& s) {
  std::string t;
  for (const auto* j : {&s.x->spherical, &s.x->revolute}) {
    const auto& lv = j->levels.back();
    t += fmt::format("finest {} level: {} DOFs, mesh {:.1f} s, analysis + condensation {:.1f} s\n",
                     mesh::name(j->joint), lv.dofs, lv.mesh_seconds, lv.solve_seconds);
  }
  return t;
}

// The contact curves (interface = "contact"): one block per joint, one row per load step.
std::string contact_text(const Summary& s, bool md) {
  if (!s.c->joints.contact.contact()) return {};
  const auto& cs = s.c->joints.contact;
  std::string t = fmt::format(
      "{}contact interface: clearance {:.6g} um, preload {:.6g} N, stated load {:.6g} N, {} step(s), measure {} "
      "(becomes Ksp/Krp), penalty factor {:.6g}, contact mesh level{} {}{}\n",
      md ? "\n" : "", cs.clearance_m * 1e6, cs.preload_n, cs.load_n, cs.load_steps, mesh::name(cs.stiffness),
      cs.penalty_factor, cs.levels > 1 ? "s" : "", cs.level,
      cs.levels > 1 ? fmt::format("..{}", cs.level + cs.levels - 1) : "");
  for (const auto* j : {&s.x->spherical_contact, &s.x->revolute_contact}) {
    t += fmt::format(
        "{}{} joint: {} DOFs (h = {:.4g} / {:.4g} mm), mesh {:.1f} s, contact curves and bonded "
        "comparison {:.1f} s; {}\n",
        md ? "\n" : "", mesh::name(j->joint), j->dofs, j->element_size_m * 1e3, j->interface_element_size_m * 1e3,
        j->mesh_seconds, j->seconds, j->free_modes);
    postproc::TextTable curve;
    curve.columns = {{"direction", "direction", 21, false},  {"load [N]", "load N", 10},
                     {"deflection [m]", "deflection m", 13}, {"secant [N/m]", "secant N/m", 12},
                     {"tangent [N/m]", "tangent N/m", 12},   {"active / paired", "active/paired", 13},
                     {"penetration [m]", "penetr. m", 11},   {"iterations", "iter", 5}};
    curve.text_indent = "  ";
    for (const auto& c : j->curves) {
      for (const auto& st : c.steps) {
        curve.rows.push_back({c.direction_name, fmt::format("{:.6g}", st.load_n),
                              fmt::format("{:.6e}", st.deflection_m), fmt::format("{:.5e}", st.secant_n_per_m),
                              fmt::format("{:.5e}", st.tangent_n_per_m),
                              fmt::format("{}/{}", st.active_nodes, st.paired_nodes),
                              fmt::format("{:.2e}", st.max_penetration_m), std::to_string(st.iterations)});
      }
    }
    t += (md ? "\n" : "") + rendered(curve, md);
    for (std::size_t d = 0; d < j->curves.size(); ++d) {
      const auto& c = j->curves[d];
      const double k = j->convergence.at(d).value_n_per_m();
      // The bonded model bounds the contact model only where contact relaxes the same
      // interface (not for the R thrust face: another load path).
      const std::string check =
          !c.bonded_is_bound
              ? "bonded is not a bound here (another load path: eye tied to the pin, not on the lug face)"
          : c.bonded_n_per_m >= k
              ? "bonded >= contact: yes"
              : "bonded >= contact: NO (the contact model is stiffer than its bound: a bug or a penalty far too high)";
      t += fmt::format(
          "{}{} {}: {} {:.5e} N/m at {:.6g} N{}; bonded with the same BCs {:.5e} N/m; contact/bonded "
          "{:.4f}; {}; {:.1f} s\n",
          md ? "- " : "  ", mesh::name(j->joint), c.direction_name, mesh::name(cs.stiffness), k, cs.load_n,
          j->convergence.at(d).extrapolated ? " (Richardson over the contact levels)" : "", c.bonded_n_per_m,
          k / c.bonded_n_per_m, check, c.seconds);
    }
    if (cs.levels >= 2) {  // the measure over the contact mesh levels
      for (const auto& cv : j->convergence) {
        std::string levels;
        for (std::size_t l = 0; l < cv.k_n_per_m.size(); ++l)
          levels += fmt::format("{}{:.5e} ({} DOFs)", l ? ", " : "", cv.k_n_per_m[l], cv.dofs[l]);
        const std::string order = cv.monotone                ? fmt::format("observed order {:.2f}", cv.observed_order)
                                  : cv.k_n_per_m.size() >= 3 ? std::string("not monotone")
                                                             : std::string("two levels: no order");
        t += fmt::format("{}{} {} {} at levels {}..{}: {}; {}; value used {:.5e} N/m ({})\n", md ? "- " : "  ",
                         mesh::name(j->joint), mesh::name(cv.direction), mesh::name(cs.stiffness), cs.level,
                         cs.level + cs.levels - 1, levels, order, cv.value_n_per_m(),
                         cv.extrapolated ? "Richardson" : "the finest level");
      }
    }
  }
  return t;
}

nlohmann::json contact_json(const Summary& s) {
  using nlohmann::json;
  if (!s.c->joints.contact.contact()) return nullptr;
  const auto& cs = s.c->joints.contact;
  json joints = json::array();
  for (const auto* j : {&s.x->spherical_contact, &s.x->revolute_contact}) {
    json curves = json::array();
    for (const auto& c : j->curves) {
      json steps = json::array();
      for (const auto& st : c.steps) {
        steps.push_back({{"load_n", st.load_n},
                         {"deflection_m", st.deflection_m},
                         {"secant_n_per_m", st.secant_n_per_m},
                         {"tangent_n_per_m", st.tangent_n_per_m},
                         {"active_nodes", st.active_nodes},
                         {"paired_nodes", st.paired_nodes},
                         {"normal_force_n", st.normal_force_n},
                         {"max_penetration_m", st.max_penetration_m},
                         {"iterations", st.iterations},
                         {"factorizations", st.factorizations},
                         {"update_rows", st.update_rows},
                         {"spring_force_n", st.spring_force_n}});
      }
      const auto& cv = j->convergence.at(curves.size());
      const double k = cv.value_n_per_m();
      curves.push_back({{"direction", c.direction_name},
                        {"load_direction", {c.direction.x(), c.direction.y(), c.direction.z()}},
                        {"steps", steps},
                        {"value_n_per_m", k},
                        {"bonded_n_per_m", c.bonded_n_per_m},
                        {"levels_value_n_per_m", cv.k_n_per_m},
                        {"levels_dofs", cv.dofs},
                        {"monotone", cv.monotone},
                        {"observed_order", cv.monotone ? json(cv.observed_order) : json(nullptr)},
                        {"extrapolated", cv.extrapolated},
                        {"bonded_is_bound", c.bonded_is_bound},
                        {"bonded_ge_contact", c.bonded_n_per_m >= k},
                        {"seconds", c.seconds}});
    }
    joints.push_back({{"joint", mesh::name(j->joint)},
                      {"level", j->level},
                      {"element_size_m", j->element_size_m},
                      {"interface_element_size_m", j->interface_element_size_m},
                      {"dofs", j->dofs},
                      {"mesh_seconds", j->mesh_seconds},
                      {"seconds", j->seconds},
                      {"free_modes", j->free_modes},
                      {"curves", curves}});
  }
  return {{"clearance_m", cs.clearance_m},
          {"preload_n", cs.preload_n},
          {"load_n", cs.load_n},
          {"load_steps", cs.load_steps},
          {"stiffness", mesh::name(cs.stiffness)},
          {"penalty_factor", cs.penalty_factor},
          {"level", cs.level},
          {"levels", cs.levels},
          {"joints", joints}};
}

std::string markdown(const Summary& s) {
  const auto& f = *s.file;
  std::string t = fmt::format("# Joint stiffness extraction: {}\n\n", s.c->name);
  t += fmt::format(
      "Case `{}` (FNV-1a-64 {}), pkmfem {}. Interface model: {}; {}. {} level(s), element sizes divided "
      "by {:.6g} per level.\n\n",
      f.case_file, f.case_fnv1a64, f.pkmfem_version, f.interface_model, f.loading, f.levels, f.refinement_ratio);
  t += "## Convergence\n\n" + postproc::render_markdown(convergence_table(s)) + "\n" +
       postproc::render_markdown(estimates_table(s)) + "\n" + finest_line(s);
  if (s.c->joints.contact.contact()) t += "\n## Contact (load-deflection curves)\n" + contact_text(s, true);
  t += "\n## Against the paper (Table 2)\n\n" + paper_lines(s, true);
  t += fmt::format("\nKsp: {}\n\nKrp: {}\n", f.ksp.meaning, f.krp.meaning);
  t += "\n## K10 (configuration I home, paper model)\n" + k10_text(s, true);
  return t;
}

nlohmann::json result_json(const Summary& s) {
  using nlohmann::json;
  json joints = json::array();
  for (const auto* j : {&s.x->spherical, &s.x->revolute}) {
    json levels = json::array();
    for (const auto& lv : j->levels) {
      levels.push_back({{"element_size_m", lv.element_size_m},
                        {"interface_element_size_m", lv.interface_element_size_m},
                        {"dofs", lv.dofs},
                        {"nodes", lv.nodes},
                        {"elements", lv.elements},
                        {"k_n_per_m", lv.k_n_per_m},
                        {"mesh_seconds", lv.mesh_seconds},
                        {"solve_seconds", lv.solve_seconds}});
    }
    json dirs = json::array();
    for (const auto& d : j->directions) {
      dirs.push_back({{"direction", mesh::name(d.direction)},
                      {"k_n_per_m", d.k_n_per_m},
                      {"monotone", d.monotone},
                      {"observed_order", d.monotone ? json(d.observed_order) : json(nullptr)},
                      {"extrapolated", d.extrapolated},
                      {"value_n_per_m", d.value_n_per_m()},
                      {"value_source", casefile::name(d.value_source())}});
    }
    joints.push_back({{"joint", mesh::name(j->joint)}, {"levels", levels}, {"directions", dirs}});
  }
  const auto& k = *s.k10;
  return {{"interface", s.file->interface_model},
          {"levels", s.x->levels},
          {"refinement_ratio", s.x->refinement_ratio},
          {"joints", joints},
          {"contact", contact_json(s)},
          {"ksp", joint_value_json(s.file->ksp, joints::kPaperKsp)},
          {"krp", joint_value_json(s.file->krp, joints::kPaperKrp)},
          {"k10",
           {{"convention", "configuration I home, paper model, default options (homogenised: divide, origin)"},
            {"paper", postproc::matrix_json(k.paper)},
            {"extracted", postproc::matrix_json(k.extracted)},
            {"relative_change", postproc::matrix_json(k.relative_change)},
            {"eigenvalues_paper", k.eigenvalues_paper},
            {"eigenvalues_extracted", k.eigenvalues_extracted}}},
          {"seconds", s.total_seconds},
          {"files", s.files}};
}

}  // namespace

void register_joints_command(CLI::App& app) {
  auto opts = std::make_shared<JointsCliOptions>();
  auto* sub = app.add_subcommand("joints", std::string(fe_command_description("joints")));
  add_case_options(*sub, opts->cases);
  sub->add_option(
      "--out", opts->out,
      "joint stiffness file to write (TOML; default joint_stiffness.toml); the report goes beside it (.md)");
  sub->add_option("--vtk", opts->vtk,
                  "write spherical_joint.vtu and revolute_joint.vtu (finest level) and the same joints as "
                  "superelements, spherical_joint_superelement.vtu and revolute_joint_superelement.vtu, here");
  sub->add_option("--levels", opts->levels, "refinement levels (default: the case's [joints] levels, 3)")
      ->check(CLI::Range(1, 6));
  sub->callback([opts]() {
    const auto t0 = std::chrono::steady_clock::now();
    const auto c = casefile::load_case(opts->cases.case_path, opts->cases.overrides);
    const int levels = opts->levels > 0 ? opts->levels : c.joints.levels;
    // The output folders first: a folder that cannot be made is refused before the extraction.
    const std::filesystem::path out_parent = std::filesystem::path(opts->out).parent_path();
    if (!out_parent.empty()) core::create_folders(out_parent.string());
    if (!opts->vtk.empty()) core::create_folders(opts->vtk);
    auto progress = [](const std::string& line) { std::cerr << "pkmfem joints: " << line << std::endl; };
    const auto x = joints::extract_joint_stiffness(c.joints, levels, !opts->vtk.empty(), progress);
    const auto file = joints::joint_stiffness_file(x, c.joints, c.path, casefile::fnv1a64_hex(read_bytes(c.path)),
                                                   PKMFEM_VERSION, opts->cases.overrides);
    const auto k10 = joints::k10_change(c, file.ksp.value_n_per_m, file.krp.value_n_per_m);

    namespace fs = std::filesystem;
    const fs::path out(opts->out);
    Summary s{&c, &x, &file, &k10, 0.0, {}};
    casefile::write_joint_stiffness_file(out.string(), file);
    s.files.push_back(out.string());
    const std::string report = fs::path(out).replace_extension(".md").string();
    s.files.push_back(report);
    if (!opts->vtk.empty()) {
      const fs::path dir(opts->vtk);
      const std::string conv =
          "displacement_m_<direction>: a 1 N force along the direction at the joint centre, "
          "bonded interface, mounting faces held; m, Pa";
      postproc::write_joint_vtu((dir / "spherical_joint.vtu").string(), x.spherical.finest_mesh, x.spherical.finest,
                                conv);
      postproc::write_joint_vtu((dir / "revolute_joint.vtu").string(), x.revolute.finest_mesh, x.revolute.finest, conv);
      s.files.push_back((dir / "spherical_joint.vtu").string());
      s.files.push_back((dir / "revolute_joint.vtu").string());
      // The same finest meshes as joint superelements, drawn from their two centre nodes.
      for (const auto& [j, type] :
           {std::pair{&x.spherical, mesh::JointType::spherical}, std::pair{&x.revolute, mesh::JointType::revolute}}) {
        progress(fmt::format("{}: the finest level condensed into its joint superelement, drawn under unit loads",
                             mesh::name(j->joint)));
        const auto body = std::make_shared<const fem::Superelement>(
            mesh::condense_joint_mesh(j->finest_mesh, fmt::format("{} joint, finest level", mesh::name(j->joint))));
        const mesh::DrawnJoint d = mesh::draw_joint_unit_loads(body, type);
        const std::string path = (dir / fmt::format("{}_joint_superelement.vtu", mesh::name(j->joint))).string();
        postproc::write_leg_vtu(
            path, d.drawn.leg, fem::DofMap(d.drawn.leg.model), d.drawn.displacements, d.case_names,
            "the joint superelement's solid recovered from its two centre nodes: mount node held, a unit load at the "
            "link node in the joint frame (1 N along x, y, z; R also 1 N m about x and z), no load on its other DOFs; "
            "points 0 and 1 the mount and link nodes; m, Pa");
        s.files.push_back(path);
      }
      for (const auto* j : {&x.spherical_contact, &x.revolute_contact}) {
        for (std::size_t k = 0; k < j->fields.size(); ++k) {
          const std::string name = j->curves[k].direction_name;
          const std::string path = (dir / fmt::format("{}_joint_contact_{}.vtu", mesh::name(j->joint), name)).string();
          postproc::write_joint_contact_vtu(
              path, j->fields[k], j->mesh.part_names, name,
              fmt::format("contact solution at the stated load {:g} N along ({:g}, {:g}, {:g}), clearance {:g} um; "
                          "points: mesh nodes then the master-side copies of the interface nodes; contact_pressure_Pa "
                          "and gap_m on the paired slave nodes, NaN elsewhere; m, Pa",
                          j->fields[k].load_n, j->fields[k].direction.x(), j->fields[k].direction.y(),
                          j->fields[k].direction.z(), c.joints.contact.clearance_m * 1e6));
          s.files.push_back(path);
        }
      }
    }
    s.total_seconds = core::seconds_since(t0);
    core::write_file_atomically(report, [&](std::ostream& o) { o << markdown(s); });
    if (opts->cases.json) {
      auto j = json_envelope("joints", opts->cases);
      j["result"] = result_json(s);
      std::cout << j.dump(2) << '\n';
      return;
    }
    std::cout << fmt::format("case {} ({}): joint stiffness, {} interface, {} level(s), ratio {:.6g}\n", c.name, c.path,
                             file.interface_model, levels, c.joints.refinement_ratio)
              << postproc::render_text(convergence_table(s)) << postproc::render_text(estimates_table(s))
              << finest_line(s) << contact_text(s, false) << paper_lines(s, false) << k10_text(s, false)
              << fmt::format("total {:.1f} s; wrote:", s.total_seconds);
    for (const auto& f : s.files) std::cout << ' ' << f;
    std::cout << '\n';
  });
}

}  // namespace pkm::apps
