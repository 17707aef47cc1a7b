// `pkmfem joints CASE [--levels N] [--out FILE] [--vtk DIR] [--json]`: the bonded stiffness
// of the case's S and R joint solids ([joints], docs/joints.md) over mesh refinement levels,
// the observed order and Richardson value per direction, the joint stiffness file (Ksp, Krp)
// that [physical] joint_stiffness_file reads, a markdown report beside it with the paper
// comparison and the change of K10, and VTK of the finest meshes' unit-load fields.
#include <fmt/core.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/command_line.hpp"
#include "apps/fe_commands.hpp"
#include "apps/joints_report.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "core/atomic_file.hpp"
#include "core/stopwatch.hpp"
#include "fem/model.hpp"
#include "joints/joint_extraction.hpp"
#include "mesh/joint_drawing.hpp"
#include "postproc/joint_vtk.hpp"
#include "postproc/leg_vtk.hpp"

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
                  "superelements, spherical_joint_superelement.vtu and revolute_joint_superelement.vtu, here; with a "
                  "contact interface also the contact fields and the contact tangents' unit-load fields");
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
    JointsReport s{&c, &x, &file, &k10, 0.0, {}};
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
        for (const auto& t : j->tangents) {
          if (!t.ok) continue;
          const auto& part = t.tangent.parts.front();  // one contact model per joint
          std::vector<std::string> names(part.dofs.size());
          for (std::size_t i = 0; i < names.size(); ++i) names[i] = fem::dof_name(part.dofs[i]);
          const std::string path =
              (dir / fmt::format("{}_joint_tangent_{}.vtu", mesh::name(j->joint), mesh::name(t.link))).string();
          postproc::write_joint_tangent_vtu(
              path, part.fields, names, j->tangent_part_names,
              fmt::format("contact tangent, link in {} at the preload {:g} N, contact mesh level {}: the response "
                          "to a unit load increment at the joint centre (1 N along ux, uy, uz; 1 N m about rx, "
                          "rz) on the preload's active set, per unit load: displacement_m_<dof> m/N (m/(N m)), "
                          "von_mises_Pa_<dof> and contact_pressure_Pa_<dof> Pa/N (Pa/(N m)); gap_m, "
                          "contact_active, contact_paired the preload's; {}",
                          mesh::name(t.link), c.joints.contact.preload_n, j->tangent_level, t.tangent.preload));
          s.files.push_back(path);
        }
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
    const postproc::Document document = joints_document(s);
    core::write_file_atomically(report, [&](std::ostream& o) { o << postproc::to_markdown(document); });
    if (opts->cases.json) {
      auto j = json_envelope("joints", opts->cases);
      j["result"] = joints_json(s);
      std::cout << j.dump(2) << '\n';
      return;
    }
    std::cout << postproc::to_text(document);
  });
}

}  // namespace pkm::apps
