#pragma once
// The process's superelement cache (mesh/superelement_cache.hpp) for the solid_reduced leg:
// one per process, so that every pose, thread and command of the process shares the built
// link bodies; its folder is shared with other processes (MPI ranks, reruns).
//
// Folder, in order: use_superelement_folder() (the CLI's --superelement-cache); the environment
// variable PKMFEM_SUPERELEMENT_CACHE (empty: memory only); $XDG_CACHE_HOME/pkmfem/superelements;
// $HOME/.cache/pkmfem/superelements; memory only.
#include <string>

#include "mesh/superelement_cache.hpp"

namespace pkm::pipeline {

/// The folder the rules above give when use_superelement_folder() was not called.
[[nodiscard]] std::string default_superelement_folder();

/// Chooses the folder ("" = memory only) before the cache's first use; throws core::Error
/// (internal) once the cache exists with another folder.
void use_superelement_folder(const std::string& folder);

/// The cache, created on first use; its log lines go to stderr.
[[nodiscard]] mesh::SuperelementCache& superelement_cache();

}  // namespace pkm::pipeline
