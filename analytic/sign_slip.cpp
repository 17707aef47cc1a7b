#include "analytic/sign_slip.hpp"

namespace pkm::analytic {

geometry::LegState mirror_prrs_limbs_across_xz(const geometry::LegState& s) noexcept {
  geometry::LegState out = s;
  for (std::size_t i = 0; i < 2; ++i) {
    out.limbs[i].s_joint_centre.y() = -out.limbs[i].s_joint_centre.y();
    out.limbs[i].link_axis.y() = -out.limbs[i].link_axis.y();
  }
  return out;
}

}  // namespace pkm::analytic
