#pragma once
// General 6x6 spring between two nodes, or between a node and ground, in a local frame.
#include "fem/types.hpp"

namespace pkm::fem {

/// Stiffness of a spring acting on the relative motion d = u_b - u_a (translations then
/// rotations, both 6-DOF nodes). With the frame Q (columns = local axes in global
/// coordinates) and P = diag(Q, Q), the local relative motion is P^T d and the energy is
/// 1/2 (P^T d)^T k (P^T d). The returned 12x12 matrix is [[G, -G], [-G, G]], G = P k P^T.
/// Limits: the spring has no length; it is meant for coincident nodes (joint and drive
/// compliance). Between separated nodes its translational part resists rigid rotation.
Mat12 spring_pair_stiffness(const Matrix6& local_stiffness, const Mat3& frame);

/// Spring from a node to ground: G = P k P^T on that node's 6 DOFs.
Matrix6 spring_ground_stiffness(const Matrix6& local_stiffness, const Mat3& frame);

/// Throws InputError unless k is symmetric (to 1e-12 relative) positive semidefinite and
/// the frame is orthonormal (to 1e-9).
void validate_spring(const Matrix6& local_stiffness, const Mat3& frame);

}  // namespace pkm::fem
