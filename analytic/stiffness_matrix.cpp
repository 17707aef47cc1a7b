#include "analytic/stiffness_matrix.hpp"

#include "core/assert.hpp"

namespace pkm::analytic {

double homogenisation_scale(Homogenisation h, double a) noexcept {
  switch (h) {
    case Homogenisation::divide:
      return 1.0 / a;
    case Homogenisation::multiply:
      return a;
    case Homogenisation::none:
      return 1.0;
  }
  return 1.0;
}

namespace {
Matrix6 scale_blocks(const Matrix6& k, double s) noexcept {
  Matrix6 out = k;
  out.topRightCorner<3, 3>() *= s;
  out.bottomLeftCorner<3, 3>() *= s;
  out.bottomRightCorner<3, 3>() *= s * s;
  return out;
}
}  // namespace

Matrix6 homogenise(const Matrix6& k_physical, Homogenisation h, double a) noexcept {
  return scale_blocks(k_physical, homogenisation_scale(h, a));
}

Matrix6 dehomogenise(const Matrix6& k_homogenised, Homogenisation h, double a) noexcept {
  return scale_blocks(k_homogenised, 1.0 / homogenisation_scale(h, a));
}

Matrix6 change_reference_point(const Matrix6& k_about_p, const Eigen::Vector3d& p, const Eigen::Vector3d& q) noexcept {
  Matrix6 t = Matrix6::Identity();
  t.bottomLeftCorner<3, 3>() = skew(p - q);
  return t * k_about_p * t.transpose();
}

StiffnessMatrix in_convention_of(const Matrix6& k_physical, const StiffnessMatrix& like) noexcept {
  PKM_ASSERT(like.units == UnitReading::si, "an SI stiffness cannot take a millimetre-length convention");
  StiffnessMatrix out = like;
  out.k = homogenise(k_physical, like.homogenisation, like.characteristic_length_m);
  return out;
}

bool same_convention(const StiffnessMatrix& a, const StiffnessMatrix& b) noexcept {
  return a.reference == b.reference && a.reference_point_m == b.reference_point_m &&
         a.homogenisation == b.homogenisation && a.characteristic_length_m == b.characteristic_length_m &&
         a.units == b.units;
}

StiffnessMatrix moved_to(const StiffnessMatrix& k, ReferencePoint reference, const Eigen::Vector3d& point_m) noexcept {
  StiffnessMatrix out = k;
  const Matrix6 phys = dehomogenise(k.k, k.homogenisation, k.characteristic_length_m);
  out.k = homogenise(change_reference_point(phys, k.reference_point_m, point_m), k.homogenisation,
                     k.characteristic_length_m);
  out.reference = reference;
  out.reference_point_m = point_m;
  return out;
}

const char* entry_unit(const StiffnessMatrix& k, int i, int j) noexcept {
  const int rotations = (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
  if (k.units == UnitReading::millimetre_lengths) return "mixed (mm lengths)";
  if (k.homogenisation == Homogenisation::divide) return "N/m";
  if (k.homogenisation == Homogenisation::multiply) {
    return rotations == 0 ? "N/m" : (rotations == 1 ? "N m/rad" : "N m^3/rad");
  }
  return rotations == 0 ? "N/m" : (rotations == 1 ? "N/rad" : "N m/rad");
}

}  // namespace pkm::analytic
