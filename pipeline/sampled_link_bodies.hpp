#pragma once
// The link bodies of a Monte Carlo sample whose spread changes them (E, nu, D, d, a link length:
// sensitivity::changes_link_bodies): condensed for the sample and kept with their boundary
// stiffness only. A sample's leg needs only that 12 x 12; the superelement store's bodies also
// keep their interior recovery (about 7 MB a body at the default 1.5 mm tet10), which a few
// hundred samples would pile up in memory and in the store's folder.
#include <memory>

#include "fem/superelement.hpp"
#include "mesh/link_body.hpp"

namespace pkm::pipeline {

/// The body condensed (mesh::condense_link_body) without its recovery: the boundary positions,
/// DOF counts, stiffness, anchor and loaded DOFs of the full superelement, nothing of its
/// interior. Kept in memory for the process, each body condensed once (threads wait for the
/// one that condenses it); one line per body on stderr. Throws what condensing throws, and the
/// same again for that body later in the process.
[[nodiscard]] std::shared_ptr<const fem::Superelement> sampled_link_superelement(const mesh::LinkBody& body);

}  // namespace pkm::pipeline
