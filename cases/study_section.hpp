#pragma once
// Parsing of the [study] section (cases/study_spec.hpp) and the content hash of a case.
#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "cases/study_spec.hpp"

namespace pkm::cases {

/// Parses root["study"] (which must exist) of the document `root` from `file`, and sets
/// content_hash. Throws CaseError naming file:line, key and value of the first problem.
[[nodiscard]] StudySpec parse_study(const toml::table& root, const std::string& file);

/// FNV-1a, 64 bit, of `bytes` continuing from `seed` (the offset basis by default).
[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 14695981039346656037ULL) noexcept;

/// The hash described at StudySpec::content_hash.
[[nodiscard]] std::uint64_t case_content_hash(const toml::table& root);

}  // namespace pkm::cases
