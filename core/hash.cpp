#include "core/hash.hpp"

#include <fmt/core.h>

namespace pkm::core {

std::string hex64(std::uint64_t value) {
  return fmt::format("{:016x}", value);
}

}  // namespace pkm::core
