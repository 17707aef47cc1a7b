#include "postproc/stiffness_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <cmath>
#include <sstream>

#include "core/atomic_file.hpp"

namespace pkm::postproc {

namespace {

constexpr const char* kAxes[6] = {"x", "y", "z", "u", "v", "w"};

}  // namespace

std::string stiffness_convention_text(const analytic::StiffnessMatrix& k, const analytic::ModelOptions& o) {
  std::string s;
  s += fmt::format("model           {}\n", analytic::to_string(o.model));
  s += fmt::format("reference point {} = ({:.6f}, {:.6f}, {:.6f}) mm in frame O (moments about it)\n",
                   analytic::to_string(k.reference), k.reference_point_m.x() * 1e3, k.reference_point_m.y() * 1e3,
                   k.reference_point_m.z() * 1e3);
  s += "frame           O (origin at the actuator-axis intersection, X along limb 1's actuator, Y to the base vertex, "
       "Z up)\n";
  s += "order           (x, y, z, u, v, w): forces then moments; translations then rotations about X, Y, Z\n";
  s += fmt::format("homogenisation  {} (a = {:.6g} m): ", analytic::to_string(k.homogenisation),
                   k.characteristic_length_m);
  switch (k.homogenisation) {
    case analytic::Homogenisation::divide:
      s += "H K H, H = diag(I, I/a); every entry in N/m\n";
      break;
    case analytic::Homogenisation::multiply:
      s += "H K H, H = diag(I, a I)\n";
      break;
    case analytic::Homogenisation::none:
      s += "physical: N/m | N/rad ; N/rad | N m/rad\n";
      break;
  }
  s += fmt::format("units reading   {}; link section {}\n", analytic::to_string(k.units),
                   analytic::to_string(o.section));
  if (o.model == analytic::ModelKind::paper) {
    s += fmt::format("paper readings  Eq. 43a {}, drive term {}, Ja rows {}\n",
                     analytic::to_string(o.actuation_combination), analytic::to_string(o.drive_compliance_sign),
                     analytic::to_string(o.actuation_row_scaling));
  }
  return s;
}

namespace {

std::string matrix_text(const core::Matrix6& m) {
  std::string s = "      ";
  for (const char* a : kAxes) s += fmt::format("{:>14}", a);
  s += '\n';
  for (int i = 0; i < 6; ++i) {
    s += fmt::format("  {:>2}  ", kAxes[i]);
    for (int j = 0; j < 6; ++j) s += fmt::format("{:>14.6e}", m(i, j));
    s += '\n';
  }
  return s;
}

}  // namespace

std::string stiffness_text(const analytic::StiffnessResult& r, const analytic::StiffnessIndices& ix,
                           const analytic::ModelOptions& options) {
  std::string s = stiffness_convention_text(r.stiffness, options);
  s += "K =\n" + matrix_text(r.stiffness.k);
  s += fmt::format("indices (on K as printed above)\n  diagonal kx..kw  {:.6e}\n", fmt::join(ix.diagonal, " "));
  s += fmt::format("  eigenvalues      {:.6e}\n", fmt::join(ix.eigenvalues, " "));
  s += fmt::format("  determinant      {:.6e}\n  trace(K^-1)      {:.6e}\n  KSI (min/max)    {:.6e}\n", ix.determinant,
                   ix.compliance_trace, ix.ksi);
  s += fmt::format("  symmetry error   {:.3e}   positive definite: {}\n", ix.symmetry_error,
                   ix.positive_definite ? "yes" : "no");
  s +=
      "limbs  k.s1        drive C [m/N]   link l/AE [m/N]  joints [m/N]    Ka [N/m]        Kc [N/m]        row scale\n";
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& l = r.limbs[i];
    s += fmt::format("  {}   {:+.6f}  {:+.6e}  {:.6e}     {:.6e}    {:.6e}    {:.6e}    {:+.6f}\n", i + 1,
                     l.actuator_projection, l.drive_compliance_m_per_n, l.link_axial_compliance_m_per_n,
                     l.joint_compliance_m_per_n, l.actuation_stiffness_n_per_m, l.constraint_stiffness_n_per_m,
                     l.actuation_row_scale);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    s += fmt::format("limb {} actuation share of K:\n", i + 1) + matrix_text(r.limbs[i].actuation_part);
    s += fmt::format("limb {} constraint share of K:\n", i + 1) + matrix_text(r.limbs[i].constraint_part);
  }
  return s;
}

nlohmann::json stiffness_json(const analytic::StiffnessResult& r, const analytic::StiffnessIndices& ix,
                              const analytic::ModelOptions& options) {
  const auto& k = r.stiffness;
  nlohmann::json units = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(analytic::entry_unit(k, i, j));
    units.push_back(row);
  }
  nlohmann::json limbs = nlohmann::json::array();
  for (const auto& l : r.limbs) {
    limbs.push_back({{"actuator_projection", l.actuator_projection},
                     {"drive_compliance_m_per_n", l.drive_compliance_m_per_n},
                     {"link_axial_compliance_m_per_n", l.link_axial_compliance_m_per_n},
                     {"joint_compliance_m_per_n", l.joint_compliance_m_per_n},
                     {"actuation_stiffness_n_per_m", l.actuation_stiffness_n_per_m},
                     {"constraint_stiffness_n_per_m", l.constraint_stiffness_n_per_m},
                     {"actuation_row_scale", l.actuation_row_scale},
                     {"actuation_part", matrix_json(l.actuation_part)},
                     {"constraint_part", matrix_json(l.constraint_part)}});
  }
  return {{"model", analytic::to_string(options.model)},
          {"reference_point", analytic::to_string(k.reference)},
          {"reference_point_m", {k.reference_point_m.x(), k.reference_point_m.y(), k.reference_point_m.z()}},
          {"frame", "O"},
          {"order", "x y z u v w (forces, moments; translations, rotations)"},
          {"homogenisation", analytic::to_string(k.homogenisation)},
          {"characteristic_length_m", k.characteristic_length_m},
          {"units_reading", analytic::to_string(k.units)},
          {"link_section", analytic::to_string(options.section)},
          {"actuation_combination", analytic::to_string(options.actuation_combination)},
          {"drive_compliance_sign", analytic::to_string(options.drive_compliance_sign)},
          {"actuation_row_scaling", analytic::to_string(options.actuation_row_scaling)},
          {"stiffness", matrix_json(k.k)},
          {"entry_units", units},
          {"indices",
           {{"diagonal", ix.diagonal},
            {"eigenvalues", ix.eigenvalues},
            {"determinant", ix.determinant},
            {"compliance_trace",
             std::isfinite(ix.compliance_trace) ? nlohmann::json(ix.compliance_trace) : nlohmann::json()},
            {"ksi", ix.ksi},
            {"symmetry_error", ix.symmetry_error},
            {"positive_definite", ix.positive_definite}}},
          {"limbs", limbs}};
}

std::string fit_text(const analytic::FitResult& f, const analytic::PrintedMatrix& target,
                     const analytic::PrintedComparison& stated, const geometry::PoseCoordinates& stated_pose) {
  const auto names = geometry::coordinate_names(f.pose.configuration);
  std::string s = fmt::format("target {} (scale {:g}, {} decimals; half unit {:g} N/m)\n", target.name, target.scale,
                              target.decimals, target.half_unit());
  s += fmt::format(
      "stated home   {} = {:.9g}, {} = {:.9g}, {} = {:.9g}: {} of 36 entries within half a unit (max {:.3f})\n",
      names[0], stated_pose.q[0], names[1], stated_pose.q[1], names[2], stated_pose.q[2], stated.entries_within,
      stated.max_abs_normalised);
  s += fmt::format("fitted pose   {} = {:.9g}, {} = {:.9g}, {} = {:.9g}\n", names[0], f.pose.q[0], names[1],
                   f.pose.q[1], names[2], f.pose.q[2]);
  s += fmt::format("              D0 (PrRS, PR(P)S) = ({:.6f}, {:.6f}) mm; strokes = ({:.6f}, {:.6f}, {:.6f}) mm\n",
                   f.mechanism.zero_stroke_position_prrs_m * 1e3, f.mechanism.zero_stroke_position_prps_m * 1e3,
                   f.strokes_m[0] * 1e3, f.strokes_m[1] * 1e3, f.strokes_m[2] * 1e3);
  s += fmt::format("              slider positions D = ({:.6f}, {:.6f}, {:.6f}) mm\n",
                   (f.strokes_m[0] + f.mechanism.zero_stroke_position_prrs_m) * 1e3,
                   (f.strokes_m[1] + f.mechanism.zero_stroke_position_prrs_m) * 1e3,
                   (f.strokes_m[2] + f.mechanism.zero_stroke_position_prps_m) * 1e3);
  s += fmt::format("fit           {} iterations, cost {:.6g}; {} of 36 entries within half a unit (max {:.3f})\n",
                   f.iterations, f.cost, f.comparison.entries_within, f.comparison.max_abs_normalised);
  s +=
      fmt::format("model / {} (printed units, x {:g}) and (model - printed) / half unit:\n", target.name, target.scale);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) s += fmt::format("{:>10.5f}", f.model(i, j) / target.scale);
    s += "   |";
    for (int j = 0; j < 6; ++j) {
      const double r = f.comparison.normalised(i, j);
      s += fmt::format("{:>9.2f}{}", r, std::abs(r) <= 1.0 + 1e-9 ? ' ' : '*');
    }
    s += '\n';
  }
  return s;
}

nlohmann::json fit_json(const analytic::FitResult& f, const analytic::PrintedMatrix& target,
                        const analytic::PrintedComparison& stated, const geometry::PoseCoordinates& stated_pose) {
  return {{"target", target.name},
          {"scale", target.scale},
          {"half_unit_n_per_m", target.half_unit()},
          {"stated_pose_q", stated_pose.q},
          {"stated_entries_within", stated.entries_within},
          {"stated_max_abs_normalised", stated.max_abs_normalised},
          {"fitted_pose_q", f.pose.q},
          {"coordinate_names", geometry::coordinate_names(f.pose.configuration)},
          {"zero_stroke_position_prrs_m", f.mechanism.zero_stroke_position_prrs_m},
          {"zero_stroke_position_prps_m", f.mechanism.zero_stroke_position_prps_m},
          {"strokes_m", f.strokes_m},
          {"iterations", f.iterations},
          {"cost", f.cost},
          {"entries_within", f.comparison.entries_within},
          {"max_abs_normalised", f.comparison.max_abs_normalised},
          {"model", matrix_json(f.model)},
          {"normalised_residual", matrix_json(f.comparison.normalised)}};
}

std::string claims_text(const std::vector<analytic::ClaimCheck>& claims) {
  std::string s;
  for (const auto& c : claims) {
    s += fmt::format("  [{}] {}: {} = {:.6g} (threshold {:g})\n", c.holds ? "holds" : "FAILS", c.claim, c.measure,
                     c.value, c.threshold);
  }
  return s;
}

nlohmann::json claims_json(const std::vector<analytic::ClaimCheck>& claims) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : claims) {
    out.push_back({{"claim", c.claim},
                   {"measure", c.measure},
                   {"value", c.value},
                   {"threshold", c.threshold},
                   {"holds", c.holds}});
  }
  return out;
}

void write_sweep_csv(const std::string& path, geometry::Configuration c, const analytic::ModelOptions& options,
                     const std::vector<analytic::SweepPoint>& points) {
  const auto names = geometry::coordinate_names(c);
  core::write_file_atomically(path, [&](std::ostream& out) {
    out << fmt::format(
        "# pkmfem analytic sweep, configuration {}, model {}, reference point {}, homogenisation {} (a)\n",
        geometry::to_string(c), analytic::to_string(options.model), analytic::to_string(options.reference_point),
        analytic::to_string(options.homogenisation));
    out << fmt::format("i1,i2,{},{},{},feasible,kx,ky,kz,ku,kv,kw\n", names[0], names[1], names[2]);
    for (const auto& p : points) {
      out << fmt::format("{},{},{:.17g},{:.17g},{:.17g},{}", p.i1, p.i2, p.pose.q[0], p.pose.q[1], p.pose.q[2],
                         p.feasible ? 1 : 0);
      for (double d : p.diagonal) out << fmt::format(",{:.17g}", d);
      out << '\n';
    }
  });
}

}  // namespace pkm::postproc
