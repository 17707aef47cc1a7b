#include "sensitivity/condensed_body.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <vector>

#include "core/error.hpp"
#include "fem/solid_energy.hpp"

namespace pkm::sensitivity {

fem::Model condensed_body_model(const fem::Superelement& body) {
  if (body.model_solids.empty()) {
    throw core::Error(core::ErrorKind::internal,
                      fmt::format("FE sensitivity: superelement {} carries no interior model", body.name));
  }
  fem::Model m;
  for (std::size_t n = 0; n < body.model_positions.size(); ++n)
    (void)m.add_node(body.model_positions[n], body.model_num_dofs[n]);
  for (const auto& mat : body.model_materials) (void)m.add_solid_material(mat);
  for (const fem::SolidElement& e : body.model_solids)
    (void)m.add_solid(e.type, e.material,
                      std::span<const fem::NodeId>(e.nodes.data(), static_cast<std::size_t>(fem::num_nodes(e.type))));
  return m;
}

Eigen::MatrixXd condensed_shape_derivative(const fem::Model& m, const fem::DofMap& dofs, const Eigen::MatrixXd& phi,
                                           const Eigen::MatrixXd& forces, std::span<const RigidFace> faces,
                                           std::span<const fem::Vec3> v) {
  Eigen::MatrixXd ds = fem::solid_shape_derivative(m, dofs, phi, v);
  const Eigen::Index cols = phi.cols();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(cols, cols);  // c(i, j) = sum_n f_n(i) . (theta_j x dV_n)
  for (const RigidFace& face : faces) {
    const fem::Vec3 v_ref = v[static_cast<std::size_t>(face.reference)];
    const Eigen::MatrixXd theta = phi.middleRows(dofs.dof(face.reference, 3), 3);  // 3 x cols
    Eigen::MatrixXd txv(3, cols);
    for (const fem::NodeId n : face.nodes) {
      const fem::Vec3 dv = v[static_cast<std::size_t>(n)] - v_ref;
      if (dv.isZero(0.0)) continue;
      const Eigen::MatrixXd f = forces.middleRows(dofs.dof(n, 0), 3);  // 3 x cols
      for (Eigen::Index j = 0; j < cols; ++j) txv.col(j) = fem::Vec3(theta.col(j)).cross(dv);
      c += f.transpose() * txv;
    }
  }
  ds += c + c.transpose();
  return ds;
}

Eigen::MatrixXd distributing_faces_shape_derivative(const fem::Model& m, const fem::DofMap& dofs,
                                                    const Eigen::MatrixXd& phi, const Eigen::MatrixXd& s,
                                                    std::span<const DistributingFace> faces,
                                                    std::span<const fem::Vec3> v) {
  const Eigen::Index cols = phi.cols();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(cols, cols);
  for (const DistributingFace& face : faces) {
    const auto count = static_cast<double>(face.nodes.size());
    fem::Vec3 xbar = fem::Vec3::Zero(), vbar = fem::Vec3::Zero();
    for (const fem::NodeId n : face.nodes) {
      xbar += m.node(n).position;
      vbar += v[static_cast<std::size_t>(n)];
    }
    xbar /= count;
    vbar /= count;
    // The lever arms r_n about the centroid and their rates dr_n, once per face.
    std::vector<fem::Vec3> r, dr;
    r.reserve(face.nodes.size());
    dr.reserve(face.nodes.size());
    fem::Mat3 j = fem::Mat3::Zero(), dj = fem::Mat3::Zero();
    for (const fem::NodeId n : face.nodes) {
      r.push_back(m.node(n).position - xbar);
      dr.push_back(v[static_cast<std::size_t>(n)] - vbar);
      j += r.back().squaredNorm() * fem::Mat3::Identity() - r.back() * r.back().transpose();
      dj += 2.0 * r.back().dot(dr.back()) * fem::Mat3::Identity() - dr.back() * r.back().transpose() -
            r.back() * dr.back().transpose();
    }
    const Eigen::FullPivLU<fem::Mat3> lu(j);
    const fem::Vec3 arm = m.node(face.reference).position - xbar;
    const fem::Vec3 dv_ref = v[static_cast<std::size_t>(face.reference)] - vbar;
    Eigen::MatrixXd da(6, cols);  // (dA/ds) u_face of each column
    for (Eigen::Index c = 0; c < cols; ++c) {
      fem::Vec3 moment = fem::Vec3::Zero(), dmoment = fem::Vec3::Zero();
      for (std::size_t k = 0; k < face.nodes.size(); ++k) {
        const fem::Vec3 u = phi.col(c).segment<3>(dofs.dof(face.nodes[k], 0));
        moment += r[k].cross(u);
        dmoment += dr[k].cross(u);
      }
      const fem::Vec3 theta = lu.solve(moment);
      const fem::Vec3 dtheta = lu.solve(dmoment - dj * theta);
      da.col(c) << dtheta.cross(arm) + theta.cross(dv_ref), dtheta;
    }
    t += s.middleRows(face.boundary_row, 6).transpose() * da;
  }
  return -(t + t.transpose());
}

}  // namespace pkm::sensitivity
