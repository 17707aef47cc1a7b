#include "sensitivity/fe_solid_derivatives.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <span>

#include "core/error.hpp"
#include "fem/solid_energy.hpp"
#include "fem/superelement.hpp"
#include "sensitivity/detail/spring_terms.hpp"

namespace pkm::sensitivity {

namespace {

// A superelement's dS/dE and dS/d nu in its body frame (boundary DOFs squared):
// Phi^T (dK/dp) Phi, Phi the body's interior fields of unit boundary motions (recovered).
struct BodyDerivatives {
  Eigen::MatrixXd youngs, poisson;
};

BodyDerivatives condensed_material_derivatives(const fem::Superelement& body) {
  if (body.model_solids.empty()) {
    throw core::Error(core::ErrorKind::internal,
                      fmt::format("FE sensitivity: superelement {} carries no interior model", body.name));
  }
  fem::Model m;
  for (std::size_t n = 0; n < body.model_positions.size(); ++n)
    (void)m.add_node(body.model_positions[n], body.model_num_dofs[n]);
  for (const auto& mat : body.model_materials) (void)m.add_solid_material(mat);
  for (const fem::SolidElement& e : body.model_solids)
    (void)m.add_solid(e.type, e.material,
                      std::span<const fem::NodeId>(e.nodes.data(), static_cast<std::size_t>(fem::num_nodes(e.type))));
  const Eigen::MatrixXd phi =
      fem::recover_interior(body, Eigen::MatrixXd::Identity(body.num_boundary_dofs(), body.num_boundary_dofs()));
  const auto d = fem::solid_material_derivatives(m, fem::DofMap(m), phi);
  return {d.youngs, d.poisson};
}

// Once per body: a batch's poses share the superelements of the store. The first pose
// condenses under the lock (a few tenths of a second per body), so that threads that reach the
// same body at once condense it once.
std::shared_ptr<const BodyDerivatives> body_derivatives(const std::shared_ptr<const fem::Superelement>& body) {
  static std::mutex mutex;
  static std::map<const fem::Superelement*,
                  std::pair<std::weak_ptr<const fem::Superelement>, std::shared_ptr<const BodyDerivatives>>>
      cache;
  const std::lock_guard lock(mutex);
  const auto it = cache.find(body.get());
  if (it != cache.end() && it->second.first.lock() == body) return it->second.second;
  auto d = std::make_shared<const BodyDerivatives>(condensed_material_derivatives(*body));
  std::erase_if(cache, [](const auto& entry) { return entry.second.first.expired(); });
  cache[body.get()] = {body, d};
  return d;
}

}  // namespace

bool solid_leg_differentiates(Input input) noexcept {
  return !is_geometric(input) && input != Input::link_outer_diameter && input != Input::link_inner_diameter;
}

std::array<bool, kInputCount> solid_leg_differentiated() noexcept {
  std::array<bool, kInputCount> out{};
  for (int k = 0; k < kInputCount; ++k)
    out[static_cast<std::size_t>(k)] = solid_leg_differentiates(static_cast<Input>(k));
  return out;
}

FeStiffnessDerivatives fe_solid_reduced_stiffness_derivatives(const mesh::LegFeModel& leg,
                                                              const fem::StaticSolution& unit_loads,
                                                              const fem::Condensation& condensed,
                                                              const InputValues& inputs) {
  if (!leg.model.beams().empty() || !leg.model.solids().empty()) {
    throw core::Error(core::ErrorKind::internal,
                      "FE sensitivity: the reduced solid leg's adjoint takes a leg whose links are superelements (no "
                      "beams, no solids)");
  }
  const fem::DofMap dofs(leg.model);
  std::array<core::Matrix6, kInputCount> g;  // U^T dK/dp U
  for (auto& x : g) x.setZero();
  detail::add_spring_terms(leg, dofs, unit_loads.displacements, inputs.physical, g);

  // The links' materials are the case's.
  const double e = inputs.physical.youngs_modulus_pa, nu = inputs.poisson_ratio;
  const auto check = [e, nu](const fem::IsotropicMaterial& mat) {
    if (std::abs(mat.youngs_modulus_pa - e) > 1e-12 * e || std::abs(mat.poisson_ratio - nu) > 1e-12 * std::abs(nu)) {
      throw core::Error(core::ErrorKind::internal,
                        fmt::format("FE sensitivity: a link solid of E = {} Pa, nu = {} in a leg built from E = {} Pa, "
                                    "nu = {}",
                                    mat.youngs_modulus_pa, mat.poisson_ratio, e, nu));
    }
  };
  const Eigen::MatrixXd& u = unit_loads.displacements;
  // Superelement links: U_b^T dS U_b, the body's dS condensed once, U_b turned into its frame.
  for (const fem::SuperelementInstance& inst : leg.model.superelements()) {
    for (const auto& mat : inst.body->model_materials) check(mat);
    const Eigen::MatrixXd ub_body = fem::boundary_motion_in_body_frame(inst, dofs, u);
    const auto d = body_derivatives(inst.body);
    g[slot(Input::youngs_modulus)] += ub_body.transpose() * d->youngs * ub_body;
    g[slot(Input::poisson_ratio)] += ub_body.transpose() * d->poisson * ub_body;
  }

  FeStiffnessDerivatives out;
  out.k = condensed.stiffness;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const core::Matrix6 gs = 0.5 * (g[k] + g[k].transpose());
    out.dk[k] = out.k * gs * out.k;
    if (!solid_leg_differentiates(static_cast<Input>(k)))
      out.dk[k].setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace pkm::sensitivity
