// A batch with the legs whose joints are the bonded joint solids (fe_beam_joint_solids,
// fe_solid_reduced_joint_solids) beside the beam leg, on coarse joint and link meshes: each
// record's K is the beam leg built here directly from joint superelements condensed here (no
// case file, no cache), the joints and links are built once per process, the report's
// eigenvalue changes are those of the records, and the legs are drawn for ParaView.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <filesystem>
#include <limits>

#include "batch/batch_runner.hpp"
#include "batch/report_data.hpp"
#include "batch/result_store.hpp"
#include "batch_test_support.hpp"
#include "casefile/case_file.hpp"
#include "core/matrix6.hpp"
#include "fem/static_analysis.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "mesh/joint_superelement.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"

namespace {

using namespace pkm;
using core::Matrix6;

const std::string kStudy = R"(
[fe]
solid_element = "tet10"
element_size_mm = 6.0

[joints.mesh]
element_size_mm = 3.0
interface_element_size_mm = 1.5

[study]
models = ["fe_beam", "fe_beam_joint_solids", "fe_solid_reduced_joint_solids"]
check_limits = false

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [2, 3]

[study.outputs]
vtk = true
solid_reduced_vtk_stride = 3
)";

TEST(BatchJointSolids, RecordsAreTheLegWithTheJointSuperelementsAndTheReportGivesTheEigenvalueChange) {
  const std::string cache = test::fresh_dir("joint_solids_cache");
  pipeline::use_superelement_folder(cache);
  const auto c = casefile::parse_case(test::config1_with_study(kStudy), "joint_solids_test.toml");
  const std::string dir = test::fresh_dir("joint_solids");
  const auto summary = batch::run_batch(c, dir, {});
  EXPECT_EQ(summary.ok, 6U);
  EXPECT_EQ(pipeline::superelement_cache().stats().built, 4);  // the S and R joints, the 280 and 260 mm links

  // The joints condensed here from the same options, and the beam leg built around them.
  std::array<mesh::JointBody, 2> bodies;
  bodies[0].type = mesh::JointType::spherical;
  bodies[1].type = mesh::JointType::revolute;
  for (auto& b : bodies) {
    for (mesh::JointMeshOptions* m : {&b.spherical.mesh, &b.revolute.mesh}) {
      m->element_size_m = 3.0e-3;
      m->interface_element_size_m = 1.5e-3;
    }
  }
  mesh::LegFeProperties props = pipeline::fe_properties(c);
  props.s_joint_matrix = mesh::joint_stiffness_matrix(mesh::condense_joint_body(bodies[0]), bodies[0].type);
  props.r_joint_matrix = mesh::joint_stiffness_matrix(mesh::condense_joint_body(bodies[1]), bodies[1].type);

  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 6U);
  std::array<double, 6> lo{}, hi{};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& [key, r] : records) {
    const auto& m = r["models"]["fe_beam_joint_solids"];
    EXPECT_EQ(m["joint_springs"], "bonded_solids");
    EXPECT_EQ(r["models"]["fe_beam"]["joint_springs"], "along_link");
    geometry::PoseCoordinates q;
    q.configuration = geometry::Configuration::I;
    for (std::size_t i = 0; i < 3; ++i) q.q[i] = r["q"][i].get<double>();
    const auto st = geometry::inverse_kinematics(c.mechanism, q);
    mesh::LegBeamOptions o = pipeline::beam_options(c.fe, Eigen::Vector3d::Zero());
    o.joint_springs = mesh::JointRepresentation::bonded_solids;
    const auto leg = mesh::build_leg_beam_model(st, props, o);
    fem::StaticAnalysis analysis(leg.model);
    const Matrix6 direct = analysis.condense(leg.reference_node).stiffness;
    const Matrix6 recorded = test::matrix_of(m["k"]);
    // The record is homogenised (divide by a = 0.28 m): undo it for the comparison.
    Eigen::Matrix<double, 6, 1> h;
    h << 1, 1, 1, 0.28, 0.28, 0.28;
    const Matrix6 physical = h.asDiagonal() * recorded * h.asDiagonal();
    EXPECT_LT((physical - direct).cwiseAbs().maxCoeff(), 1e-9 * direct.cwiseAbs().maxCoeff()) << key;

    const Eigen::Matrix<double, 6, 1> solids = test::ascending_eigenvalues(recorded);
    const Eigen::Matrix<double, 6, 1> springs =
        test::ascending_eigenvalues(test::matrix_of(r["models"]["fe_beam"]["k"]));
    const Eigen::Matrix<double, 6, 1> change = (solids - springs).cwiseQuotient(springs.cwiseAbs());
    for (std::size_t i = 0; i < 6; ++i) {
      lo[i] = std::min(lo[i], change[static_cast<Eigen::Index>(i)]);
      hi[i] = std::max(hi[i], change[static_cast<Eigen::Index>(i)]);
    }
  }

  batch::ReportInput in = test::report_input(dir);
  const auto data = batch::report_data(in);
  const auto& eig = data["sets"][0]["fe_eigenvalue_change"]["fe_beam_joint_solids:fe_beam"];
  ASSERT_EQ(eig.size(), 6U);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(eig[i]["n"].get<int>(), 6);
    EXPECT_NEAR(eig[i]["min"].get<double>(), lo[i], 1e-12) << "lambda" << i + 1;
    EXPECT_NEAR(eig[i]["max"].get<double>(), hi[i], 1e-12) << "lambda" << i + 1;
  }
  // The finding, on these coarse joints too: the R joint's tilt softens the three weakest
  // directions; the bonded joints' along-link stiffness (twice Table 2's) stiffens the others.
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(eig[i]["max"].get<double>(), -0.05) << "lambda" << i + 1;
  for (std::size_t i = 3; i < 6; ++i) EXPECT_GT(eig[i]["min"].get<double>(), 0.1) << "lambda" << i + 1;

  for (const char* pvd : {"grid.pvd", "grid.beam_joint_solids.pvd", "grid.solid_reduced_joint_solids.pvd"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/vtk/" + pvd)) << pvd;
}

}  // namespace
