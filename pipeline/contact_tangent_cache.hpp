#pragma once
// The joints' contact tangents (joints/contact_tangent.hpp) kept once computed: in memory for
// the process, and in the superelement folder (pipeline/superelement_store.hpp) for other
// processes, MPI ranks and reruns, as "<folder>/contact-tangents-<FNV-1a-64 of the key>.txt":
// the line "pkmfem contact tangents 1", the key, then the S and the R matrices, 36 entries each,
// row by row, 17 significant digits. A file whose first line or key differs, or that does not
// hold 72 finite numbers, is recomputed and replaced; a folder that cannot be written is said on
// stderr and the tangents stay in memory. Processes that meet a missing file at once each compute
// it (the same numbers) and replace it atomically.
#include <functional>
#include <string>
#include <utility>

#include "core/matrix6.hpp"

namespace pkm::pipeline {

/// The S and the R joint's matrices.
using JointMatrixPair = std::pair<core::Matrix6, core::Matrix6>;

/// The pair for `key`: from memory, else from the folder, else `compute()` (its exceptions pass
/// through and nothing is kept). Thread-safe: one thread computes a key, the others wait.
[[nodiscard]] JointMatrixPair cached_contact_tangents(const std::string& key,
                                                      const std::function<JointMatrixPair()>& compute);

}  // namespace pkm::pipeline
