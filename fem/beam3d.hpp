#pragma once
// Two-node 3D beam (Euler-Bernoulli or Timoshenko), 6 DOFs per node.
#include "fem/material.hpp"
#include "fem/section.hpp"
#include "fem/types.hpp"

namespace pkm::fem {

enum class BeamTheory {
  EulerBernoulli,  ///< no shear deformation (Phi = 0)
  Timoshenko,      ///< shear deformation through the shear areas (exact for end loads)
};

/// Local frame of a beam from node a to node b: rows of the returned R are the local
/// axes expressed in global coordinates, so u_local = R u_global.
///   x = (b - a)/L,  y = normalize(v - (v.x) x)  (v = orientation vector),  z = x cross y.
/// Throws InputError if L = 0 or v is (nearly) parallel to the axis.
Mat3 beam_rotation(const Vec3& a, const Vec3& b, const Vec3& orientation);

/// 12x12 local stiffness, DOF order (ux uy uz rx ry rz) at a, then at b. Bending in the
/// local x-y plane uses Iz and Phi_y = 12 E Iz / (G A_sy L^2); in x-z plane Iy and
/// Phi_z = 12 E Iy / (G A_sz L^2); a zero shear area or EulerBernoulli gives Phi = 0.
/// This is the exact stiffness of a prismatic Timoshenko beam loaded at its ends:
/// cantilever tip deflection P L^3/(3EI) + P L/(G A_s), rotation P L^2/(2EI).
/// Limits: straight prismatic beam, small displacements, no warping, shear centre at the
/// centroid, principal axes along local y and z.
Mat12 beam_local_stiffness(double length_m, const IsotropicMaterial& material, const BeamSection& section,
                           BeamTheory theory);

/// The derivative of beam_local_stiffness for derivatives d_youngs of E, d_shear of G and
/// `d_section` of every section property (each field of d_section the derivative of that
/// field), all with respect to one input: exact (the closed form differentiated, Phi included).
Mat12 beam_local_stiffness_derivative(double length_m, const IsotropicMaterial& material, const BeamSection& section,
                                      BeamTheory theory, double d_youngs, double d_shear, const BeamSection& d_section);

/// T^T K_local T with T = diag(R, R, R, R), R from beam_rotation.
Mat12 beam_rotate_to_global(const Mat3& rotation, const Mat12& local);

/// Global 12x12 stiffness T^T K_local T with T = diag(R, R, R, R).
Mat12 beam_global_stiffness(const Vec3& a, const Vec3& b, const Vec3& orientation, const IsotropicMaterial& material,
                            const BeamSection& section, BeamTheory theory);

}  // namespace pkm::fem
