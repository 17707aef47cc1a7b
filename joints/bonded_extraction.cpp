#include "joints/bonded_extraction.hpp"

#include <chrono>

#include "core/stopwatch.hpp"
#include "fem/element_results.hpp"

namespace pkm::joints {

JointStiffness extract_bonded_stiffness(const mesh::JointMesh& joint, bool with_fields) {
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::JointModel jm = mesh::make_bonded_joint_model(joint);
  fem::StaticAnalysis analysis(jm.model);
  JointStiffness s;
  s.condensation = analysis.condense(jm.reference);
  s.num_dofs = analysis.dofs().size();
  s.directions = joint.directions;
  s.direction_ids = joint.direction_ids;
  const fem::Mat3 ctt = s.condensation.compliance.topLeftCorner<3, 3>();
  for (const fem::Vec3& d : joint.directions) s.stiffness_n_per_m.push_back(1.0 / d.dot(ctt * d));
  if (with_fields) {
    std::vector<fem::LoadCase> cases;
    for (std::size_t k = 0; k < joint.directions.size(); ++k) {
      core::Vector6 f = core::Vector6::Zero();
      f.head<3>() = joint.directions[k];
      cases.push_back({mesh::name(joint.direction_ids[k]), {{jm.reference, f}}});
    }
    const fem::StaticSolution sol = analysis.solve(cases);
    const auto nn = static_cast<Eigen::Index>(joint.mesh.nodes.size());
    const auto nc = static_cast<Eigen::Index>(cases.size());
    s.displacement_m.resize(3 * nn, nc);
    s.von_mises_pa.setZero(nn, nc);
    for (Eigen::Index c = 0; c < nc; ++c) {
      for (Eigen::Index i = 0; i < nn; ++i) {
        s.displacement_m.block<3, 1>(3 * i, c) =
            analysis.displacement(sol, jm.mesh_nodes[static_cast<std::size_t>(i)], c).head<3>();
      }
      // Model node ids of the mesh nodes are 0..n-1: make_bonded_joint_model adds them first.
      s.von_mises_pa.col(c) = fem::nodal_von_mises(jm.model, analysis.dofs(), sol.displacements.col(c), nn);
    }
  }
  s.solve_seconds = core::seconds_since(t0);
  return s;
}

}  // namespace pkm::joints
