#include "joints/joint_extraction.hpp"

#include <fmt/format.h>
#include <chrono>
#include <stdexcept>

#include "core/assert.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "core/units.hpp"
#include "fem/error.hpp"
#include "fem/richardson.hpp"
#include "mesh/joint_superelement.hpp"

namespace pkm::joints {

namespace {

using core::seconds_since;

// Observed order and Richardson value of the three finest levels of c.k_n_per_m (refinement
// ratio `ratio`), used only when monotone with p > 0; else the finest value.
void finish_convergence(casefile::JointDirectionConvergence& c, double ratio) {
  c.extrapolated_n_per_m = c.k_n_per_m.back();
  const std::size_t n = c.k_n_per_m.size();
  if (n >= 3) {
    const auto e = fem::richardson(c.k_n_per_m[n - 3], c.k_n_per_m[n - 2], c.k_n_per_m[n - 1], ratio);
    c.monotone = e.monotone;
    if (e.monotone) c.observed_order = e.order;
    c.extrapolated = e.monotone && e.order > 0.0;
    if (c.extrapolated) c.extrapolated_n_per_m = e.extrapolated;
  }
}

template <class Options, class Mesher>
JointConvergenceResult run_joint(mesh::JointType joint, int levels, double ratio, bool with_fields,
                                 const std::function<Options(int)>& options_at, Mesher mesher,
                                 const std::function<void(const std::string&)>& progress) {
  JointConvergenceResult r;
  r.joint = joint;
  const char* name = mesh::name(joint);
  for (int level = 0; level < levels; ++level) {
    const Options o = options_at(level);
    JointLevel lv;
    lv.element_size_m = o.mesh.effective_element_size_m();
    lv.interface_element_size_m = o.mesh.effective_interface_element_size_m();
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
    JointStiffness s = extract_bonded_stiffness(jm, with_fields && last);
    lv.dofs = s.num_dofs;
    lv.k_n_per_m = s.stiffness_n_per_m;
    lv.solve_seconds = s.solve_seconds;
    if (progress)
      progress(fmt::format("{} joint, level {}/{}: {} DOFs solved in {:.1f} s", name, level + 1, levels, lv.dofs,
                           lv.solve_seconds));
    r.direction_ids = s.direction_ids;
    r.levels.push_back(std::move(lv));
    if (last) {
      r.finest_mesh = std::move(jm);
      r.finest = std::move(s);
    }
  }
  for (std::size_t d = 0; d < r.direction_ids.size(); ++d) {
    casefile::JointDirectionConvergence c;
    c.direction = r.direction_ids[d];
    for (const auto& lv : r.levels) {
      c.element_size_m.push_back(lv.element_size_m);
      c.interface_element_size_m.push_back(lv.interface_element_size_m);
      c.dofs.push_back(lv.dofs);
      c.k_n_per_m.push_back(lv.k_n_per_m[d]);
    }
    finish_convergence(c, ratio);
    r.directions.push_back(std::move(c));
  }
  return r;
}

template <class Options, class Mesher>
JointContactResult run_contact(mesh::JointType joint, const casefile::JointsSpec& spec,
                               const std::function<Options(int)>& options_at, Mesher mesher,
                               const std::vector<mesh::JointDirection>& directions, bool with_fields,
                               const std::function<void(const std::string&)>& progress) {
  const casefile::JointsContactSpec& cs = spec.contact;
  JointContactResult r;
  r.joint = joint;
  r.run = true;
  const char* name = mesh::name(joint);
  std::vector<fem::Vec3> dirs;
  std::vector<std::string> direction_names;
  for (const auto d : directions) {
    dirs.push_back(contact_load_direction(d));
    direction_names.emplace_back(mesh::name(d));
  }
  JointContactOptions co;
  co.clearance_m = cs.clearance_m;
  co.penalty_factor = cs.penalty_factor;
  const std::vector<double> loads = cs.loads_n();
  for (const auto d : directions) {
    casefile::JointDirectionConvergence c;
    c.direction = d;
    r.convergence.push_back(std::move(c));
  }
  const int last = cs.level + cs.levels - 1;
  for (int level = cs.level; level <= last; ++level) {
    const Options o = options_at(level);
    const bool finest = level == last;
    r.level = level;
    r.element_size_m = o.mesh.effective_element_size_m();
    r.interface_element_size_m = o.mesh.effective_interface_element_size_m();
    auto t0 = std::chrono::steady_clock::now();
    r.mesh = mesher(o);
    r.mesh_seconds = seconds_since(t0);
    if (progress) {
      progress(fmt::format(
          "{} joint, contact at level {} ({} of {}; {} nodes): {} direction(s) x {} loads {:.6g}..{:.6g} N, "
          "clearance {:.6g} um",
          name, level, level - cs.level + 1, cs.levels, r.mesh.mesh.nodes.size(), dirs.size(), loads.size(),
          loads.front(), loads.back(), cs.clearance_m * 1e6));
    }
    // One progress line per direction as it finishes (a level-2 direction takes tens of seconds).
    const auto report_curve = [&](const JointContactCurve& c) {
      if (!progress) return;
      int n = 0, nf = 0;
      std::int64_t nu = 0;
      double tf = 0.0, tu = 0.0, ts = 0.0;
      for (const auto& st : c.steps) {
        n += st.iterations;
        nf += st.factorizations;
        nu += st.update_rows;
        tf += st.factor_seconds;
        tu += st.update_seconds;
        ts += st.solve_seconds;
      }
      progress(fmt::format(
          "{} joint, contact {} at level {}: {} loads in {:.1f} s ({} active-set iterations; {} factorizations "
          "{:.1f} s, {} low-rank update rows {:.1f} s, solves {:.1f} s), secant {:.4e}, tangent {:.4e}, bonded "
          "(same BCs) {:.4e} N/m",
          name, c.direction_name, level, c.steps.size(), c.seconds, n, nf, tf, nu, tu, ts,
          c.steps.back().secant_n_per_m, c.steps.back().tangent_n_per_m, c.bonded_n_per_m));
    };
    t0 = std::chrono::steady_clock::now();
    // A finer level starts each curve's active set from the coarser level's (same loads).
    std::vector<ContactStatusPoints> start;
    for (const auto& c : r.curves) start.push_back(c.first_step_status);
    try {
      r.fields.clear();
      r.curves = joint_contact_curves(
          r.mesh, dirs, direction_names, loads, co, with_fields && finest ? static_cast<int>(loads.size()) - 1 : -1,
          with_fields && finest ? &r.fields : nullptr, start.empty() ? nullptr : &start, report_curve);
    } catch (const fem::ContactError& e) {
      throw fem::ContactError(fmt::format("{} joint, mesh level {}, clearance {:.6g} um, loads {:.6g}..{:.6g} N: {}",
                                          name, level, cs.clearance_m * 1e6, loads.front(), loads.back(), e.what()));
    }
    r.seconds = seconds_since(t0);
    r.dofs = r.curves.front().dofs;
    for (std::size_t d = 0; d < r.curves.size(); ++d) {
      const auto& c = r.curves[d];
      auto& cv = r.convergence[d];
      cv.element_size_m.push_back(r.element_size_m);
      cv.interface_element_size_m.push_back(r.interface_element_size_m);
      cv.dofs.push_back(r.dofs);
      cv.k_n_per_m.push_back(contact_measure(c, cs.stiffness));
    }
  }
  for (auto& cv : r.convergence) finish_convergence(cv, spec.refinement_ratio);
  // The contact tangents on the leg's contact mesh ([joints.contact] level, the first level).
  r.tangent_level = cs.level;
  const mesh::JointMesh tangent_mesh = cs.levels == 1 ? mesh::JointMesh{} : mesher(options_at(cs.level));
  const mesh::JointMesh& tm = cs.levels == 1 ? r.mesh : tangent_mesh;
  r.tangent_part_names = tm.part_names;
  for (const auto link : {mesh::LinkLoad::compression, mesh::LinkLoad::tension}) {
    JointContactTangentResult t;
    t.link = link;
    ContactTangentOptions to;
    to.preload_n = cs.preload_n;
    to.link = link;
    to.contact = co;
    to.with_fields = with_fields;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      t.tangent = joint_contact_tangent(tm, joint, to);
      t.ok = true;
    } catch (const fem::InputError&) {  // bad options are the case's error, not a load state's
      throw;
    } catch (const fem::FemError& e) {  // no tangent in this load state: recorded, the others go on
      t.error = e.what();
    }
    t.seconds = seconds_since(t0);
    if (progress) {
      progress(t.ok ? fmt::format("{} joint, contact tangent at level {}, link in {} at {:g} N: {:.1f} s", name,
                                  cs.level, mesh::name(link), cs.preload_n, t.seconds)
                    : fmt::format("{} joint, contact tangent at level {}, link in {} at {:g} N: none ({})", name,
                                  cs.level, mesh::name(link), cs.preload_n, t.error));
    }
    r.tangents.push_back(std::move(t));
  }
  for (const auto& c : r.curves) {  // one line per distinct layout (the R joint: radial, axial)
    if (r.free_modes.find(c.free_modes) == std::string::npos)
      r.free_modes += (r.free_modes.empty() ? "" : "; ") + c.free_modes;
  }
  return r;
}

}  // namespace

fem::Vec3 contact_load_direction(mesh::JointDirection direction) noexcept {
  using D = mesh::JointDirection;
  switch (direction) {
    case D::spherical_axial:
      return {0, 0, -1};
    case D::spherical_radial:
      return {1, 0, 0};
    case D::revolute_radial_along_link:
      return {0, 0, -1};
    case D::revolute_radial_across_clevis:
      return {1, 0, 0};
    case D::revolute_axial:
      return {0, 1, 0};
  }
  return {0, 0, 0};  // unreachable: every enumerator is handled
}

double contact_measure(const JointContactCurve& c, mesh::ContactMeasure stiffness) {
  if (c.steps.empty()) throw std::invalid_argument("contact_measure: empty curve");
  return stiffness == mesh::ContactMeasure::tangent ? c.steps.back().tangent_n_per_m : c.steps.back().secant_n_per_m;
}

JointExtraction extract_joint_stiffness(const casefile::JointsSpec& spec, int levels, bool with_fields,
                                        const std::function<void(const std::string&)>& progress) {
  if (levels < 1)
    throw core::Error(core::ErrorKind::input, fmt::format("joint extraction: levels = {} must be >= 1", levels));
  if (spec.refinement == "split" && levels - 1 > casefile::kMaxUniformSplits) {
    throw core::Error(
        core::ErrorKind::input,
        fmt::format("joint extraction: {} levels with [joints] refinement = \"split\": at most {} ({} splits of x8 "
                    "elements; --levels or [joints] levels)",
                    levels, casefile::kMaxUniformSplits + 1, casefile::kMaxUniformSplits));
  }
  JointExtraction x;
  x.levels = levels;
  x.refinement_ratio = spec.refinement_ratio;
  x.spherical = run_joint<mesh::SphericalJointOptions>(
      mesh::JointType::spherical, levels, spec.refinement_ratio, with_fields,
      [&](int l) { return casefile::spherical_at_level(spec, l); }, mesh::mesh_spherical_joint, progress);
  x.revolute = run_joint<mesh::RevoluteJointOptions>(
      mesh::JointType::revolute, levels, spec.refinement_ratio, with_fields,
      [&](int l) { return casefile::revolute_at_level(spec, l); }, mesh::mesh_revolute_joint, progress);
  if (spec.contact.contact()) {
    x.spherical_contact = run_contact<mesh::SphericalJointOptions>(
        mesh::JointType::spherical, spec, [&](int l) { return casefile::spherical_at_level(spec, l); },
        mesh::mesh_spherical_joint, x.spherical.direction_ids, with_fields, progress);
    x.revolute_contact = run_contact<mesh::RevoluteJointOptions>(
        mesh::JointType::revolute, spec, [&](int l) { return casefile::revolute_at_level(spec, l); },
        mesh::mesh_revolute_joint, x.revolute.direction_ids, with_fields, progress);
  }
  return x;
}

const casefile::JointDirectionConvergence& direction(const JointConvergenceResult& r, mesh::JointDirection direction) {
  for (const auto& d : r.directions) {
    if (d.direction == direction) return d;
  }
  throw std::invalid_argument(
      fmt::format("the {} joint's extraction has no direction {}", mesh::name(r.joint), mesh::key(direction)));
}

namespace {

// The joint frame of the matrices in the file, and how the leg places it.
const char* joint_frame(mesh::JointType type) {
  return type == mesh::JointType::spherical
             ? "centre at the origin, stud axis z, the stud (link side) at +z; in the leg z = -k (back along the "
               "link), "
               "x = s2"
             : "centre at the origin, pin axis y, the eye's arm (link side) along +z; in the leg y = s2, z = k";
}

// The finest bonded level's compliance C, inverted on the constrained block: the joint
// superelement's matrix (the same as condensing the mesh onto its two centre nodes).
std::vector<casefile::JointMatrixRecord> matrix_records(const JointExtraction& x, const casefile::JointsSpec& spec) {
  std::vector<casefile::JointMatrixRecord> out;
  for (const auto& [j, type] :
       {std::pair{&x.spherical, mesh::JointType::spherical}, std::pair{&x.revolute, mesh::JointType::revolute}}) {
    casefile::JointMatrixRecord m;
    m.joint = j->joint;
    m.level = static_cast<int>(j->levels.size()) - 1;
    m.dofs = j->levels.back().dofs;
    m.frame = joint_frame(type);
    m.freedoms = casefile::joint_freedom_names(j->joint);
    m.relative_angle_deg =
        (type == mesh::JointType::revolute ? spec.revolute.clevis_angle_rad : spec.spherical.housing_tilt_rad) /
        core::kPi * 180.0;
    m.stiffness = casefile::joint_matrix_entries(mesh::joint_compliance(j->finest.condensation.compliance, type));
    out.push_back(std::move(m));
  }
  return out;
}

// The contact curves of the finest contact level, with the measure per contact level.
std::vector<casefile::JointContactCurveRecord> contact_curve_records(const JointExtraction& x) {
  std::vector<casefile::JointContactCurveRecord> out;
  for (const auto* j : {&x.spherical_contact, &x.revolute_contact}) {
    for (std::size_t d = 0; d < j->curves.size(); ++d) {
      const auto& c = j->curves[d];
      const auto& cv = j->convergence.at(d);
      casefile::JointContactCurveRecord rec;
      rec.direction = cv.direction;
      rec.load_direction = {c.direction.x(), c.direction.y(), c.direction.z()};
      // The file keeps each step's point of the curve, not the solver's figures.
      rec.steps.assign(c.steps.begin(), c.steps.end());
      if (!c.steps.empty()) rec.paired_nodes = static_cast<std::int64_t>(c.steps.back().paired_nodes);
      rec.dofs = j->dofs;
      rec.bonded_n_per_m = c.bonded_n_per_m;
      rec.level_k_n_per_m = cv.k_n_per_m;
      rec.level_dofs = cv.dofs;
      rec.monotone = cv.monotone;
      rec.observed_order = cv.observed_order;
      rec.extrapolated = cv.extrapolated;
      rec.value_n_per_m = cv.value_n_per_m();
      out.push_back(std::move(rec));
    }
  }
  return out;
}

// Ksp or Krp becomes the contact measure of its direction's curve.
void take_contact_value(casefile::JointStiffnessValue& v, mesh::JointDirection dir,
                        const casefile::JointStiffnessFile& f, const casefile::JointsContactSpec& cs) {
  for (const auto& rec : f.contact_curves) {
    if (rec.direction == dir) {
      v.value_n_per_m = rec.value_n_per_m;
      v.value_source = casefile::contact_value_source(cs.stiffness);
      v.meaning += fmt::format(
          "; contact interface: the {} stiffness at {:.6g} N (preload {:.6g} N, clearance "
          "{:.6g} um), {}",
          mesh::name(cs.stiffness), cs.load_n, cs.preload_n, cs.clearance_m * 1e6,
          rec.extrapolated ? "Richardson-extrapolated over the contact mesh levels" : "the finest contact level");
      if (dir == mesh::JointDirection::revolute_axial && cs.stiffness == mesh::ContactMeasure::secant)
        v.meaning += "; the R axial secant includes the axial play (the eye's free slide onto the lug face)";
      return;
    }
  }
  throw std::invalid_argument(fmt::format("joint_stiffness_file: no contact curve for {}", mesh::key(dir)));
}

// A contact interface: its settings, loading and curves, and Ksp, Krp as the contact measure.
void add_contact(casefile::JointStiffnessFile& f, const JointExtraction& x, const casefile::JointsSpec& spec) {
  const casefile::JointsContactSpec& cs = spec.contact;
  if (!cs.contact()) return;
  if (!x.spherical_contact.run || !x.revolute_contact.run)
    throw std::invalid_argument("joint_stiffness_file: interface = contact but no contact curves");
  f.interface_model = "contact";
  f.contact = {cs.clearance_m,
               cs.preload_n,
               cs.load_n,
               cs.load_steps,
               cs.stiffness,
               cs.penalty_factor,
               x.spherical_contact.level,
               cs.levels,
               x.spherical_contact.element_size_m,
               x.spherical_contact.interface_element_size_m};
  f.loading = fmt::format(
      "frictionless unilateral contact (S: ball in socket; R radial: pin bonded in the lugs, in contact with the eye "
      "bore; R axial: the eye's side face on the facing lug face across the axial play), radial clearance {:.6g} "
      "um, penalty factor {:.6g}; mounting faces held; loaded face rigidly coupled to the joint centre; the modes "
      "the frictionless interface frees held there (S: rotations; R radial: rotations and the slide along the pin; "
      "R axial: rotations and ux, uz); a force along d through the centre at {} loads from the preload {:.6g} N "
      "to {:.6g} N; k = the {} stiffness at {:.6g} N; mesh levels {}..{} ({})",
      cs.clearance_m * 1e6, cs.penalty_factor, cs.load_steps + 1, cs.preload_n, cs.load_n, mesh::name(cs.stiffness),
      cs.load_n, cs.level, cs.level + cs.levels - 1,
      cs.levels >= 3 ? "Richardson over the three finest when monotone with p > 0, else the finest"
                     : "the finest level's value");
  f.contact_curves = contact_curve_records(x);
  for (const auto* j : {&x.spherical_contact, &x.revolute_contact}) {
    for (const auto& t : j->tangents) {
      casefile::JointContactTangentRecord c;
      c.joint = j->joint;
      c.link = t.link;
      c.preload_n = cs.preload_n;
      c.level = j->tangent_level;
      c.frame = joint_frame(j->joint);
      c.freedoms = casefile::joint_freedom_names(j->joint);
      if (t.ok) {
        c.models = t.tangent.preload;
        for (const auto& part : t.tangent.parts) {
          c.active_nodes.push_back(static_cast<std::int64_t>(part.active_nodes));
          c.paired_nodes.push_back(static_cast<std::int64_t>(part.paired_nodes));
          c.asymmetry.push_back(part.asymmetry);
        }
        c.stiffness = casefile::joint_matrix_entries(t.tangent.stiffness);
      } else {
        c.models = fmt::format("{}, link in {} at {:g} N", mesh::to_string(j->joint), mesh::name(t.link), cs.preload_n);
        c.no_tangent = t.error;
      }
      f.contact_tangents.push_back(std::move(c));
    }
  }
  take_contact_value(f.ksp, spec.ksp_direction, f, cs);
  take_contact_value(f.krp, spec.krp_direction, f, cs);
}

}  // namespace

casefile::JointStiffnessFile joint_stiffness_file(const JointExtraction& x, const casefile::JointsSpec& spec,
                                                  const std::string& case_path, const std::string& case_hash,
                                                  const std::string& version,
                                                  const std::vector<std::string>& overrides) {
  PKM_ASSERT(mesh::joint_of(spec.ksp_direction) == mesh::JointType::spherical &&
                 mesh::joint_of(spec.krp_direction) == mesh::JointType::revolute,
             "Ksp is a direction of the S joint, Krp one of the R joint (casefile refuses others)");
  casefile::JointStiffnessFile f;
  const auto& s = direction(x.spherical, spec.ksp_direction);
  const auto& r = direction(x.revolute, spec.krp_direction);
  f.ksp = {s.value_n_per_m(), s.direction, s.value_source(),
           spec.ksp_direction == mesh::JointDirection::spherical_axial
               ? "S joint loaded along the stud axis (the link is screwed into the stud's loaded end face, so the "
                 "link's force passes through the joint centre along the stud): the stiffness of the series spring "
                 "Ksp in the link direction"
               : "S joint loaded across the stud axis (the link perpendicular to the stud): neck bending; the "
                 "stiffness of the series spring Ksp in the link direction for that mounting"};
  f.krp = {r.value_n_per_m(), r.direction, r.value_source(),
           spec.krp_direction == mesh::JointDirection::revolute_radial_along_link
               ? "R joint loaded radially along the link (pin shear and bearing in the eye and lug bores, the link's "
                 "force along its axis): the stiffness of the series spring Krp in the link direction"
               : fmt::format("R joint loaded along its {} direction (chosen by [joints] krp_direction)",
                             mesh::name(spec.krp_direction))};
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
  f.matrices = matrix_records(x, spec);
  add_contact(f, x, spec);
  return f;
}

}  // namespace pkm::joints
