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

Mat12 beam_local_stiffness(double l, const IsotropicMaterial& mat, const BeamSection& s, BeamTheory theory) {
  const double e = mat.youngs_modulus_pa;
  const double g = mat.shear_modulus_pa();
  const bool timo = theory == BeamTheory::Timoshenko;
  const double phi_y = (timo && s.shear_area_y_m2 > 0.0) ? 12.0 * e * s.iz_m4 / (g * s.shear_area_y_m2 * l * l) : 0.0;
  const double phi_z = (timo && s.shear_area_z_m2 > 0.0) ? 12.0 * e * s.iy_m4 / (g * s.shear_area_z_m2 * l * l) : 0.0;

  Mat12 k = Mat12::Zero();
  const double ea = e * s.area_m2 / l;
  const double gj = g * s.torsion_constant_m4 / l;
  k(0, 0) = k(6, 6) = ea;
  k(0, 6) = k(6, 0) = -ea;
  k(3, 3) = k(9, 9) = gj;
  k(3, 9) = k(9, 3) = -gj;

  // x-y plane: v (1, 7), theta_z (5, 11); theta_z = +dv/dx.
  {
    const double c = e * s.iz_m4 / ((1.0 + phi_y) * l * l * l);
    const int v1 = 1, t1 = 5, v2 = 7, t2 = 11;
    k(v1, v1) = k(v2, v2) = 12.0 * c;
    k(v1, v2) = k(v2, v1) = -12.0 * c;
    k(v1, t1) = k(t1, v1) = k(v1, t2) = k(t2, v1) = 6.0 * l * c;
    k(v2, t1) = k(t1, v2) = k(v2, t2) = k(t2, v2) = -6.0 * l * c;
    k(t1, t1) = k(t2, t2) = (4.0 + phi_y) * l * l * c;
    k(t1, t2) = k(t2, t1) = (2.0 - phi_y) * l * l * c;
  }
  // x-z plane: w (2, 8), theta_y (4, 10); theta_y = -dw/dx.
  {
    const double c = e * s.iy_m4 / ((1.0 + phi_z) * l * l * l);
    const int w1 = 2, t1 = 4, w2 = 8, t2 = 10;
    k(w1, w1) = k(w2, w2) = 12.0 * c;
    k(w1, w2) = k(w2, w1) = -12.0 * c;
    k(w1, t1) = k(t1, w1) = k(w1, t2) = k(t2, w1) = -6.0 * l * c;
    k(w2, t1) = k(t1, w2) = k(w2, t2) = k(t2, w2) = 6.0 * l * c;
    k(t1, t1) = k(t2, t2) = (4.0 + phi_z) * l * l * c;
    k(t1, t2) = k(t2, t1) = (2.0 - phi_z) * l * l * c;
  }
  return k;
}

Mat12 beam_global_stiffness(const Vec3& a, const Vec3& b, const Vec3& orientation, const IsotropicMaterial& material,
                            const BeamSection& section, BeamTheory theory) {
  const Mat3 r = beam_rotation(a, b, orientation);
  const Mat12 kl = beam_local_stiffness((b - a).norm(), material, section, theory);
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

}  // namespace pkm::fem
