// The leg's .vtu read back with VTK's own XML reader: every array present with the right
// sizes, and the reference node's displacement under each unit load equal to the column of
// the compliance of the consistent analytic model (an independent computation).
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/LU>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analytic/stiffness_model.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "postproc/leg_vtk.hpp"
#include "tests/support/temp_folder.hpp"

namespace pkm {
namespace {

TEST(LegVtk, RoundTripThroughVtkXmlReader) {
  const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  casefile::FeSpec fe = c.fe;
  fe.beam_theory = fem::BeamTheory::EulerBernoulli;
  const auto r = pipeline::evaluate_fe(c, fe, st, analytic::StiffnessMatrix{});
  const auto dir = pkm::testing::fresh_temp_folder("leg-vtk");
  const std::vector<std::string> names(postproc::kUnitLoadNames.begin(), postproc::kUnitLoadNames.end());
  const std::string path = (dir / "leg.vtu").string();
  postproc::write_leg_vtu(path, r->leg, *r->analysis, r->unit_loads, names, "about O, frame O");

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  const auto& m = r->leg.model;
  ASSERT_EQ(g->GetNumberOfPoints(), static_cast<vtkIdType>(m.num_nodes()));
  const auto cells = static_cast<vtkIdType>(m.beams().size() + m.springs().size() + r->leg.rigid_segments.size());
  ASSERT_EQ(g->GetNumberOfCells(), cells);
  vtkDataArray* part = g->GetCellData()->GetArray("part_id");
  ASSERT_NE(part, nullptr);
  auto* part_names = vtkStringArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("part_names"));
  ASSERT_NE(part_names, nullptr);
  EXPECT_EQ(part_names->GetNumberOfValues(), static_cast<vtkIdType>(r->leg.part_names.size()));
  EXPECT_EQ(part_names->GetValue(static_cast<vtkIdType>(part->GetTuple1(0))), "limb1_link");

  // The consistent model's compliance about O (physical units) gives the reference node's
  // displacement and rotation under each unit wrench.
  analytic::ModelOptions o = analytic::default_options(analytic::ModelKind::consistent);
  o.homogenisation = analytic::Homogenisation::none;
  const auto an =
      analytic::evaluate_stiffness(analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m), st);
  const Eigen::Matrix<double, 6, 6> compliance = an.stiffness.k.inverse();
  const auto ref = static_cast<vtkIdType>(r->leg.reference_node);
  for (std::size_t j = 0; j < 6; ++j) {
    vtkDataArray* u = g->GetPointData()->GetArray(("displacement_m_" + names[j]).c_str());
    vtkDataArray* th = g->GetPointData()->GetArray(("rotation_rad_" + names[j]).c_str());
    ASSERT_NE(u, nullptr) << names[j];
    ASSERT_NE(th, nullptr) << names[j];
    EXPECT_EQ(u->GetNumberOfComponents(), 3);
    EXPECT_EQ(u->GetNumberOfTuples(), g->GetNumberOfPoints());
    for (const char* a : {"axial_force_N_", "bending_moment_N_m_", "spring_force_N_"}) {
      vtkDataArray* arr = g->GetCellData()->GetArray((a + names[j]).c_str());
      ASSERT_NE(arr, nullptr) << a << names[j];
      EXPECT_EQ(arr->GetNumberOfTuples(), cells);
    }
    const double scale = compliance.col(static_cast<Eigen::Index>(j)).cwiseAbs().maxCoeff();
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(u->GetComponent(ref, k), compliance(k, static_cast<Eigen::Index>(j)), 1e-6 * scale);
      EXPECT_NEAR(th->GetComponent(ref, k), compliance(k + 3, static_cast<Eigen::Index>(j)), 1e-6 * scale);
    }
  }

  // The load-case collection.
  std::vector<postproc::PvdEntry> entries;
  for (std::size_t k = 0; k < names.size(); ++k)
    entries.push_back({static_cast<double>(k), "leg_" + names[k] + ".vtu", names[k]});
  postproc::write_pvd((dir / "leg.pvd").string(), entries);
  std::ifstream in(dir / "leg.pvd");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<DataSet timestep=\"5\" part=\"0\" name=\"Mz\" file=\"leg_Mz.vtu\"/>"), std::string::npos)
      << text.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pkm
