#include "sensitivity/detail/spring_terms.hpp"

#include <fmt/format.h>

#include <string>
#include <string_view>

#include "core/error.hpp"
#include "fem/spring6.hpp"
#include "sensitivity/detail/element_rows.hpp"

namespace pkm::sensitivity::detail {

namespace {

using Gradient = std::array<double, kInputCount>;

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// d ln k / dp of a spring of the part `name`: the drive 1/C, Ksp or Krp. With the joints as
// the joint solids' matrices (bonded_solids, contact_tangent_solids), a joint's spring depends on none of
// these inputs (Ksp and Krp do not enter): the solids' own dimensions and materials are joint_matrix_terms'.
Gradient spring_log_gradient(const std::string& name, const analytic::PhysicalParameters& p,
                             mesh::JointRepresentation joints) {
  Gradient g{};
  const bool joint = ends_with(name, "_s_joint") || ends_with(name, "_r_joint");
  if (joint && mesh::uses_joint_matrices(joints)) return g;
  if (ends_with(name, "_drive")) {  // k = 2 Ksm / (mu_c ds p)
    g[slot(Input::screw_friction_coefficient)] = -1.0 / p.screw_friction_coefficient;
    g[slot(Input::screw_pitch_diameter)] = -1.0 / p.screw_pitch_diameter_m;
    g[slot(Input::screw_lead)] = -1.0 / p.screw_lead_m;
    g[slot(Input::servo_torsional_stiffness)] = 1.0 / p.servo_torsional_stiffness_n_m_per_rad;
  } else if (ends_with(name, "_s_joint")) {
    g[slot(Input::s_joint_stiffness)] = 1.0 / p.s_joint_stiffness_n_per_m;
  } else if (ends_with(name, "_r_joint")) {
    g[slot(Input::r_joint_stiffness)] = 1.0 / p.r_joint_stiffness_n_per_m;
  } else {
    throw core::Error(
        core::ErrorKind::internal,
        fmt::format("FE sensitivity: a spring of part \"{}\" has no known dependence on the inputs", name));
  }
  return g;
}

// U_e^T K_e U_e of spring s with the local stiffness `local` in its place.
core::Matrix6 spring_term(const fem::SpringElement& sp, const fem::DofMap& dofs, const Eigen::MatrixXd& u,
                          const core::Matrix6& local) {
  if (sp.b == fem::SpringElement::kGround) {
    std::array<std::int64_t, 6> d{};
    for (int c = 0; c < 6; ++c) d[static_cast<std::size_t>(c)] = dofs.dof(sp.a, c);
    const auto ue = element_rows(u, d);
    return ue.transpose() * fem::spring_ground_stiffness(local, sp.frame) * ue;
  }
  std::array<std::int64_t, 12> d{};
  for (int c = 0; c < 6; ++c) {
    d[static_cast<std::size_t>(c)] = dofs.dof(sp.a, c);
    d[static_cast<std::size_t>(6 + c)] = dofs.dof(sp.b, c);
  }
  const auto ue = element_rows(u, d);
  return ue.transpose() * fem::spring_pair_stiffness(local, sp.frame) * ue;
}

}  // namespace

void add_spring_terms(const mesh::LegFeModel& leg, const fem::DofMap& dofs, const Eigen::MatrixXd& u,
                      const analytic::PhysicalParameters& p, std::array<core::Matrix6, kInputCount>& g) {
  const fem::Model& m = leg.model;
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    const fem::SpringElement& sp = m.springs()[s];
    const Gradient gl =
        spring_log_gradient(leg.part_names.at(static_cast<std::size_t>(leg.spring_part.at(s))), p, leg.joints);
    const core::Matrix6 q = spring_term(sp, dofs, u, sp.local_stiffness);  // U_e^T K_e U_e
    for (std::size_t k = 0; k < gl.size(); ++k) {
      if (gl[k] != 0.0) g[k] += gl[k] * q;
    }
  }
}

std::vector<core::Matrix6> joint_matrix_terms(const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                                              const Eigen::MatrixXd& u, mesh::JointType type,
                                              std::span<const core::Matrix6> dkj) {
  if (!mesh::uses_joint_matrices(leg.joints))
    throw core::Error(core::ErrorKind::internal, "FE sensitivity: the leg's joints are not the joint solids' matrices");
  const std::string_view suffix = type == mesh::JointType::spherical ? "_s_joint" : "_r_joint";
  std::vector<core::Matrix6> g(dkj.size(), core::Matrix6::Zero());
  const fem::Model& m = leg.model;
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    if (!ends_with(leg.part_names.at(static_cast<std::size_t>(leg.spring_part.at(s))), suffix)) continue;
    // U_e^T spring_pair_stiffness(k, Q) U_e = delta^T k delta, delta = P^T (U_b - U_a) the
    // relative motion in the joint frame (P = diag(Q, Q)): formed once for every d K_j/dp.
    const fem::SpringElement& sp = m.springs()[s];
    const auto rows = [&](fem::NodeId n) {
      std::array<std::int64_t, 6> d{};
      for (int c = 0; c < 6; ++c) d[static_cast<std::size_t>(c)] = dofs.dof(n, c);
      return Eigen::MatrixXd(element_rows(u, d));
    };
    Eigen::MatrixXd relative = rows(sp.a);
    relative =
        sp.b == fem::SpringElement::kGround ? Eigen::MatrixXd(-relative) : Eigen::MatrixXd(rows(sp.b) - relative);
    core::Matrix6 p = core::Matrix6::Zero();
    p.topLeftCorner<3, 3>() = sp.frame;
    p.bottomRightCorner<3, 3>() = sp.frame;
    const core::Matrix6 delta = p.transpose() * relative;
    for (std::size_t k = 0; k < dkj.size(); ++k) g[k] += delta.transpose() * dkj[k] * delta;
  }
  return g;
}

}  // namespace pkm::sensitivity::detail
