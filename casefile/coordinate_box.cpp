#include "casefile/detail/sections.hpp"

#include <fmt/format.h>
#include <string>

#include "casefile/case_error.hpp"
#include "core/units.hpp"

namespace pkm::casefile {

std::array<const char*, 3> coordinate_keys(geometry::Configuration c) noexcept {
  return c == geometry::Configuration::I ? std::array<const char*, 3>{"alpha", "beta", "zc"}
                                         : std::array<const char*, 3>{"alpha_prime", "gamma", "yc"};
}

std::optional<geometry::CoordinateBox> parse_coordinate_box(TableReader& r, geometry::Configuration c) {
  constexpr double kPi = core::kPi;
  const auto names = coordinate_keys(c);
  std::array<std::string, 3> keys;
  for (std::size_t i = 0; i < 3; ++i) keys[i] = std::string(names[i]) + (i < 2 ? "_range_deg" : "_range_mm");
  bool any = false;
  geometry::CoordinateBox box{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (auto v = r.optional_numbers(keys[i], 2)) {
      any = true;
      if (!((*v)[0] <= (*v)[1])) {
        throw CaseError(fmt::format("{}: range [{}, {}] must have min <= max", r.where(keys[i]), (*v)[0], (*v)[1]));
      }
      const double scale = i < 2 ? kPi / 180.0 : 1e-3;
      box[i] = {(*v)[0] * scale, (*v)[1] * scale};
    }
  }
  if (!any) return std::nullopt;
  for (const auto& k : keys) {
    if (!r.has(k)) throw CaseError(fmt::format("{}: missing (give all three ranges or none)", r.where(k)));
  }
  return box;
}

}  // namespace pkm::casefile
