// The solid leg model (three Gmsh tet10 tubes tied to the joints) against the Timoshenko
// beam model of the same leg: converged, the six eigenvalues of the 6x6 agree within 1 %
// Slow: three solid meshes up to ~200k DOFs.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <filesystem>

#include "analytic/stiffness_model.hpp"
#include "casefile/case_file.hpp"
#include "core/matrix6.hpp"
#include "fem/error.hpp"
#include "fem/richardson.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "postproc/leg_vtk.hpp"

namespace pkm {
namespace {

using core::Matrix6;
using core::Vector6;

Vector6 eigenvalues(const Matrix6& k) {
  return Eigen::SelfAdjointEigenSolver<Matrix6>(k).eigenvalues();
}

struct Leg {
  casefile::CaseFile c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  geometry::LegState st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  // Homogenised about O, as the paper's K10 (entries of one unit, eigenvalues comparable).
  Matrix6 k(const casefile::FeSpec& fe) const {
    const auto r = pipeline::evaluate_fe(c, fe, st, analytic::StiffnessMatrix{});
    return analytic::homogenise(r->condensation.stiffness, analytic::Homogenisation::divide,
                                c.mechanism.platform_side_m);
  }
  casefile::FeSpec solid(double size_m, mesh::FaceCoupling coupling = mesh::FaceCoupling::rigid) const {
    casefile::FeSpec fe = c.fe;
    fe.discretisation = casefile::FeDiscretisation::solid;
    fe.solid.element = fem::SolidType::Tet10;
    fe.solid.element_size_m = size_m;
    fe.solid.coupling = coupling;
    return fe;
  }
};

TEST(SolidLeg, ConvergedEigenvaluesMatchTheTimoshenkoBeamModelWithinOnePercent) {
  const Leg leg;
  casefile::FeSpec beam = leg.c.fe;
  beam.discretisation = casefile::FeDiscretisation::beam;
  beam.beam_theory = fem::BeamTheory::Timoshenko;
  const Vector6 reference = eigenvalues(leg.k(beam));
  const double ratio = 1.5;
  std::array<Vector6, 3> levels;
  for (int l = 0; l < 3; ++l)
    levels[static_cast<std::size_t>(l)] = eigenvalues(leg.k(leg.solid(5e-3 / std::pow(ratio, l))));
  for (int i = 0; i < 6; ++i) {
    const auto e = fem::richardson(levels[0][i], levels[1][i], levels[2][i], ratio);
    EXPECT_TRUE(e.monotone) << "eigenvalue " << i + 1;
    EXPECT_NEAR(e.extrapolated, reference[i], 0.01 * reference[i]) << "eigenvalue " << i + 1;
    EXPECT_NEAR(levels[2][i], reference[i], 0.01 * reference[i]) << "eigenvalue " << i + 1 << " at h = 2.2 mm";
  }
}

TEST(SolidLeg, VtkHoldsQuadraticTetrahedraWithStressAndVonMises) {
  const Leg leg;
  const auto r = pipeline::evaluate_fe(leg.c, leg.solid(6e-3), leg.st, analytic::StiffnessMatrix{});
  const auto path = (std::filesystem::temp_directory_path() / "pkmfem_solid_leg_test.vtu").string();
  const std::vector<std::string> names(postproc::kUnitLoadNames.begin(), postproc::kUnitLoadNames.end());
  postproc::write_leg_vtu(path, r->leg, *r->analysis, r->unit_loads, names, "about O");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  vtkIdType tets = 0;
  for (vtkIdType i = 0; i < g->GetNumberOfCells(); ++i) tets += g->GetCellType(i) == VTK_QUADRATIC_TETRA ? 1 : 0;
  EXPECT_EQ(tets, static_cast<vtkIdType>(r->leg.model.solids().size()));
  vtkDataArray* stress = g->GetPointData()->GetArray("stress_Pa_Fz");
  vtkDataArray* mises = g->GetPointData()->GetArray("von_mises_Pa_Fz");
  ASSERT_NE(stress, nullptr);
  ASSERT_NE(mises, nullptr);
  EXPECT_EQ(stress->GetNumberOfComponents(), 6);
  // Von Mises recomputed from the tensor read back (VTK order XX YY ZZ XY YZ XZ).
  double largest = 0.0;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); i += 101) {
    const double* t = stress->GetTuple6(i);
    const double vm = std::sqrt(
        0.5 * ((t[0] - t[1]) * (t[0] - t[1]) + (t[1] - t[2]) * (t[1] - t[2]) + (t[2] - t[0]) * (t[2] - t[0])) +
        3.0 * (t[3] * t[3] + t[4] * t[4] + t[5] * t[5]));
    EXPECT_NEAR(mises->GetTuple1(i), vm, 1e-9 * (vm + 1.0));
    largest = std::max(largest, vm);
  }
  EXPECT_GT(largest, 0.0);
  std::filesystem::remove(path);
}

TEST(SolidLeg, DistributingFaceCouplingIsSofterThanRigidAndWithinOnePercentOfIt) {
  // Same mesh, two face couplings. Every rigid motion of a face satisfies the RBE3
  // equations, so the rigid model is the distributing one with more constraints: by the
  // principle of minimum potential energy K_rigid - K_distributing is positive
  // semi-definite. The two differ only by the ovalling of the end faces, local to the ends
  // of 10 mm tubes some 250 mm long: every eigenvalue within 1 %.
  const Leg leg;
  const Matrix6 rigid = leg.k(leg.solid(4e-3, mesh::FaceCoupling::rigid));
  const Matrix6 distributing = leg.k(leg.solid(4e-3, mesh::FaceCoupling::distributing));
  EXPECT_LT((distributing - distributing.transpose()).norm(), 1e-8 * distributing.norm());
  const Vector6 gap = eigenvalues(0.5 * (rigid + rigid.transpose()) - 0.5 * (distributing + distributing.transpose()));
  EXPECT_GT(gap.minCoeff(), -1e-9 * rigid.norm()) << "K_rigid - K_distributing has eigenvalue " << gap.minCoeff();
  const Vector6 er = eigenvalues(rigid), ed = eigenvalues(distributing);
  for (int i = 0; i < 6; ++i) {
    std::printf("eigenvalue %d: rigid %.6e distributing %.6e (%+.3f %%)\n", i + 1, er[i], ed[i],
                100.0 * (ed[i] / er[i] - 1.0));
    EXPECT_LE(ed[i], er[i] * (1.0 + 1e-9)) << "eigenvalue " << i + 1;
    EXPECT_NEAR(ed[i], er[i], 0.01 * er[i]) << "eigenvalue " << i + 1;
  }
}

}  // namespace
}  // namespace pkm
