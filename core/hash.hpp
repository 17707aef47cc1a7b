#pragma once
// FNV-1a, 64 bits: the content hash of case files, studies and store keys. Not
// cryptographic: it tells inputs apart, it does not authenticate them.
#include <cstdint>
#include <string>
#include <string_view>

namespace pkm::core {

inline constexpr std::uint64_t kFnv1a64OffsetBasis = 14695981039346656037ULL;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ULL;

/// FNV-1a-64 of `bytes`, continuing from `seed` (the offset basis starts a new hash, the
/// previous value continues one over several pieces).
[[nodiscard]] constexpr std::uint64_t fnv1a64(std::string_view bytes,
                                              std::uint64_t seed = kFnv1a64OffsetBasis) noexcept {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1a64Prime;
  }
  return h;
}

/// The hash as 16 lower-case hex digits.
[[nodiscard]] std::string hex64(std::uint64_t value);

}  // namespace pkm::core
