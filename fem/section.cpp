#include "fem/section.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "fem/error.hpp"

namespace pkm::fem {

double cowper_tube_shear_factor(double m, double nu) {
  const double a = (1.0 + m * m) * (1.0 + m * m);
  return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m * m);
}

BeamSection BeamSection::circular_tube(double d_o, double d_i, double nu) {
  if (!(d_o > 0.0) || !(d_i >= 0.0) || !(d_i < d_o)) {
    throw InputError(fmt::format(
        "BeamSection::circular_tube: need 0 <= inner < outer diameter, got outer {} m, inner {} m", d_o, d_i));
  }
  const double pi = std::numbers::pi;
  const double r_o = 0.5 * d_o;
  const double r_i = 0.5 * d_i;
  BeamSection s;
  s.area_m2 = pi * (r_o * r_o - r_i * r_i);
  s.iy_m4 = pi / 4.0 * (std::pow(r_o, 4) - std::pow(r_i, 4));
  s.iz_m4 = s.iy_m4;
  s.torsion_constant_m4 = 2.0 * s.iy_m4;
  const double kappa = cowper_tube_shear_factor(d_i / d_o, nu);
  s.shear_area_y_m2 = kappa * s.area_m2;
  s.shear_area_z_m2 = kappa * s.area_m2;
  s.outer_diameter_m = d_o;
  return s;
}

BeamSection BeamSection::solid_circle(double d, double nu) {
  return circular_tube(d, 0.0, nu);
}

void validate(const BeamSection& s) {
  const bool ok = s.area_m2 > 0.0 && s.iy_m4 > 0.0 && s.iz_m4 > 0.0 && s.torsion_constant_m4 > 0.0 &&
                  s.shear_area_y_m2 >= 0.0 && s.shear_area_z_m2 >= 0.0 && std::isfinite(s.area_m2) &&
                  std::isfinite(s.iy_m4) && std::isfinite(s.iz_m4) && std::isfinite(s.torsion_constant_m4);
  if (!ok) {
    throw InputError(
        fmt::format("BeamSection: need A, Iy, Iz, J > 0 and shear areas >= 0; got A={} Iy={} Iz={} J={} "
                    "Asy={} Asz={}",
                    s.area_m2, s.iy_m4, s.iz_m4, s.torsion_constant_m4, s.shear_area_y_m2, s.shear_area_z_m2));
  }
}

}  // namespace pkm::fem
