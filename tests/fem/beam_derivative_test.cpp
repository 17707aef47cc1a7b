// The exact derivatives of the beam element and the tube section against central finite
// differences (step 1e-5 relative: truncation ~1e-11, rounding ~1e-11 of the largest entry).
#include <gtest/gtest.h>

#include <array>
#include <functional>

#include "fem/beam3d.hpp"
#include "fem/section.hpp"

namespace pkm::fem {
namespace {

constexpr double kStep = 1e-5;

struct Args {
  double length = 0.28, e = 2.03e11, nu = 0.3, od = 0.010, id = 0.007;
};

Mat12 local(const Args& a, BeamTheory t) {
  const IsotropicMaterial m{a.e, a.nu};
  return beam_local_stiffness(a.length, m, BeamSection::circular_tube(a.od, a.id, a.nu), t);
}

// The exact derivative with respect to one of e, nu, od, id (which = 0..3).
Mat12 exact(const Args& a, BeamTheory t, int which) {
  const IsotropicMaterial m{a.e, a.nu};
  const BeamSection s = BeamSection::circular_tube(a.od, a.id, a.nu);
  const double g = m.shear_modulus_pa();
  switch (which) {
    case 0:
      return beam_local_stiffness_derivative(a.length, m, s, t, 1.0, g / a.e, BeamSection{});
    case 1:
      return beam_local_stiffness_derivative(a.length, m, s, t, 0.0, -a.e / (2.0 * (1.0 + a.nu) * (1.0 + a.nu)),
                                             circular_tube_derivative(a.od, a.id, a.nu, 0.0, 0.0, 1.0));
    case 2:
      return beam_local_stiffness_derivative(a.length, m, s, t, 0.0, 0.0,
                                             circular_tube_derivative(a.od, a.id, a.nu, 1.0, 0.0, 0.0));
    default:
      return beam_local_stiffness_derivative(a.length, m, s, t, 0.0, 0.0,
                                             circular_tube_derivative(a.od, a.id, a.nu, 0.0, 1.0, 0.0));
  }
}

double& component(Args& a, int which) {
  return which == 0 ? a.e : which == 1 ? a.nu : which == 2 ? a.od : a.id;
}

TEST(BeamDerivative, LocalStiffnessDerivativesEqualCentralDifferences) {
  for (BeamTheory t : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
    for (double length : {0.28, 0.02}) {  // a slender link and a stocky element (Phi ~ 0.4)
      for (int which = 0; which < 4; ++which) {
        Args a;
        a.length = length;
        Args lo = a, hi = a;
        const double h = kStep * component(a, which);
        component(lo, which) -= h;
        component(hi, which) += h;
        const Mat12 fd = (local(hi, t) - local(lo, t)) / (2.0 * h);
        const Mat12 d = exact(a, t, which);
        const double scale = d.cwiseAbs().maxCoeff();
        ASSERT_GT(scale, 0.0) << which;
        EXPECT_LT((d - fd).cwiseAbs().maxCoeff(), 1e-8 * scale)
            << "theory " << static_cast<int>(t) << " length " << length << " input " << which;
      }
    }
  }
}

TEST(BeamDerivative, EulerBernoulliStiffnessDoesNotDependOnNuExceptThroughTorsion) {
  Args a;
  const Mat12 d = exact(a, BeamTheory::EulerBernoulli, 1);
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      const bool torsion = (i % 6 == 3) && (j % 6 == 3);
      if (!torsion) {
        EXPECT_EQ(d(i, j), 0.0) << i << "," << j;
      }
    }
  }
  EXPECT_LT(d(3, 3), 0.0);  // G = E / (2 (1 + nu)) falls as nu grows
}

TEST(BeamDerivative, TubeSectionDerivativesEqualCentralDifferences) {
  const double od = 0.010, id = 0.007, nu = 0.3;
  const std::array<std::array<double, 3>, 3> dirs{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const std::array<double, 3> x{od, id, nu};
  for (std::size_t k = 0; k < 3; ++k) {
    const double h = kStep * x[k];
    auto at = [&](double s) {
      return BeamSection::circular_tube(od + s * dirs[k][0] * h, id + s * dirs[k][1] * h, nu + s * dirs[k][2] * h);
    };
    const BeamSection lo = at(-1.0), hi = at(1.0);
    const BeamSection d = circular_tube_derivative(od, id, nu, dirs[k][0], dirs[k][1], dirs[k][2]);
    auto check = [&](double exact_value, double plus, double minus, const char* name) {
      const double fd = (plus - minus) / (2.0 * h);
      EXPECT_NEAR(exact_value, fd, 1e-8 * std::max(std::abs(fd), 1e-30) + 1e-20) << name << " input " << k;
    };
    check(d.area_m2, hi.area_m2, lo.area_m2, "A");
    check(d.iy_m4, hi.iy_m4, lo.iy_m4, "Iy");
    check(d.torsion_constant_m4, hi.torsion_constant_m4, lo.torsion_constant_m4, "J");
    check(d.shear_area_y_m2, hi.shear_area_y_m2, lo.shear_area_y_m2, "Asy");
  }
}

}  // namespace
}  // namespace pkm::fem
