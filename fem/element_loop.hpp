#pragma once
// Iteration over all elements of a Model with their full DOF lists and global stiffness
// matrices (fixed-size, one instantiation per element family; superelements dynamic-size:
// std::vector DOFs and Eigen::MatrixXd). Internal to the library's
// assembly and post-processing; usable by callers that need element-level data.
#include <array>
#include <cstdint>

#include "fem/beam3d.hpp"
#include "fem/model.hpp"
#include "fem/solid_kernel.hpp"
#include "fem/spring6.hpp"
#include "fem/superelement.hpp"

namespace pkm::fem {

/// Coordinates (3 x N) of a solid element's nodes.
template <class E>
SolidCoords<E::num_nodes> solid_coordinates(const Model& m, const SolidElement& e) {
  SolidCoords<E::num_nodes> x;
  for (int a = 0; a < E::num_nodes; ++a) x.col(a) = m.nodes()[static_cast<std::size_t>(e.nodes[a])].position;
  return x;
}

/// Number of DOFs of an element DOF list known at compile time (Eigen::Dynamic for a vector).
template <class D>
inline constexpr int kStaticDofCount = Eigen::Dynamic;
template <std::size_t N>
inline constexpr int kStaticDofCount<std::array<std::int64_t, N>> = static_cast<int>(N);

/// A placed superelement's stiffness in global axes: B K B^T, B = diag(rotation) per 3 DOFs.
inline Eigen::MatrixXd superelement_global_stiffness(const SuperelementInstance& s) {
  const Eigen::MatrixXd& k = s.body->stiffness;
  Eigen::MatrixXd bk(k.rows(), k.cols());
  for (Eigen::Index i = 0; i < k.rows(); i += 3) bk.middleRows<3>(i) = s.rotation * k.middleRows<3>(i);
  Eigen::MatrixXd out(k.rows(), k.cols());
  for (Eigen::Index j = 0; j < k.cols(); j += 3) out.middleCols<3>(j) = bk.middleCols<3>(j) * s.rotation.transpose();
  return out;
}

/// Calls f(dofs, k) for every element: dofs = std::array<int64, n> of full DOFs,
/// k = n x n fixed-size global stiffness. With kWithMatrix = false, k is not computed and
/// f receives a null pointer (for sparsity-pattern passes).
template <bool kWithMatrix, class F>
void for_each_element(const Model& m, const DofMap& d, F&& f) {
  for (const BeamElement& b : m.beams()) {
    std::array<std::int64_t, 12> dofs{};
    for (int c = 0; c < 6; ++c) {
      dofs[static_cast<std::size_t>(c)] = d.dof(b.a, c);
      dofs[static_cast<std::size_t>(6 + c)] = d.dof(b.b, c);
    }
    if constexpr (kWithMatrix) {
      const Mat12 k = beam_global_stiffness(m.node(b.a).position, m.node(b.b).position, b.orientation, b.material,
                                            b.section, b.theory);
      f(dofs, &k);
    } else {
      f(dofs, static_cast<const Mat12*>(nullptr));
    }
  }
  for (const SpringElement& s : m.springs()) {
    if (s.b == SpringElement::kGround) {
      std::array<std::int64_t, 6> dofs{};
      for (int c = 0; c < 6; ++c) dofs[static_cast<std::size_t>(c)] = d.dof(s.a, c);
      if constexpr (kWithMatrix) {
        const Matrix6 k = spring_ground_stiffness(s.local_stiffness, s.frame);
        f(dofs, &k);
      } else {
        f(dofs, static_cast<const Matrix6*>(nullptr));
      }
    } else {
      std::array<std::int64_t, 12> dofs{};
      for (int c = 0; c < 6; ++c) {
        dofs[static_cast<std::size_t>(c)] = d.dof(s.a, c);
        dofs[static_cast<std::size_t>(6 + c)] = d.dof(s.b, c);
      }
      if constexpr (kWithMatrix) {
        const Mat12 k = spring_pair_stiffness(s.local_stiffness, s.frame);
        f(dofs, &k);
      } else {
        f(dofs, static_cast<const Mat12*>(nullptr));
      }
    }
  }
  auto solid = [&]<class E>(const SolidElement& e) {
    constexpr int n = E::num_nodes;
    std::array<std::int64_t, 3 * n> dofs{};
    for (int a = 0; a < n; ++a)
      for (int c = 0; c < 3; ++c) dofs[static_cast<std::size_t>(3 * a + c)] = d.dof(e.nodes[a], c);
    if constexpr (kWithMatrix) {
      const IsotropicMaterial& mat = m.solid_materials()[static_cast<std::size_t>(e.material)];
      SolidMatrix<n> k;
      solid_stiffness<E>(solid_coordinates<E>(m, e), mat.lame_lambda_pa(), mat.shear_modulus_pa(), k);
      f(dofs, &k);
    } else {
      f(dofs, static_cast<const SolidMatrix<n>*>(nullptr));
    }
  };
  for (const SuperelementInstance& s : m.superelements()) {
    std::vector<std::int64_t> dofs;
    dofs.reserve(static_cast<std::size_t>(s.body->num_boundary_dofs()));
    for (NodeId n : s.nodes)
      for (int c = 0; c < d.num_dofs(n); ++c) dofs.push_back(d.dof(n, c));
    if constexpr (kWithMatrix) {
      const Eigen::MatrixXd k = superelement_global_stiffness(s);
      f(dofs, &k);
    } else {
      f(dofs, static_cast<const Eigen::MatrixXd*>(nullptr));
    }
  }
  for (const SolidElement& e : m.solids()) {
    switch (e.type) {
      case SolidType::Tet4:
        solid.template operator()<Tet4>(e);
        break;
      case SolidType::Tet10:
        solid.template operator()<Tet10>(e);
        break;
      case SolidType::Hex8:
        solid.template operator()<Hex8>(e);
        break;
      case SolidType::Hex20:
        solid.template operator()<Hex20>(e);
        break;
    }
  }
}

}  // namespace pkm::fem
