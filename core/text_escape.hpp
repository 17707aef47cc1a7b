#pragma once
// Escaping text for the formats pkmfem writes by hand.
#include <string>
#include <string_view>

namespace pkm::core {

/// Text for HTML element content and double-quoted attributes: & < > " become entities.
[[nodiscard]] std::string html_escape(std::string_view text);

}  // namespace pkm::core
