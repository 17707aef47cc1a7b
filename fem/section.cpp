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

BeamSection circular_tube_derivative(double d_o, double d_i, double nu, double dd_o, double dd_i, double d_nu) {
  const BeamSection s = BeamSection::circular_tube(d_o, d_i, nu);  // validates
  const double pi = std::numbers::pi;
  const double r_o = 0.5 * d_o, r_i = 0.5 * d_i, dr_o = 0.5 * dd_o, dr_i = 0.5 * dd_i;
  BeamSection d;
  d.area_m2 = 2.0 * pi * (r_o * dr_o - r_i * dr_i);
  d.iy_m4 = pi * (r_o * r_o * r_o * dr_o - r_i * r_i * r_i * dr_i);
  d.iz_m4 = d.iy_m4;
  d.torsion_constant_m4 = 2.0 * d.iy_m4;
  // kappa = N / Q, N = 6 (1 + nu) a, Q = (7 + 6 nu) a + (20 + 12 nu) m^2, a = (1 + m^2)^2.
  const double m = d_i / d_o, dm = (dd_i - m * dd_o) / d_o;
  const double a = (1.0 + m * m) * (1.0 + m * m), da = 4.0 * m * (1.0 + m * m) * dm;
  const double n = 6.0 * (1.0 + nu) * a, dn = 6.0 * d_nu * a + 6.0 * (1.0 + nu) * da;
  const double q = (7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m * m;
  const double dq = 6.0 * d_nu * a + (7.0 + 6.0 * nu) * da + 12.0 * d_nu * m * m + (20.0 + 12.0 * nu) * 2.0 * m * dm;
  const double kappa = n / q, d_kappa = (dn * q - n * dq) / (q * q);
  d.shear_area_y_m2 = d_kappa * s.area_m2 + kappa * d.area_m2;
  d.shear_area_z_m2 = d.shear_area_y_m2;
  d.outer_diameter_m = dd_o;
  return d;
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
