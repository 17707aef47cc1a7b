#include "cases/joint_extraction.hpp"

#include <fmt/format.h>
#include <chrono>
#include <stdexcept>

#include "postproc/richardson.hpp"

namespace pkm::cases {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Options, class Mesher>
JointConvergenceResult run_joint(const std::string& name, int levels, double ratio, bool with_fields,
                                 const std::function<Options(int)>& options_at, Mesher mesher,
                                 const std::function<void(const std::string&)>& progress) {
  JointConvergenceResult r;
  r.joint = name;
  for (int level = 0; level < levels; ++level) {
    const Options o = options_at(level);
    JointLevel lv;
    lv.element_size_m = o.mesh.element_size_m;
    lv.interface_element_size_m = o.mesh.interface_element_size_m;
    if (progress) {
      progress(fmt::format("{} joint, level {}/{}: meshing (h = {:.4g} mm, interface {:.4g} mm)", name, level + 1,
                           levels, lv.element_size_m * 1e3, lv.interface_element_size_m * 1e3));
    }
    auto t0 = std::chrono::steady_clock::now();
    mesh::JointMesh jm = mesher(o);
    lv.mesh_seconds = seconds_since(t0);
    lv.nodes = jm.mesh.nodes.size();
    lv.elements = jm.mesh.elements.size();
    if (progress) {
      progress(fmt::format("{} joint, level {}/{}: {} nodes, {} tet10 in {:.1f} s; solving", name, level + 1, levels,
                           lv.nodes, lv.elements, lv.mesh_seconds));
    }
    const bool last = level + 1 == levels;
    mesh::JointStiffness s = mesh::extract_bonded_stiffness(jm, with_fields && last);
    lv.dofs = s.num_dofs;
    lv.k_n_per_m = s.stiffness_n_per_m;
    lv.solve_seconds = s.solve_seconds;
    if (progress)
      progress(fmt::format("{} joint, level {}/{}: {} DOFs solved in {:.1f} s", name, level + 1, levels, lv.dofs,
                           lv.solve_seconds));
    r.direction_names = s.direction_names;
    r.levels.push_back(std::move(lv));
    if (last) {
      r.finest_mesh = std::move(jm);
      r.finest = std::move(s);
    }
  }
  for (std::size_t d = 0; d < r.direction_names.size(); ++d) {
    JointDirectionConvergence c;
    c.joint = name;
    c.direction = r.direction_names[d];
    for (const auto& lv : r.levels) {
      c.element_size_m.push_back(lv.element_size_m);
      c.interface_element_size_m.push_back(lv.interface_element_size_m);
      c.dofs.push_back(lv.dofs);
      c.k_n_per_m.push_back(lv.k_n_per_m[d]);
    }
    c.extrapolated_n_per_m = c.k_n_per_m.back();
    const std::size_t n = c.k_n_per_m.size();
    if (n >= 3) {
      const auto e = postproc::richardson(c.k_n_per_m[n - 3], c.k_n_per_m[n - 2], c.k_n_per_m[n - 1], ratio);
      c.monotone = e.monotone;
      if (e.monotone) c.observed_order = e.order;
      c.extrapolated = e.monotone && e.order > 0.0;
      if (c.extrapolated) c.extrapolated_n_per_m = e.extrapolated;
    }
    r.directions.push_back(std::move(c));
  }
  return r;
}

}  // namespace

JointExtraction extract_joint_stiffness(const JointsSpec& spec, int levels, bool with_fields,
                                        const std::function<void(const std::string&)>& progress) {
  if (levels < 1) throw std::invalid_argument(fmt::format("joint extraction: levels = {} must be >= 1", levels));
  JointExtraction x;
  x.levels = levels;
  x.refinement_ratio = spec.refinement_ratio;
  x.spherical = run_joint<mesh::SphericalJointOptions>(
      "spherical", levels, spec.refinement_ratio, with_fields, [&](int l) { return spherical_at_level(spec, l); },
      mesh::mesh_spherical_joint, progress);
  x.revolute = run_joint<mesh::RevoluteJointOptions>(
      "revolute", levels, spec.refinement_ratio, with_fields, [&](int l) { return revolute_at_level(spec, l); },
      mesh::mesh_revolute_joint, progress);
  return x;
}

const JointDirectionConvergence& direction(const JointConvergenceResult& r, const std::string& name) {
  for (const auto& d : r.directions) {
    if (d.direction == name) return d;
  }
  throw std::invalid_argument(fmt::format("{} joint has no direction \"{}\"", r.joint, name));
}

JointStiffnessFile joint_stiffness_file(const JointExtraction& x, const JointsSpec& spec, const std::string& case_path,
                                        const std::string& case_hash, const std::string& version,
                                        const std::vector<std::string>& overrides) {
  JointStiffnessFile f;
  const auto& s = direction(x.spherical, spec.ksp_direction);
  const auto& r = direction(x.revolute, spec.krp_direction);
  f.ksp = {s.value_n_per_m(), "spherical", s.direction, s.value_source(),
           spec.ksp_direction == "axial"
               ? "S joint loaded along the stud axis (the link is screwed into the stud's loaded end face, so the "
                 "link's force passes through the joint centre along the stud): the stiffness of the series spring "
                 "Ksp in the link direction"
               : "S joint loaded across the stud axis (the link perpendicular to the stud): neck bending; the "
                 "stiffness of the series spring Ksp in the link direction for that mounting"};
  f.krp = {r.value_n_per_m(), "revolute", r.direction, r.value_source(),
           spec.krp_direction == "radial_along_link"
               ? "R joint loaded radially along the link (pin shear and bearing in the eye and lug bores, the link's "
                 "force along its axis): the stiffness of the series spring Krp in the link direction"
               : fmt::format("R joint loaded along its {} direction (chosen by [joints] krp_direction)",
                             spec.krp_direction)};
  f.loading =
      "bonded parts; mounting faces held; loaded face rigidly coupled to the joint centre; k = 1/(d^T C d), a force "
      "along d through the joint centre and no moment";
  f.levels = x.levels;
  f.refinement_ratio = x.refinement_ratio;
  f.case_file = case_path;
  f.case_fnv1a64 = case_hash;
  for (const auto& o : overrides) f.case_overrides += (f.case_overrides.empty() ? "" : " ") + o;
  f.pkmfem_version = version;
  for (const auto* j : {&x.spherical, &x.revolute}) {
    for (const auto& d : j->directions) f.convergence.push_back(d);
  }
  return f;
}

}  // namespace pkm::cases
