#pragma once
// What the contact tangent's derivative tests share: the coarse S and R joints they run on, and
// the comparison of a derivative dK/dp with a central difference of the tangent, entry by entry
// in units of sqrt(K_ii K_jj)/|p| (so the translations' and the tilts' blocks compare alike).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/matrix6.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::test {

/// The coarse joints of the contact tangent tests: 3 mm elements, 1.5 mm (S) and 1.2 mm (R) at
/// the interface.
inline mesh::JointBody coarse_contact_body(mesh::JointType type) {
  mesh::JointBody b;
  b.type = type;
  if (type == mesh::JointType::spherical) {
    b.spherical.mesh.element_size_m = 3.0e-3;
    b.spherical.mesh.interface_element_size_m = 1.5e-3;
  } else {
    b.revolute.mesh.element_size_m = 3.0e-3;
    b.revolute.mesh.interface_element_size_m = 1.2e-3;
  }
  return b;
}

/// max |dk - fd| and max |fd| over the entries of K = `k` that are not at a freedom, each over
/// sqrt(K_ii K_jj)/|p|; at a freedom (K_ii = 0) dk must be exactly 0.
struct TangentDifference {
  double worst = 0.0;  ///< the derivative's error
  double size = 0.0;   ///< the difference's largest entry: how much p moves the tangent
};
inline TangentDifference compare_with_difference(const core::Matrix6& k, const core::Matrix6& dk,
                                                 const core::Matrix6& fd, double p, const std::string& key) {
  TangentDifference out;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const double scale = std::sqrt(std::abs(k(a, a) * k(b, b)));
      if (scale == 0.0) {
        EXPECT_EQ(dk(a, b), 0.0) << key << " at a freedom";
        continue;
      }
      out.worst = std::max(out.worst, std::abs(p) * std::abs(dk(a, b) - fd(a, b)) / scale);
      out.size = std::max(out.size, std::abs(p) * std::abs(fd(a, b)) / scale);
    }
  return out;
}

}  // namespace pkm::test
