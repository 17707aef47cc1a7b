#include "mesh/joint_drawing.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>

#include "fem/error.hpp"

namespace pkm::mesh {

DrawnJoint draw_joint_unit_loads(std::shared_ptr<const fem::Superelement> joint, JointType type) {
  const fem::Superelement& s = *joint;
  if (s.boundary_num_dofs.size() != 2 || s.boundary_num_dofs[0] != 6 || s.boundary_num_dofs[1] != 6) {
    throw fem::InputError(fmt::format("draw_joint_unit_loads: {} is not a joint's pair of 6-DOF nodes", s.name));
  }
  DrawnJoint out;
  LegFeModel reduced;
  const fem::NodeId mount = reduced.model.add_node(s.boundary_positions[kJointMountNode], 6);
  const fem::NodeId link = reduced.model.add_node(s.boundary_positions[kJointLinkNode], 6);
  const std::array<fem::NodeId, 2> nodes{mount, link};
  reduced.model.add_superelement(joint, nodes, fem::Mat3::Identity());
  reduced.reference_node = link;
  reduced.part_names = {type == JointType::spherical ? "S joint" : "R joint"};
  reduced.superelement_part = {0};

  std::vector<int> loaded{0, 1, 2};
  out.case_names = {"Fx", "Fy", "Fz"};
  if (type == JointType::revolute) {
    loaded.insert(loaded.end(), {3, 5});
    out.case_names.insert(out.case_names.end(), {"Mx", "Mz"});
  }
  const Eigen::Matrix<double, 6, 6> k_ll =
      s.stiffness.block<6, 6>(s.boundary_offset(kJointLinkNode), s.boundary_offset(kJointLinkNode));
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(k_ll);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
    throw fem::FemError(fmt::format("draw_joint_unit_loads: {}: the link block is not positive definite", s.name));
  }
  const fem::DofMap dofs(reduced.model);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(dofs.size(), static_cast<Eigen::Index>(loaded.size()));
  for (std::size_t c = 0; c < loaded.size(); ++c) {
    Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
    f[loaded[c]] = 1.0;
    const Eigen::Matrix<double, 6, 1> ul = ldlt.solve(f);
    for (int d = 0; d < 6; ++d) u(dofs.dof(link, d), static_cast<Eigen::Index>(c)) = ul[d];
  }
  out.drawn = expand_reduced_leg(reduced, dofs, u);
  return out;
}

}  // namespace pkm::mesh
