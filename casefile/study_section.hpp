#pragma once
// Parsing of the [study] section (casefile/study_spec.hpp) and the content hash of a case.
#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "casefile/study_spec.hpp"

namespace pkm::casefile {

/// Parses root["study"] (which must exist) of the document `root` from `file`, and sets
/// content_hash. Throws CaseError naming file:line, key and value of the first problem.
[[nodiscard]] StudySpec parse_study(const toml::table& root, const std::string& file);

/// The hash described at StudySpec::content_hash.
[[nodiscard]] std::uint64_t case_content_hash(const toml::table& root);

}  // namespace pkm::casefile
