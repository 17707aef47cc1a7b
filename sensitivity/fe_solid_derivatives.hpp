#pragma once
// Derivatives of the reduced solid leg's condensed stiffness with respect to every input, by
// the adjoint of the condensation (docs/sensitivity.md, "Solid legs"): the links as
// the superelements of their tet10 tubes (fe_solid_reduced).
//
// As for the beam leg (fe_beam_derivatives.hpp), dK_ref/dp = K_ref (U^T dK/dp U) K_ref from the
// six unit-load fields U. A superelement's stiffness is the Schur complement of its body's,
// S = K_bb - K_bi K_ii^-1 K_ib, whose derivative is dS = Phi^T dK Phi with Phi the body's
// static modes (the interior fields of unit boundary motions, recovered from what the
// superelement keeps). dS/dE, dS/d nu and the shape derivatives are condensed so once per body (and kept while the
// body lives), and each pose adds U_b^T dS U_b: the reduced leg's derivatives are the full
// solid leg's on the recovered fields, at the reduced leg's cost. Exact, no solve:
//   - E and nu: every link solid's (fem::solid_material_derivatives); the links are made of
//     the case's E and nu (checked);
//   - Ksp, Krp and the drive (Ksm, mu_c, ds, p): the springs, as for the beam leg;
//   - the tube's D and d: the shape derivative of each body along the radial map that carries
//     its mesh onto the tube of the new diameters (same topology; below), with the faces'
//     coupling term (rigid or distributing);
//   - the architecture (a, l1, l, L, b, D0): the bodies moved and turned with the joints, the
//     springs and the constraints, by fe_leg_geometric_derivative.hpp, and the bodies
//     lengthened, by FeSolidReducedDerivatives::lengthening (the axial map x' = x L'/L);
//   - A and Iz (printed, not used by an FE leg): exactly zero.
// The shape derivatives. The map r' = ri' + xi (ro' - ri'), xi = (r - ri)/(ro - ri), angle and x
// kept, carries the mesh of the tube (ri, ro) onto one of (ri', ro'): the nodes on a circle stay
// on it, so it is the mesh a change of diameter gives when the topology is held. Its velocities
// are V_D = xi/2 e_r and V_d = (1 - xi)/2 e_r; the lengthening's is V_L = (x/L) e_x. The body's
// condensed energy min_u 1/2 u^T K u, u_face = u_ref + theta x (x_face - x_ref) (rigid faces),
// has the derivative (the Lagrangian's, at the solution)
//   dS_ij = Phi_i^T K' Phi_j + sum_faces f_n(Phi_i) . (theta_j x (V_n - V_ref)) + (i <-> j),
// with K' the solids' shape derivative (fem::solid_shape_derivative, exact), f_n = (K_s Phi)_n
// the face node's coupling force and theta_j the rotation of column j at the face's reference
// node. With distributing faces the RBE3 map's lever arms and polar tensor move instead
// (sensitivity/condensed_body.hpp). The lengthening moves each face with its reference:
// no coupling term, for either coupling.
#include <array>
#include <vector>

#include "fem/static_analysis.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/leg_solid_model.hpp"
#include "sensitivity/fe_beam_derivatives.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity {

/// dS/dD, dS/dd and dS/dL of a link body (mesh/link_body.hpp: the tube of diameters D, d along
/// x, its end faces coupled by `faces` to the 6-DOF nodes at x = 0 and x = L), in its frame,
/// over its 12 boundary DOFs. dS/dd is zero for a solid rod (d = 0: a hole of diameter d removes material at the rate
/// pi d / 2). Throws core::Error (internal) for a superelement that is not such a body.
struct LinkBodyShapeDerivatives {
  Eigen::MatrixXd outer, inner, length;
};
[[nodiscard]] LinkBodyShapeDerivatives link_body_shape_derivatives(const fem::Superelement& body,
                                                                   double outer_diameter_m, double inner_diameter_m,
                                                                   mesh::FaceCoupling faces);

/// The reduced solid leg's derivatives: those of every physical input, and for the
/// architecture each superelement's share.
struct FeSolidReducedDerivatives : FeStiffnessDerivatives {
  /// Per superelement i, K_ref U_b,i^T (dS_i/dL) U_b,i K_ref: the rate of K_ref as body i
  /// lengthens. An architecture input adds sum_i dL_i/dp times these to what
  /// fe_leg_geometric_derivative gives for the bodies moved and turned.
  std::vector<core::Matrix6> lengthening;
};

/// The derivatives of `condensed` (the stiffness at leg.reference_node, from `unit_loads`, the
/// six unit wrenches there solved on `leg`, whose links are superelements with `faces`
/// couplings); the architecture's entries of dk are NaN (see `lengthening`). Throws core::Error
/// (internal) for a beam or a solid element, a spring of no known part, or a superelement body
/// whose material or tube is not the inputs'.
[[nodiscard]] FeSolidReducedDerivatives fe_solid_reduced_stiffness_derivatives(const mesh::LegFeModel& leg,
                                                                               const fem::StaticSolution& unit_loads,
                                                                               const fem::Condensation& condensed,
                                                                               const InputValues& inputs,
                                                                               mesh::FaceCoupling faces);

}  // namespace pkm::sensitivity
