// The document of `pkmfem report` (postproc/report_builder.hpp): the store, the conventions,
// each pose set (postproc/report_set_document.cpp), the 6×6 at chosen poses, the failures, the
// mesh-convergence studies and the joint extraction.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "postproc/detail/report_sections.hpp"
#include "postproc/report_builder.hpp"

namespace pkm::postproc {

namespace fs = std::filesystem;
using nlohmann::json;

namespace detail {

void append_png_figures(Document& d, const std::vector<std::string>& figures,
                        const std::function<bool(const std::string&)>& wanted) {
  for (const auto& f : figures) {
    const fs::path p(f);
    if (p.extension() != ".png" || !wanted(p.filename().string())) continue;
    std::ifstream in(f, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    if (!in || bytes.str().empty()) {
      d.paragraph({plain("The figure "), code(f), plain(" could not be read.")});
      continue;
    }
    d.png_figure(bytes.str(), p.filename().string() + " (also .svg in figures/)", "figures/" + p.filename().string());
  }
}

}  // namespace detail

namespace {

using detail::add_row;
using detail::ValueRow;

// An HTML id from any text: lower-case letters, digits and '-', every other character '-'.
std::string anchor(const std::string& text) {
  std::string id;
  for (const char c : text) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    id += (l >= 'a' && l <= 'z') || (l >= '0' && l <= '9') ? l : '-';
  }
  return id;
}

void append_store(Document& d, const json& data, const ReportOptions& o) {
  const auto& counts = data["counts"];
  DocTable t{{{"item", "", false}, {"value", "", false}}, {}, {}};
  t.row_headers = true;
  t.attributes = {{"id", "summary"}};
  add_row(t, ValueRow().text("results folder").text(o.store_dir));
  add_row(t, ValueRow().text("case").text(
                 fmt::format("{} (hash {})", data.value("case_path", ""), data.value("case_hash", ""))));
  for (const char* k : {"ok", "partial", "failed", "missing"})
    add_row(t, ValueRow().text(fmt::format("poses {}", k)).number(counts[k].get<double>(), "{:.0f}"));
  add_row(t, ValueRow().text("models").text(data["models"].dump()));
  add_row(t, ValueRow()
                 .text("mean time per pose")
                 .text(fmt::format("FE {:.3g} ms, analytic {:.3g} ms", 1e3 * data["mean_seconds"]["fe"].get<double>(),
                                   1e3 * data["mean_seconds"]["analytic"].get<double>())));
  d.heading(2, "Store").table(std::move(t));
}

// "figures by ... with matplotlib x, numpy y, Python z", from the versions.json beside the figures.
std::string figures_by(const std::vector<std::string>& figures) {
  if (figures.empty()) return "no figures made";
  std::ifstream in(fs::path(figures.front()).parent_path() / "versions.json");
  if (in) {
    try {
      const json j = json::parse(in);
      return fmt::format(
          "figures (PNG and SVG, in figures/) by postproc/report_plots.py with matplotlib {}, numpy "
          "{}, Python {}",
          j.value("matplotlib", "?"), j.value("numpy", "?"), j.value("python", "?"));
    } catch (const json::exception&) {
    }
  }
  return "figures (PNG and SVG, in figures/) by postproc/report_plots.py";
}

void append_conventions(Document& d, const json& data, const std::vector<std::string>& figures,
                        const ReportOptions& o) {
  std::vector<Inline> items;
  if (data["convention"].is_object()) {
    const auto& c = data["convention"];
    items.push_back({plain(fmt::format(
        "Every 6×6: wrench [F; M] = K [dp; dθ] about the {} at ({}) m, frame {}, order {}; homogenisation {} with a = "
        "{} m (divide: every entry in N/m, Eq. 37).",
        c.value("reference", ""), c["reference_point_m"].dump(), c.value("frame", ""), c.value("order", ""),
        c.value("homogenisation", ""), c.value("characteristic_length_m", 0.0)))});
  }
  items.push_back(
      {plain("Relative difference of an entry: (FE − analytic) / |analytic|; entries below 1e-6 of the "
             "largest are near zero and reported as 0.")});
  items.push_back({plain("Analytic options: "), code(data["analytic_options"].dump())});
  items.push_back({plain("FE beam options: "), code(data["fe_options"].dump())});
  items.push_back({plain(fmt::format("Batch written by pkmfem {}; report by pkmfem {}; {}.",
                                     data.value("batch_version", "?"), o.program_version, figures_by(figures)))});
  d.heading(2, "Conventions and versions").bullets(std::move(items));
}

// A 6×6 with its rows and columns named x y z u v w, every entry with its exact value.
DocTable matrix_table(const std::string& caption, const json& k, const char* format,
                      std::vector<DocAttribute> attributes) {
  DocTable t{{{"", "", false}}, {}, {}};
  for (const char* a : {"x", "y", "z", "u", "v", "w"}) t.columns.push_back({a, "", true});
  t.caption = caption;
  t.row_headers = true;
  t.attributes = std::move(attributes);
  for (std::size_t i = 0; i < 6; ++i) {
    ValueRow row;
    row.text(std::string("xyzuvw").substr(i, 1));
    for (std::size_t j = 0; j < 6; ++j) row.number(k[i][j], format);
    add_row(t, std::move(row));
  }
  return t;
}

void append_chosen_poses(Document& d, const json& data, const std::vector<std::string>& figures) {
  d.heading(2, "The 6×6 at chosen poses");
  for (const auto& c : data["chosen"]) {
    const auto& q = c["q_display"];
    const auto& n = c["coordinate_names"];
    const std::string set = c["set"].get<std::string>(), key = c["key"].get<std::string>();
    const int index = c["index"].get<int>();
    d.heading(3,
              fmt::format("{} pose {} ({}): {} = {:.6g}°, {} = {:.6g}°, {} = {:.6g} mm", set, index,
                          c["why"].get<std::string>(), n[0].get<std::string>(), q[0].get<double>(),
                          n[1].get<std::string>(), q[1].get<double>(), n[2].get<std::string>(), q[2].get<double>()),
              anchor(fmt::format("pose-{}-{}", set, index)));
    for (const auto& [m, k] : c["models"].items())
      d.table(matrix_table(m + " (N/m when homogenised)", k, "{:.4e}", {{"data-pose", key}, {"data-model", m}}));
    for (const auto& [comp, cr] : c["comparisons"].items()) {
      d.table(matrix_table("relative difference " + comp, cr["relative_difference"], "{:.2e}",
                           {{"data-pose", key}, {"data-comparison", comp}}));
    }
    const std::string file = fmt::format("pose_{}_{}.png", set, index);
    detail::append_png_figures(d, figures, [&](const std::string& f) { return f == file; });
  }
}

void append_failures(Document& d, const json& data) {
  d.heading(2, "Failures");
  if (data["errors"].empty()) {
    d.paragraph({plain("No pose and no model failed.")});
    return;
  }
  DocTable t{{{"set", "", false}, {"index", "", true}, {"model", "", false}, {"error", "", false}}, {}, {}};
  t.attributes = {{"id", "errors"}};
  for (const auto& e : data["errors"]) {
    t.rows.push_back(
        {e["set"].get<std::string>(), fmt::format("{}", e["index"].get<int>()), e["error"]["model"].get<std::string>(),
         fmt::format("{}: {}", e["error"]["type"].get<std::string>(), e["error"]["message"].get<std::string>())});
  }
  d.table(std::move(t)).paragraph({plain("(at most 50 listed; results.csv has every one)")});
}

void append_mesh_convergence(Document& d, const json& data, const std::vector<std::string>& figures,
                             const ReportOptions& o) {
  d.heading(2, "Mesh convergence");
  if (data["mesh_convergence"].empty()) {
    d.paragraph({plain("No mesh-convergence study given: "),
                 code(fmt::format("pkmfem convergence CASE --out {}/convergence", o.store_dir)),
                 plain(" writes one that the report then shows (or pass "), code("--convergence FILE"), plain(").")});
  } else {
    detail::append_convergence(d, data["mesh_convergence"], figures);
  }
}

// Per extracted joint stiffness: the value, its joint and direction, the paper's value.
DocTable joint_values_table(const json& jx) {
  DocTable t{{{"", "", false},
              {"extracted", "N/m", true},
              {"joint, direction", "", false},
              {"value", "", false},
              {"paper", "N/m", true},
              {"extracted / paper", "", true}},
             {},
             {}};
  t.row_headers = true;
  t.attributes = {{"id", "joint_values"}};
  for (const char* key : {"ksp", "krp"}) {
    const json& v = jx[key];
    ValueRow row;
    row.text(key == std::string("ksp") ? "Ksp" : "Krp").number(v["value_n_per_m"], "{:.4e}");
    row.text(fmt::format("{}, {}", v["joint"].get<std::string>(), v["direction"].get<std::string>()));
    row.text(v["value_source"].get<std::string>())
        .number(v["paper_n_per_m"], "{:.3e}")
        .number(v["ratio_to_paper"], "{:.3f}");
    add_row(t, std::move(row));
  }
  return t;
}

// Per joint and direction: the stiffness at each refinement level, the observed order, the value used.
DocTable joint_levels_table(const json& jx) {
  std::size_t levels = 0;
  for (const auto& dir : jx["directions"]) levels = std::max(levels, dir["k_n_per_m"].size());
  DocTable t{{{"joint", "", false}, {"direction", "", false}}, {}, {}};
  for (std::size_t l = 0; l < levels; ++l)
    t.columns.push_back({fmt::format("k, level {}{}", l + 1, l == 0 ? " (coarse)" : ""), "N/m", true});
  t.columns.push_back({"DOFs (finest)", "", true});
  t.columns.push_back({"order", "", true});
  t.columns.push_back({"value used", "N/m", true});
  t.columns.push_back({"value source", "", false});
  t.attributes = {{"id", "joint_levels"}};
  for (const auto& dir : jx["directions"]) {
    ValueRow row;
    row.text(dir["joint"].get<std::string>()).text(dir["direction"].get<std::string>());
    for (std::size_t l = 0; l < levels; ++l)
      l < dir["k_n_per_m"].size() ? row.number(dir["k_n_per_m"][l], "{:.4e}") : row.text("–");
    row.text(fmt::format("{}", dir["dofs"].empty() ? 0LL : dir["dofs"].back().get<long long>()));
    row.number(dir["observed_order"], "{:.2f}").number(dir["value_n_per_m"], "{:.4e}");
    row.text(dir["value_source"].get<std::string>());
    add_row(t, std::move(row));
  }
  return t;
}

void append_joint_extraction(Document& d, const json& data) {
  d.heading(2, "Joint extraction");
  const json& used = data["joint_stiffnesses_n_per_m"];
  if (!used.is_null()) {
    const std::string file = data["joint_stiffness_file"].get<std::string>();
    d.paragraph({plain(fmt::format(
        "The batch's models used these joint stiffnesses, {}:",
        file.empty() ? std::string("from the case's [physical] section") : "from the joint stiffness file " + file))});
    DocTable t{{{"", "", false}, {"used", "N/m", true}}, {}, {}};
    t.row_headers = true;
    t.attributes = {{"id", "joint_used"}};
    add_row(t, ValueRow().text("Ksp").number(used["ksp"], "{:.4e}"));
    add_row(t, ValueRow().text("Krp").number(used["krp"], "{:.4e}"));
    d.table(std::move(t));
  }
  const json& jx = data["joint_extraction"];
  if (jx.is_null()) {
    d.paragraph({plain("No joint-stiffness extraction given: "), code("pkmfem joints CASE --out FILE"),
                 plain(" writes one, which a case's "), code("[physical] joint_stiffness_file"),
                 plain(" then uses (and the report shows), or pass "), code("--joints FILE"), plain(".")});
    return;
  }
  d.paragraph({plain("From "), code(jx["source"].get<std::string>()),
               plain(fmt::format(": {} interface, {}; {} refinement levels, ratio {}.",
                                 jx["interface"].get<std::string>(), jx["loading"].get<std::string>(),
                                 jx["levels"].get<int>(), jx["refinement_ratio"].get<double>()))});
  d.table(joint_values_table(jx)).table(joint_levels_table(jx));
}

}  // namespace

Document report_document(const json& data, const std::vector<std::string>& figures, const std::string& figure_note,
                         const ReportOptions& o) {
  Document d;
  d.title = "pkmfem batch report: " + data.value("case_name", "");
  d.heading(1, d.title).paragraph({plain(data.value("description", ""))});
  append_store(d, data, o);
  append_conventions(d, data, figures, o);
  d.heading(2, "Where the paper's model holds");
  const double tolerance = data.value("compare_tolerance", 1e-6);
  std::vector<std::string> set_names;
  for (const auto& s : data["sets"]) set_names.push_back(s["name"].get<std::string>());
  for (const auto& s : data["sets"]) detail::append_set_section(d, s, figures, tolerance, set_names);
  if (!figure_note.empty()) d.paragraph({strong("Figures:"), plain(" " + figure_note)});
  append_chosen_poses(d, data, figures);
  append_failures(d, data);
  append_mesh_convergence(d, data, figures, o);
  append_joint_extraction(d, data);
  d.heading(2, "ParaView")
      .paragraph({plain("With "), code("[study.outputs] vtk = true"), plain(" the batch writes "),
                  code("vtk/<set>.pvd"), plain(" over the poses of each set; "),
                  code("pvpython postproc/paraview/open_results.py " + o.store_dir),
                  plain(" opens them warped by the displacement of a unit load case.")});
  return d;
}

}  // namespace pkm::postproc
