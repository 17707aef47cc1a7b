#pragma once
// The solid leg with its links condensed: each link body (mesh/link_body.hpp) is meshed and
// condensed once onto its two end nodes (mesh/superelement_cache.hpp) and placed at the pose
// by the same rigid motion build_leg_solid_model gives its mesh (tube frame: x along k_i from
// B_i, y along the R axis s2_i). Actuators, joints, joint springs and the platform are those of
// the beam and solid models (add_limb_around_link). Static condensation is exact in linear
// elasticity, so this model has the solid leg's stiffness (same meshes, same couplings) with a
// few dozen DOFs per pose.
#include <cstddef>
#include <functional>
#include <memory>

#include "fem/model.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/leg_solid_model.hpp"
#include "mesh/link_body.hpp"
#include "mesh/superelement_cache.hpp"

namespace pkm::mesh {

/// Builds the reduced solid leg at `state`; link bodies come from `cache` (built on first
/// use, with Gmsh). Throws what validate(), the cache and the model builders throw.
[[nodiscard]] LegFeModel build_leg_reduced_model(const geometry::LegState& state, const LegFeProperties& properties,
                                                 const LegSolidOptions& options, SuperelementCache& cache);

/// The superelement that limb `limb`'s link takes, for its link body `body`.
using LinkBodySource = std::function<std::shared_ptr<const fem::Superelement>(std::size_t limb, const LinkBody& body)>;

/// The same, the link bodies from `body_of` (a sensitivity places bodies it derived itself).
[[nodiscard]] LegFeModel build_leg_reduced_model(const geometry::LegState& state, const LegFeProperties& properties,
                                                 const LegSolidOptions& options, const LinkBodySource& body_of);

}  // namespace pkm::mesh
