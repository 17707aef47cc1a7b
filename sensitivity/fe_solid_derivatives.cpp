#include "sensitivity/fe_solid_derivatives.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fem/solid_energy.hpp"
#include "fem/superelement.hpp"
#include "sensitivity/condensed_body.hpp"
#include "sensitivity/detail/per_body_cache.hpp"
#include "sensitivity/detail/spring_terms.hpp"

namespace pkm::sensitivity {

namespace {

// A superelement's derivatives in its body frame (boundary DOFs squared): dS/dE and dS/d nu,
// Phi^T (dK/dp) Phi, Phi the body's interior fields of unit boundary motions (recovered); and
// the shape derivatives dS/dD, dS/dd and dS/dL.
struct BodyDerivatives {
  Eigen::MatrixXd youngs, poisson;
  LinkBodyShapeDerivatives shape;
  mesh::FaceCoupling faces;
};

[[noreturn]] void not_a_link_body(const fem::Superelement& body, const std::string& what) {
  throw core::Error(core::ErrorKind::internal, fmt::format("FE sensitivity: superelement {} {}", body.name, what));
}

// The body's interior model (nodes, materials, solids; no couplings) and its static modes.
struct BodyFields {
  fem::Model model;
  Eigen::MatrixXd phi;
};

BodyFields body_fields(const fem::Superelement& body) {
  BodyFields out{condensed_body_model(body), {}};
  out.phi = fem::recover_interior(body, Eigen::MatrixXd::Identity(body.num_boundary_dofs(), body.num_boundary_dofs()));
  return out;
}

// The link body's two end faces: the tube nodes at x = 0 and at x = L, each coupled to the
// boundary node there (found by position, with the mesher's own rule).
std::vector<RigidFace> link_faces(const fem::Superelement& body, const fem::Model& m) {
  const double length = (body.boundary_positions[1] - body.boundary_positions[0]).norm();
  std::vector<RigidFace> faces(2);
  for (std::size_t face = 0; face < 2; ++face) {
    const double xf = body.boundary_positions[face].x();
    faces[face].reference = body.boundary_model_nodes[face];
    for (std::size_t n = 0; n < m.nodes().size(); ++n) {
      const fem::Node& node = m.nodes()[n];
      if (node.num_dofs == 3 && std::abs(node.position.x() - xf) < 1e-9 * length)
        faces[face].nodes.push_back(static_cast<fem::NodeId>(n));
    }
  }
  return faces;
}

LinkBodyShapeDerivatives body_shape_derivatives(const fem::Superelement& body, const BodyFields& b,
                                                double outer_diameter_m, double inner_diameter_m,
                                                mesh::FaceCoupling faces) {
  if (body.boundary_positions.size() != 2 || body.boundary_num_dofs != std::vector<int>{6, 6} ||
      body.boundary_positions[0].norm() != 0.0 || body.boundary_positions[1].tail<2>().norm() != 0.0 ||
      !(body.boundary_positions[1].x() > 0.0)) {
    not_a_link_body(body, "is not a link body (two 6-DOF nodes at x = 0 and x = L on the axis)");
  }
  const double ro = 0.5 * outer_diameter_m, ri = 0.5 * inner_diameter_m;
  const double length = body.boundary_positions[1].x();
  // The tube's radii are the inputs': its nodes reach ro and no node lies outside it.
  double r_max = 0.0;
  for (const fem::Node& n : b.model.nodes())
    if (n.num_dofs == 3) r_max = std::max(r_max, n.position.tail<2>().norm());
  if (std::abs(r_max - ro) > 1e-6 * ro) {
    not_a_link_body(body, fmt::format("reaches r = {} m, not the inputs' outer radius {} m", r_max, ro));
  }
  // And its bore is the inputs': nodes lie on r = ri (the vertices of the bore's faces).
  if (ri > 0.0) {
    bool on_bore = false;
    for (const fem::Node& n : b.model.nodes())
      on_bore = on_bore || (n.num_dofs == 3 && std::abs(n.position.tail<2>().norm() - ri) <= 1e-6 * ri);
    if (!on_bore) not_a_link_body(body, fmt::format("has no node on the inputs' inner radius {} m", ri));
  }
  const std::size_t nodes = b.model.nodes().size();
  std::vector<fem::Vec3> v_outer(nodes, fem::Vec3::Zero()), v_inner = v_outer, v_length = v_outer;
  for (std::size_t n = 0; n < nodes; ++n) {
    const fem::Vec3& x = b.model.nodes()[n].position;
    v_length[n] = fem::Vec3(x.x() / length, 0.0, 0.0);  // x' = x L'/L: the tip face and node move by dL
    const double r = x.tail<2>().norm();
    if (b.model.nodes()[n].num_dofs != 3 || r == 0.0) continue;  // the references (on the axis) stay
    const fem::Vec3 er(0.0, x.y() / r, x.z() / r);
    const double xi = (r - ri) / (ro - ri);
    v_outer[n] = 0.5 * xi * er;
    v_inner[n] = 0.5 * (1.0 - xi) * er;
  }
  const fem::DofMap dofs(b.model);
  const std::vector<RigidFace> faces_of_body = link_faces(body, b.model);
  // Rigid faces: the coupling forces' term; distributing faces: the RBE3 map's (its lever arms
  // about the face's centroid and its polar tensor change with the section).
  std::vector<DistributingFace> distributing;
  Eigen::MatrixXd forces;
  if (faces == mesh::FaceCoupling::rigid) {
    forces = fem::solid_nodal_forces(b.model, dofs, b.phi);
  } else {
    for (std::size_t face = 0; face < faces_of_body.size(); ++face)
      distributing.push_back(
          {faces_of_body[face].reference, faces_of_body[face].nodes, static_cast<Eigen::Index>(6 * face)});
  }
  const auto shape_derivative = [&](std::span<const fem::Vec3> v) {
    if (faces == mesh::FaceCoupling::rigid)
      return condensed_shape_derivative(b.model, dofs, b.phi, forces, faces_of_body, v);
    return Eigen::MatrixXd(condensed_shape_derivative(b.model, dofs, b.phi, forces, {}, v) +
                           distributing_faces_shape_derivative(b.model, dofs, b.phi, body.stiffness, distributing, v));
  };
  LinkBodyShapeDerivatives out;
  // The lengthening moves each face with its reference (v_n = v_ref on the face): no coupling
  // term, for either coupling.
  out.length = shape_derivative(v_length);
  out.outer = shape_derivative(v_outer);
  // A solid rod: a hole of diameter d removes material at the rate pi d / 2, zero at d = 0
  // (the beam leg's dA/dd and dI/dd are zero there too); the map above cannot grow it.
  out.inner = ri > 0.0 ? shape_derivative(v_inner) : Eigen::MatrixXd::Zero(out.length.rows(), out.length.cols());
  return out;
}

BodyDerivatives condensed_body_derivatives(const fem::Superelement& body, double outer_diameter_m,
                                           double inner_diameter_m, mesh::FaceCoupling faces) {
  const BodyFields b = body_fields(body);
  const fem::DofMap dofs(b.model);
  const auto d = fem::solid_material_derivatives(b.model, dofs, b.phi);
  return {d.youngs, d.poisson, body_shape_derivatives(body, b, outer_diameter_m, inner_diameter_m, faces), faces};
}

// The body derivatives of each link body, for one tube and coupling.
struct LinkBodyKey {
  double outer_diameter_m, inner_diameter_m;
  mesh::FaceCoupling faces;
  bool operator==(const LinkBodyKey&) const = default;
};

std::shared_ptr<const BodyDerivatives> body_derivatives(const std::shared_ptr<const fem::Superelement>& body,
                                                        double outer_diameter_m, double inner_diameter_m,
                                                        mesh::FaceCoupling faces) {
  static detail::PerBodyCache<LinkBodyKey, BodyDerivatives> cache;
  return cache.get(body, {outer_diameter_m, inner_diameter_m, faces},
                   [&] { return condensed_body_derivatives(*body, outer_diameter_m, inner_diameter_m, faces); });
}

void check_material(const fem::Superelement& body, const InputValues& inputs) {
  const double e = inputs.physical.youngs_modulus_pa, nu = inputs.poisson_ratio;
  for (const auto& mat : body.model_materials) {
    if (std::abs(mat.youngs_modulus_pa - e) > 1e-12 * e || std::abs(mat.poisson_ratio - nu) > 1e-12 * std::abs(nu)) {
      throw core::Error(core::ErrorKind::internal,
                        fmt::format("FE sensitivity: a link solid of E = {} Pa, nu = {} in a leg built from E = {} Pa, "
                                    "nu = {}",
                                    mat.youngs_modulus_pa, mat.poisson_ratio, e, nu));
    }
  }
}

void require_superelement_leg(const mesh::LegFeModel& leg) {
  if (!leg.model.beams().empty() || !leg.model.solids().empty()) {
    throw core::Error(core::ErrorKind::internal,
                      "FE sensitivity: the reduced solid leg's adjoint takes a leg whose links are superelements (no "
                      "beams, no solids)");
  }
}

}  // namespace

LinkBodyShapeDerivatives link_body_shape_derivatives(const fem::Superelement& body, double outer_diameter_m,
                                                     double inner_diameter_m, mesh::FaceCoupling faces) {
  return body_shape_derivatives(body, body_fields(body), outer_diameter_m, inner_diameter_m, faces);
}

FeSolidReducedDerivatives fe_solid_reduced_stiffness_derivatives(const mesh::LegFeModel& leg,
                                                                 const fem::StaticSolution& unit_loads,
                                                                 const fem::Condensation& condensed,
                                                                 const InputValues& inputs, mesh::FaceCoupling faces) {
  require_superelement_leg(leg);
  const fem::DofMap dofs(leg.model);
  std::array<core::Matrix6, kInputCount> g;  // U^T dK/dp U
  for (auto& x : g) x.setZero();
  detail::add_spring_terms(leg, dofs, unit_loads.displacements, inputs.physical, g);
  const Eigen::MatrixXd& u = unit_loads.displacements;
  FeSolidReducedDerivatives out;
  out.k = condensed.stiffness;
  // Superelement links: U_b^T dS U_b, the body's dS condensed once, U_b turned into its frame.
  for (const fem::SuperelementInstance& inst : leg.model.superelements()) {
    check_material(*inst.body, inputs);
    const Eigen::MatrixXd ub_body = fem::boundary_motion_in_body_frame(inst, dofs, u);
    const auto d = body_derivatives(inst.body, inputs.physical.link_outer_diameter_m,
                                    inputs.physical.link_inner_diameter_m, faces);
    g[slot(Input::youngs_modulus)] += ub_body.transpose() * d->youngs * ub_body;
    g[slot(Input::poisson_ratio)] += ub_body.transpose() * d->poisson * ub_body;
    g[slot(Input::link_outer_diameter)] += ub_body.transpose() * d->shape.outer * ub_body;
    g[slot(Input::link_inner_diameter)] += ub_body.transpose() * d->shape.inner * ub_body;
    const core::Matrix6 lengthening = ub_body.transpose() * d->shape.length * ub_body;
    out.lengthening.push_back(out.k * (0.5 * (lengthening + lengthening.transpose())) * out.k);
  }

  for (std::size_t k = 0; k < g.size(); ++k) {
    const core::Matrix6 gs = 0.5 * (g[k] + g[k].transpose());
    out.dk[k] = out.k * gs * out.k;
    if (is_geometric(static_cast<Input>(k))) out.dk[k].setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace pkm::sensitivity
