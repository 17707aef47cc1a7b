#pragma once
// The joints' matrices kept once computed, where only their 6 x 6 stiffnesses are wanted: the
// contact tangents (joints/contact_tangent.hpp), and the bonded joints of a Monte Carlo sample of
// the joint solids' inputs (condensed, their superelements not kept). In memory for the process,
// and in the superelement folder (pipeline/superelement_store.hpp) for other processes, MPI ranks
// and reruns, as "<folder>/<kind's file prefix>-<FNV-1a-64 of the key>.txt": the kind's header
// line ("pkmfem contact tangents 1", "pkmfem bonded joint matrices 1"), the key, then the S and
// the R matrices, 36 entries each, row by row, 17 significant digits. A file whose first line or
// key differs, or that does not hold 72 finite numbers, is recomputed and replaced; a folder that
// cannot be written is said on stderr and the matrices stay in memory. Processes that meet a
// missing file at once wait on its lock ("<file>.lock", core/file_lock.hpp): one computes and
// writes it, the others read it.
#include <functional>
#include <string>
#include <utility>

#include "core/matrix6.hpp"

namespace pkm::pipeline {

/// The S and the R joint's matrices.
using JointMatrixPair = std::pair<core::Matrix6, core::Matrix6>;

enum class JointMatrixKind {
  contact_tangents,  ///< the contact tangents of contact_tangent_solids
  bonded_joints,     ///< a bonded joint pair condensed for its matrices only
};

/// The pair of `kind` for `key`: from memory, else from the folder, else `compute()`. Its
/// exceptions pass through, and a key that threw throws the same again when asked for in this
/// process (nothing is written). Thread-safe: one thread computes a key, the others wait.
[[nodiscard]] JointMatrixPair cached_joint_matrices(JointMatrixKind kind, const std::string& key,
                                                    const std::function<JointMatrixPair()>& compute);

}  // namespace pkm::pipeline
