#pragma once
// A 6x6 stiffness with the conventions it is expressed in, and the two transforms between
// conventions: the change of reference point (adjoint map) and the homogenisation of Eq. 37.
#include <Eigen/Core>

#include "analytic/model_options.hpp"
#include "analytic/screw.hpp"

namespace pkm::analytic {

/// w = K t with t = [dp; dtheta] the twist of the platform about `reference_point_m`
/// (dp: displacement of the platform point that coincides with it) and w = [f; m] the
/// wrench with moments about that point; both in frame O. When homogenised (divide),
/// K holds H K_phys H with H = diag(I, I/a): every entry in N/m (the paper's K10, K30).
/// Physical units (none): N/m | N/rad ; N | N m/rad.
struct StiffnessMatrix {
  Matrix6 k = Matrix6::Zero();
  ReferencePoint reference = ReferencePoint::origin;
  Eigen::Vector3d reference_point_m = Eigen::Vector3d::Zero();
  Homogenisation homogenisation = Homogenisation::none;
  double characteristic_length_m = 1.0;  ///< a used by the homogenisation (also stored for none)
  UnitReading units = UnitReading::si;
};

/// The stiffness k_physical (SI, not homogenised, about like.reference_point_m in frame O: an FE
/// condensation at that point) expressed in the convention of `like`: the same reference point
/// and label, homogenised as `like` is by the same a. `like.units` must be SI (a stiffness with
/// millimetre lengths has no FE counterpart; the commands refuse it first).
[[nodiscard]] StiffnessMatrix in_convention_of(const Matrix6& k_physical, const StiffnessMatrix& like) noexcept;

/// Whether a and b are expressed in the same convention (reference point and label,
/// homogenisation, a, units): only then may their entries be compared.
[[nodiscard]] bool same_convention(const StiffnessMatrix& a, const StiffnessMatrix& b) noexcept;

/// The scale s of H = diag(I3, s I3) for a homogenisation and characteristic length a.
[[nodiscard]] double homogenisation_scale(Homogenisation h, double a) noexcept;

/// H K H with H = diag(I3, s I3), s = homogenisation_scale(h, a). Exact; no allocation.
[[nodiscard]] Matrix6 homogenise(const Matrix6& k_physical, Homogenisation h, double a) noexcept;
/// The inverse of homogenise.
[[nodiscard]] Matrix6 dehomogenise(const Matrix6& k_homogenised, Homogenisation h, double a) noexcept;

/// Change of reference point of a physical (not homogenised) stiffness, the adjoint map:
/// a wrench about P becomes m_Q = m_P + (P - Q) x f about Q, a twist v_Q = v_P + dtheta x (Q - P),
/// so K_Q = T K_P T^T with T = [[I, 0], [[P - Q]x, I]]. Exact for any K (it is the congruence
/// that keeps the stored energy t^T K t of every rigid displacement). No allocation.
[[nodiscard]] Matrix6 change_reference_point(const Matrix6& k_about_p, const Eigen::Vector3d& p,
                                             const Eigen::Vector3d& q) noexcept;

/// The same stiffness about another point, keeping its homogenisation and a: it is
/// dehomogenised, moved by change_reference_point and homogenised again.
[[nodiscard]] StiffnessMatrix moved_to(const StiffnessMatrix& k, ReferencePoint reference,
                                       const Eigen::Vector3d& point_m) noexcept;

/// Human-readable units of entry (i, j), e.g. "N/m", "N/rad", "N m/rad", for the matrix's
/// homogenisation ("N/m" everywhere when homogenised by division; not SI for mm lengths).
[[nodiscard]] const char* entry_unit(const StiffnessMatrix& k, int i, int j) noexcept;

}  // namespace pkm::analytic
