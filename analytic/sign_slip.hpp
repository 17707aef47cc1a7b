#pragma once
// The sign-slip hypothesis for the printed K30 (docs/analytic.md, "K30"): a diagnostic, not
// a model option. It builds a leg state that no rigid platform can take, to test whether
// the printed entries that a rigid platform cannot give are a sign slip in the paper.
#include "geometry/pose.hpp"

namespace pkm::analytic {

/// The state `s` with the PrRS limbs (1 and 2) mirrored across the plane y = 0 of frame O:
/// Si.y -> -Si.y and ki.y -> -ki.y for i = 1, 2 (Bi, s1i and s2i = Z lie in that plane and
/// are unchanged); limb 3 and the platform centre are kept. In configuration III this flips
/// exactly the limb-1/2 moment arms y of Si, which enter K16 (actuation), K34 (constraint)
/// and K12, K45 (which cancel between the two limbs). The S-joint triangle is then no longer
/// of side a: the result is not a rigid platform.
[[nodiscard]] geometry::LegState mirror_prrs_limbs_across_xz(const geometry::LegState& s) noexcept;

}  // namespace pkm::analytic
