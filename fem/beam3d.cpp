#include "fem/beam3d.hpp"

#include <fmt/format.h>

#include "fem/error.hpp"

namespace pkm::fem {

Mat3 beam_rotation(const Vec3& a, const Vec3& b, const Vec3& v) {
  const Vec3 d = b - a;
  const double length = d.norm();
  if (!(length > 0.0)) {
    throw InputError(fmt::format("beam: zero length between ({}, {}, {}) and ({}, {}, {})", a.x(), a.y(), a.z(), b.x(),
                                 b.y(), b.z()));
  }
  const Vec3 x = d / length;
  const Vec3 y_raw = v - v.dot(x) * x;
  if (!(y_raw.norm() > 1e-9 * v.norm())) {
    throw InputError(fmt::format("beam: orientation vector ({}, {}, {}) is parallel to the axis ({}, {}, {})", v.x(),
                                 v.y(), v.z(), x.x(), x.y(), x.z()));
  }
  const Vec3 y = y_raw.normalized();
  const Vec3 z = x.cross(y);
  Mat3 r;
  r.row(0) = x.transpose();
  r.row(1) = y.transpose();
  r.row(2) = z.transpose();
  return r;
}

namespace {

// The terms of one bending plane: 12 c, 6 l c, (4 + Phi) l^2 c, (2 - Phi) l^2 c with
// c = E I / ((1 + Phi) l^3); or their derivatives.
struct BendingTerms {
  double shear, coupling, near, far;
};

BendingTerms bending_terms(double l, double ei, double phi) {
  const double c = ei / ((1.0 + phi) * l * l * l);
  return {12.0 * c, 6.0 * l * c, (4.0 + phi) * l * l * c, (2.0 - phi) * l * l * c};
}

// Derivative of bending_terms for the derivatives d_ei, d_phi of E I and Phi.
BendingTerms bending_terms_derivative(double l, double ei, double phi, double d_ei, double d_phi) {
  const double l3 = l * l * l;
  const double c = ei / ((1.0 + phi) * l3);
  const double dc = d_ei / ((1.0 + phi) * l3) - c * d_phi / (1.0 + phi);
  return {12.0 * dc, 6.0 * l * dc, l * l * (d_phi * c + (4.0 + phi) * dc), l * l * (-d_phi * c + (2.0 - phi) * dc)};
}

// The 12x12 local matrix from its axial, torsional and two bending parts (the layout of
// beam_local_stiffness; linear in each part, so it serves values and derivatives alike).
Mat12 assemble_local(double ea, double gj, const BendingTerms& xy, const BendingTerms& xz) {
  Mat12 k = Mat12::Zero();
  k(0, 0) = k(6, 6) = ea;
  k(0, 6) = k(6, 0) = -ea;
  k(3, 3) = k(9, 9) = gj;
  k(3, 9) = k(9, 3) = -gj;
  // x-y plane: v (1, 7), theta_z (5, 11); theta_z = +dv/dx.
  {
    const int v1 = 1, t1 = 5, v2 = 7, t2 = 11;
    k(v1, v1) = k(v2, v2) = xy.shear;
    k(v1, v2) = k(v2, v1) = -xy.shear;
    k(v1, t1) = k(t1, v1) = k(v1, t2) = k(t2, v1) = xy.coupling;
    k(v2, t1) = k(t1, v2) = k(v2, t2) = k(t2, v2) = -xy.coupling;
    k(t1, t1) = k(t2, t2) = xy.near;
    k(t1, t2) = k(t2, t1) = xy.far;
  }
  // x-z plane: w (2, 8), theta_y (4, 10); theta_y = -dw/dx.
  {
    const int w1 = 2, t1 = 4, w2 = 8, t2 = 10;
    k(w1, w1) = k(w2, w2) = xz.shear;
    k(w1, w2) = k(w2, w1) = -xz.shear;
    k(w1, t1) = k(t1, w1) = k(w1, t2) = k(t2, w1) = -xz.coupling;
    k(w2, t1) = k(t1, w2) = k(w2, t2) = k(t2, w2) = xz.coupling;
    k(t1, t1) = k(t2, t2) = xz.near;
    k(t1, t2) = k(t2, t1) = xz.far;
  }
  return k;
}

// Phi = 12 E I / (G A_s l^2), 0 without shear deformation.
double shear_parameter(bool timoshenko, double e, double g, double inertia, double shear_area, double l) {
  return (timoshenko && shear_area > 0.0) ? 12.0 * e * inertia / (g * shear_area * l * l) : 0.0;
}

}  // namespace

Mat12 beam_local_stiffness(double l, const IsotropicMaterial& mat, const BeamSection& s, BeamTheory theory) {
  const double e = mat.youngs_modulus_pa;
  const double g = mat.shear_modulus_pa();
  const bool timo = theory == BeamTheory::Timoshenko;
  const double phi_y = shear_parameter(timo, e, g, s.iz_m4, s.shear_area_y_m2, l);
  const double phi_z = shear_parameter(timo, e, g, s.iy_m4, s.shear_area_z_m2, l);
  return assemble_local(e * s.area_m2 / l, g * s.torsion_constant_m4 / l, bending_terms(l, e * s.iz_m4, phi_y),
                        bending_terms(l, e * s.iy_m4, phi_z));
}

Mat12 beam_local_stiffness_derivative(double l, const IsotropicMaterial& mat, const BeamSection& s, BeamTheory theory,
                                      double d_youngs, double d_shear, const BeamSection& ds) {
  const double e = mat.youngs_modulus_pa;
  const double g = mat.shear_modulus_pa();
  const bool timo = theory == BeamTheory::Timoshenko;
  // d Phi = Phi (dE/E + dI/I - dG/G - dAs/As).
  auto d_phi = [&](double inertia, double d_inertia, double shear_area, double d_shear_area) {
    const double phi = shear_parameter(timo, e, g, inertia, shear_area, l);
    if (phi == 0.0) return 0.0;
    return phi * (d_youngs / e + d_inertia / inertia - d_shear / g - d_shear_area / shear_area);
  };
  const double phi_y = shear_parameter(timo, e, g, s.iz_m4, s.shear_area_y_m2, l);
  const double phi_z = shear_parameter(timo, e, g, s.iy_m4, s.shear_area_z_m2, l);
  const double d_ea = (d_youngs * s.area_m2 + e * ds.area_m2) / l;
  const double d_gj = (d_shear * s.torsion_constant_m4 + g * ds.torsion_constant_m4) / l;
  const double d_eiz = d_youngs * s.iz_m4 + e * ds.iz_m4;
  const double d_eiy = d_youngs * s.iy_m4 + e * ds.iy_m4;
  return assemble_local(d_ea, d_gj,
                        bending_terms_derivative(l, e * s.iz_m4, phi_y, d_eiz,
                                                 d_phi(s.iz_m4, ds.iz_m4, s.shear_area_y_m2, ds.shear_area_y_m2)),
                        bending_terms_derivative(l, e * s.iy_m4, phi_z, d_eiy,
                                                 d_phi(s.iy_m4, ds.iy_m4, s.shear_area_z_m2, ds.shear_area_z_m2)));
}

Mat12 beam_rotate_to_global(const Mat3& r, const Mat12& kl) {
  // T^T K T block by block (T = diag(R, R, R, R)): 3x3 products instead of a 12x12 GEMM.
  Mat12 kg;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i <= j; ++i) {
      const Mat3 blk = r.transpose() * kl.block<3, 3>(3 * i, 3 * j) * r;
      kg.block<3, 3>(3 * i, 3 * j) = blk;
      if (i != j) kg.block<3, 3>(3 * j, 3 * i) = blk.transpose();
    }
  }
  return kg;
}

Mat12 beam_global_stiffness(const Vec3& a, const Vec3& b, const Vec3& orientation, const IsotropicMaterial& material,
                            const BeamSection& section, BeamTheory theory) {
  const Mat3 r = beam_rotation(a, b, orientation);
  return beam_rotate_to_global(r, beam_local_stiffness((b - a).norm(), material, section, theory));
}

}  // namespace pkm::fem
