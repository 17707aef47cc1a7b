// The joints report (apps/joints_report.hpp): its document and its JSON.
#include "apps/joints_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "apps/joint_value_json.hpp"
#include "fem/model.hpp"
#include "postproc/matrix_json.hpp"

namespace pkm::apps {

namespace {

using postproc::Bullets;
using postproc::code;
using postproc::DocTable;
using postproc::Document;
using postproc::Inline;
using postproc::plain;

// A relative change in percent; "—" for NaN (an entry zero by symmetry).
std::string percent_cell(double v) {
  return std::isnan(v) ? std::string("—") : fmt::format("{:+.3f} %", 100.0 * v);
}

// The convergence table: one row per joint, direction and level.
DocTable convergence_table(const JointsReport& s) {
  DocTable t{{{"joint", "", false},
              {"direction", "", false},
              {"level", "", true},
              {"h", "mm", true},
              {"h_interface", "mm", true},
              {"DOFs", "", true},
              {"k", "N/m", true},
              {"mesh", "s", true},
              {"solve", "s", true}},
             {},
             {}};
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
DocTable estimates_table(const JointsReport& s) {
  DocTable t{{{"joint", "", false},
              {"direction", "", false},
              {"observed order", "", true},
              {"extrapolated k", "N/m", true},
              {"finest k", "N/m", true},
              {"value used", "N/m", true},
              {"source", "", false}},
             {},
             {}};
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

void add_convergence(Document& d, const JointsReport& s) {
  d.heading(2, "Convergence");
  d.table(convergence_table(s));
  d.table(estimates_table(s));
  std::vector<Inline> finest;
  for (const auto* j : {&s.x->spherical, &s.x->revolute}) {
    const auto& lv = j->levels.back();
    finest.push_back({plain(fmt::format("finest {} level: {} DOFs, mesh {:.1f} s, analysis + condensation {:.1f} s",
                                        mesh::name(j->joint), lv.dofs, lv.mesh_seconds, lv.solve_seconds))});
  }
  d.bullets(std::move(finest));
}

DocTable curve_table(const joints::JointContactResult& j) {
  DocTable t{{{"direction", "", false},
              {"load", "N", true},
              {"deflection", "m", true},
              {"secant", "N/m", true},
              {"tangent", "N/m", true},
              {"active / paired", "", true},
              {"penetration", "m", true},
              {"iterations", "", true}},
             {},
             {}};
  for (const auto& c : j.curves) {
    for (const auto& st : c.steps) {
      t.rows.push_back({c.direction_name, fmt::format("{:.6g}", st.load_n), fmt::format("{:.6e}", st.deflection_m),
                        fmt::format("{:.5e}", st.secant_n_per_m), fmt::format("{:.5e}", st.tangent_n_per_m),
                        fmt::format("{}/{}", st.active_nodes, st.paired_nodes),
                        fmt::format("{:.2e}", st.max_penetration_m), std::to_string(st.iterations)});
    }
  }
  return t;
}

// Per direction: the measure against the bonded bound; with two or more contact levels, the
// measure over them.
std::vector<Inline> contact_checks(const joints::JointContactResult& j, const casefile::JointsContactSpec& cs) {
  std::vector<Inline> out;
  for (std::size_t d = 0; d < j.curves.size(); ++d) {
    const auto& c = j.curves[d];
    const double k = j.convergence.at(d).value_n_per_m();
    // The bonded model bounds the contact model only where contact relaxes the same interface
    // (not for the R thrust face: another load path).
    const std::string check =
        !c.bonded_is_bound ? "bonded is not a bound here (another load path: eye tied to the pin, not on the lug face)"
        : c.bonded_n_per_m >= k
            ? "bonded >= contact: yes"
            : "bonded >= contact: NO (the contact model is stiffer than its bound: a bug or a penalty far too high)";
    out.push_back({plain(fmt::format(
        "{} {}: {} {:.5e} N/m at {:.6g} N{}; bonded with the same BCs {:.5e} N/m; contact/bonded {:.4f}; {}; {:.1f} s",
        mesh::name(j.joint), c.direction_name, mesh::name(cs.stiffness), k, cs.load_n,
        j.convergence.at(d).extrapolated ? " (Richardson over the contact levels)" : "", c.bonded_n_per_m,
        k / c.bonded_n_per_m, check, c.seconds))});
  }
  if (cs.levels < 2) return out;
  for (const auto& cv : j.convergence) {
    std::string levels;
    for (std::size_t l = 0; l < cv.k_n_per_m.size(); ++l)
      levels += fmt::format("{}{:.5e} ({} DOFs)", l ? ", " : "", cv.k_n_per_m[l], cv.dofs[l]);
    const std::string order = cv.monotone                ? fmt::format("observed order {:.2f}", cv.observed_order)
                              : cv.k_n_per_m.size() >= 3 ? std::string("not monotone")
                                                         : std::string("two levels: no order");
    out.push_back(
        {plain(fmt::format("{} {} {} at levels {}..{}: {}; {}; value used {:.5e} N/m ({})", mesh::name(j.joint),
                           mesh::name(cv.direction), mesh::name(cs.stiffness), cs.level, cs.level + cs.levels - 1,
                           levels, order, cv.value_n_per_m(), cv.extrapolated ? "Richardson" : "the finest level"))});
  }
  return out;
}

// The contact curves (interface = "contact"): one section per joint, one row per load step.
void add_contact(Document& d, const JointsReport& s) {
  const auto& cs = s.c->joints.contact;
  d.heading(2, "Contact (load-deflection curves)");
  d.paragraph({plain(fmt::format(
      "Contact interface: clearance {:.6g} um, preload {:.6g} N, stated load {:.6g} N, {} step(s), measure {} "
      "(becomes Ksp/Krp), penalty factor {:.6g}, contact mesh level{} {}{}.",
      cs.clearance_m * 1e6, cs.preload_n, cs.load_n, cs.load_steps, mesh::name(cs.stiffness), cs.penalty_factor,
      cs.levels > 1 ? "s" : "", cs.level, cs.levels > 1 ? fmt::format("..{}", cs.level + cs.levels - 1) : ""))});
  for (const auto* j : {&s.x->spherical_contact, &s.x->revolute_contact}) {
    d.heading(3, fmt::format("{} joint", mesh::name(j->joint)));
    d.paragraph(
        {plain(fmt::format("{} DOFs (h = {:.4g} / {:.4g} mm), mesh {:.1f} s, contact curves and bonded "
                           "comparison {:.1f} s; {}.",
                           j->dofs, j->element_size_m * 1e3, j->interface_element_size_m * 1e3, j->mesh_seconds,
                           j->seconds, j->free_modes))});
    d.table(curve_table(*j));
    d.bullets(contact_checks(*j, cs));
  }
}

// The constrained DOFs of a joint's matrices: S ux uy uz; R ux uy uz rx rz.
std::vector<int> constrained_dofs(mesh::JointType joint) {
  return joint == mesh::JointType::spherical ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 1, 2, 3, 5};
}

// The contact tangents (interface = "contact"): per joint, the diagonal of each load state's
// tangent beside the bonded matrix's, and why a state has none.
void add_contact_tangents(Document& d, const JointsReport& s) {
  const auto& cs = s.c->joints.contact;
  d.heading(2, "Contact tangents (the leg's contact_tangent_solids joints)");
  d.paragraph({plain(fmt::format(
      "The joints' frictionless contact tangent stiffness at the preload {:.6g} N along the link, with the link in "
      "compression and in tension, on the contact mesh of level {} (the leg's), in the joint frame of the bonded "
      "matrices; written to the joint stiffness file as [contact_tangents.<joint>_<link load>]. Diagonal entries "
      "in N/m (translations) and N m/rad (tilts); the bonded row is the file's [matrices.<joint>] (finest bonded "
      "level {}). The S tangent holds the ball's rotations (a frictionless ball has no moment-free radial "
      "stiffness), so its ux, uy can exceed the bonded matrix's, whose rotations are released.",
      cs.preload_n, cs.level, s.file->levels - 1))});
  for (const auto* j : {&s.x->spherical_contact, &s.x->revolute_contact}) {
    d.heading(3, fmt::format("{} joint", mesh::name(j->joint)));
    const std::vector<int> dofs = constrained_dofs(j->joint);
    DocTable t{{{"state", "", false}}, {}, {}};
    for (int k : dofs) t.columns.push_back({fem::dof_name(k), "", true});
    t.columns.push_back({"in contact / paired", "", false});
    t.columns.push_back({"s", "", true});
    // Rows of fixed width: the state, the diagonal entries, the contact counts, the seconds.
    const std::size_t width = dofs.size() + 3;
    for (const auto& m : s.file->matrices) {
      if (m.joint != j->joint) continue;
      std::vector<std::string> row(width);
      row[0] = "bonded";
      for (std::size_t k = 0; k < dofs.size(); ++k)
        row[k + 1] = fmt::format("{:.4e}", m.stiffness[static_cast<std::size_t>(7 * dofs[k])]);
      t.rows.push_back(std::move(row));
    }
    std::vector<Inline> notes;
    for (const auto& r : j->tangents) {
      std::vector<std::string> row(width, "—");
      row[0] = fmt::format("link in {}", mesh::name(r.link));
      if (!r.ok) {
        row[width - 2] = "none";
        notes.push_back({plain(fmt::format("link in {}: no tangent: {}", mesh::name(r.link), r.error))});
      } else {
        for (std::size_t k = 0; k < dofs.size(); ++k)
          row[k + 1] = fmt::format("{:.4e}", r.tangent.stiffness(dofs[k], dofs[k]));
        std::string counts;
        for (const auto& part : r.tangent.parts)
          counts += fmt::format("{}{} / {}", counts.empty() ? "" : "; ", part.active_nodes, part.paired_nodes);
        row[width - 2] = counts;
        notes.push_back({plain(fmt::format("link in {}: {}", mesh::name(r.link), r.tangent.preload))});
      }
      row[width - 1] = fmt::format("{:.1f}", r.seconds);
      t.rows.push_back(std::move(row));
    }
    d.table(std::move(t));
    d.bullets(std::move(notes));
  }
}

void add_paper(Document& d, const JointsReport& s) {
  const auto& f = *s.file;
  d.heading(2, "Against the paper (Table 2)");
  auto line = [](const char* symbol, const casefile::JointStiffnessValue& v, const char* paper, double paper_value) {
    return Inline{
        plain(fmt::format("{} = {:.4e} N/m ({} joint, {} direction, {}); paper {} N/m; ratio "
                          "extracted/paper {:.3f}",
                          symbol, v.value_n_per_m, mesh::name(mesh::joint_of(v.direction)), mesh::name(v.direction),
                          casefile::name(v.value_source), paper, v.value_n_per_m / paper_value))};
  };
  d.bullets({line("Ksp", f.ksp, "2.5e8", joints::kPaperKsp), line("Krp", f.krp, "0.8e8", joints::kPaperKrp)});
  d.paragraph({plain("Ksp: " + f.ksp.meaning)});
  d.paragraph({plain("Krp: " + f.krp.meaning)});
}

// A 6 x 6 matrix, its rows and columns numbered 1..6.
DocTable matrix_table(const Eigen::Matrix<double, 6, 6>& m, bool relative) {
  DocTable t{{{"", "", false}}, {}, {}};
  for (int j = 0; j < 6; ++j) t.columns.push_back({std::to_string(j + 1), "", true});
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> row{std::to_string(i + 1)};
    for (int j = 0; j < 6; ++j) row.push_back(relative ? percent_cell(m(i, j)) : fmt::format("{:.4e}", m(i, j)));
    t.rows.push_back(std::move(row));
  }
  return t;
}

void add_k10(Document& d, const JointsReport& s) {
  const auto& k = *s.k10;
  d.heading(2, "K10 (configuration I home, paper model)");
  d.paragraph({plain("K10 with the paper's Ksp, Krp (N/m, homogenised: divide, reference point origin):")});
  d.table(matrix_table(k.paper, false));
  d.paragraph({plain("K10 with the extracted Ksp, Krp:")});
  d.table(matrix_table(k.extracted, false));
  d.paragraph({plain("Relative change extracted/paper - 1 (— : an entry zero by symmetry):")});
  d.table(matrix_table(k.relative_change, true));
  d.paragraph({plain("Eigenvalues (symmetric part, ascending):")});
  DocTable e{{{"#", "", false}, {"paper", "", true}, {"extracted", "", true}, {"change", "", true}}, {}, {}};
  for (std::size_t i = 0; i < 6; ++i) {
    const double p = k.eigenvalues_paper[i], x = k.eigenvalues_extracted[i];
    e.rows.push_back(
        {std::to_string(i + 1), fmt::format("{:.5e}", p), fmt::format("{:.5e}", x), percent_cell(x / p - 1.0)});
  }
  d.table(std::move(e));
}

}  // namespace

Document joints_document(const JointsReport& s) {
  const auto& f = *s.file;
  Document d;
  d.title = "Joint stiffness extraction: " + s.c->name;
  d.heading(1, d.title);
  d.paragraph({plain("Case "), code(f.case_file),
               plain(fmt::format(" (FNV-1a-64 {}), pkmfem {}. Interface model: {}; {}. {} level(s), element sizes "
                                 "divided by {:.6g} per level.",
                                 f.case_fnv1a64, f.pkmfem_version, f.interface_model, f.loading, f.levels,
                                 f.refinement_ratio))});
  add_convergence(d, s);
  if (s.c->joints.contact.contact()) {
    add_contact(d, s);
    add_contact_tangents(d, s);
  }
  add_paper(d, s);
  add_k10(d, s);
  d.heading(2, "Files");
  d.paragraph({plain(fmt::format("Total {:.1f} s; written:", s.total_seconds))});
  std::vector<Inline> files;
  for (const auto& file : s.files) files.push_back({code(file)});
  d.bullets(std::move(files));
  return d;
}

namespace {

nlohmann::json contact_json(const JointsReport& s) {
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
    json tangents = json::array();
    for (const auto& r : j->tangents) {
      json parts = json::array();
      for (const auto& part : r.tangent.parts) {
        parts.push_back({{"dofs", part.dofs},
                         {"active_nodes", part.active_nodes},
                         {"paired_nodes", part.paired_nodes},
                         {"increment_fraction", part.increment_fraction},
                         {"asymmetry", part.asymmetry},
                         {"seconds", part.seconds}});
      }
      tangents.push_back({{"link_load", mesh::name(r.link)},
                          {"preload_n", cs.preload_n},
                          {"level", j->tangent_level},
                          {"ok", r.ok},
                          {"error", r.ok ? json(nullptr) : json(r.error)},
                          {"models", r.ok ? json(r.tangent.preload) : json(nullptr)},
                          {"stiffness", r.ok ? postproc::matrix_json(r.tangent.stiffness) : json(nullptr)},
                          {"parts", parts},
                          {"seconds", r.seconds}});
    }
    joints.push_back({{"joint", mesh::name(j->joint)},
                      {"contact_tangents", tangents},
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

}  // namespace

nlohmann::json joints_json(const JointsReport& s) {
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

}  // namespace pkm::apps
