#pragma once
// One step of a contact model loaded along a fixed unit direction d: the point of its
// load-deflection curve. The joint extraction computes it (joints::ContactLoadStep adds the
// solver's figures), the joint stiffness file stores it, the joints command prints it.
#include <cstddef>

namespace pkm::fem {

/// The curve's point at one load. With F the load along d and k the stabilising spring's share
/// k delta of it (in parallel with the contact, subtracted), delta = d . u of the loaded node:
/// secant = (F - k delta) / delta from the unloaded state; tangent = the same difference
/// quotient between this step and the one before (the first step: the secant).
struct LoadDeflectionPoint {
  double load_n = 0.0;
  double deflection_m = 0.0;
  double secant_n_per_m = 0.0;
  double tangent_n_per_m = 0.0;
  std::size_t active_nodes = 0;    ///< paired slave nodes in contact
  int iterations = 0;              ///< active-set iterations (linear solves) of the step
  double max_penetration_m = 0.0;  ///< the largest penetration of an active node
};

}  // namespace pkm::fem
