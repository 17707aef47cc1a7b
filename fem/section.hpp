#pragma once
// Cross-section properties of a 3D beam, as a value type.
namespace pkm::fem {

/// Properties of a beam cross-section in its principal axes (local y, z), SI units.
/// Bending about local y uses iy_m4 (deflection along z), about local z uses iz_m4
/// (deflection along y); shear_area_y_m2 = kappa_y * A resists shear force along y.
struct BeamSection {
  double area_m2 = 0.0;
  double iy_m4 = 0.0;
  double iz_m4 = 0.0;
  double torsion_constant_m4 = 0.0;  ///< J (Saint-Venant); equals Ip for circular sections
  double shear_area_y_m2 = 0.0;      ///< kappa_y * A
  double shear_area_z_m2 = 0.0;      ///< kappa_z * A
  double outer_diameter_m = 0.0;     ///< for drawing only (VTK tubes); 0 when the section is not circular

  /// Circular tube of outer and inner diameter. Shear correction factor from Cowper (1966)
  /// for a hollow circle, m = d_i / d_o:
  ///   kappa = 6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2),
  /// which gives 6(1+nu)/(7+6nu) for the solid circle (m = 0) and the thin-walled
  /// 2(1+nu)/(4+3nu) as m -> 1. Throws InputError unless 0 <= d_i < d_o.
  static BeamSection circular_tube(double outer_diameter_m, double inner_diameter_m, double poisson_ratio);
  /// Solid circle: kappa = 6(1+nu)/(7+6nu) (Cowper).
  static BeamSection solid_circle(double diameter_m, double poisson_ratio);
};

/// The derivative of circular_tube(d_o, d_i, nu) for derivatives dd_o, dd_i, d_nu of its
/// arguments: every field of the result is the derivative of that field (exact).
BeamSection circular_tube_derivative(double outer_diameter_m, double inner_diameter_m, double poisson_ratio,
                                     double d_outer, double d_inner, double d_poisson);

/// Cowper's shear correction factor of a hollow circle with diameter ratio m = d_i/d_o.
double cowper_tube_shear_factor(double diameter_ratio, double poisson_ratio);

/// Throws InputError unless A, Iy, Iz, J > 0 and shear areas >= 0 (0 means rigid in shear).
void validate(const BeamSection& section);

}  // namespace pkm::fem
