#pragma once
// The poses of a study: every pose set of [study] expanded into concrete pose coordinates,
// each with the key that identifies its result in the results store.
#include <cstdint>
#include <string>
#include <vector>

#include "casefile/case_file.hpp"
#include "core/hash.hpp"

namespace pkm::batch {

/// One pose of a study.
struct StudyPose {
  std::size_t set = 0;    ///< index into casefile::StudySpec::pose_sets
  std::size_t index = 0;  ///< position within its set (row-major i1 outer for grids)
  int i1 = -1, i2 = -1;   ///< grid indices (subworkspace only; -1 otherwise)
  geometry::PoseCoordinates pose;
  std::string key;  ///< pose_key(content_hash, pose)
};

/// The store key of a pose: 16 hex digits of FNV-1a-64 over the case's content hash, the
/// configuration and the exact bit patterns of q. Equal poses of one case share a key.
[[nodiscard]] std::string pose_key(std::uint64_t content_hash, const geometry::PoseCoordinates& pose);

using core::hex64;  // 16 lower-case hex digits: the form of every hash in a store

/// Expands c.study's pose sets in order (see casefile::PoseSet). Throws casefile::CaseError when the case has
/// no [study], when a random set cannot find `count` feasible poses in 10^8 draws, or when a
/// boundary set's home pose is itself infeasible. Deterministic.
[[nodiscard]] std::vector<StudyPose> study_poses(const casefile::CaseFile& c);

}  // namespace pkm::batch
