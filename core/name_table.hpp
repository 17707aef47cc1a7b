#pragma once
// An enum's names as one table: each enumerator with the name case files, the command line
// and reports use for it. The lookups are linear (the tables have a few entries).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pkm::core {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

/// The name of `v`; "?" for a value the table lacks (every enumerator should be in it).
template <class E, std::size_t N>
[[nodiscard]] const char* name_in(const NameTable<E, N>& t, E v) noexcept {
  for (const auto& [e, n] : t)
    if (e == v) return n;
  return "?";
}

/// The enumerator named `s`; none for another name.
template <class E, std::size_t N>
[[nodiscard]] std::optional<E> find_in(const NameTable<E, N>& t, std::string_view s) noexcept {
  for (const auto& [e, n] : t)
    if (s == n) return e;
  return std::nullopt;
}

/// Every name, in the table's order (for messages and case-file validation).
template <class E, std::size_t N>
[[nodiscard]] std::vector<std::string> names_in(const NameTable<E, N>& t) {
  std::vector<std::string> out;
  for (const auto& [e, n] : t) out.emplace_back(n);
  return out;
}

}  // namespace pkm::core
