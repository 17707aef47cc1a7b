// The workspace .vtp read back with VTK's own XML reader: every array present, right sizes
// and values.
#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

#include "geometry/workspace.hpp"
#include "postproc/point_cloud_vtk.hpp"

namespace pkm::postproc {
namespace {

TEST(PointCloudVtk, RoundTripThroughVtkXmlReader) {
  const auto p = geometry::tian2019_parameters();
  geometry::WorkspaceOptions o;
  o.configuration = geometry::Configuration::I;
  o.samples = 20000;
  o.box = geometry::default_workspace_box(p, o.configuration);
  const auto r = geometry::sample_workspace(p, o);
  ASSERT_GT(r.points.size(), 10U);
  const auto path = (std::filesystem::temp_directory_path() / "pkmfem_ws_roundtrip.vtp").string();
  write_workspace_vtp(path, o, r);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(r.points.size()));
  EXPECT_EQ(poly->GetNumberOfVerts(), static_cast<vtkIdType>(r.points.size()));
  for (const char* name : {"alpha_rad", "beta_rad", "zc_m"}) {
    vtkDataArray* a = poly->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(r.points.size()));
  }
  vtkDataArray* beta = poly->GetPointData()->GetArray("beta_rad");
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); i += 97) {
    double x[3];
    poly->GetPoint(i, x);
    const auto& pt = r.points[static_cast<std::size_t>(i)];
    EXPECT_EQ(x[0], pt.tip.x());
    EXPECT_EQ(x[2], pt.tip.z());
    EXPECT_EQ(beta->GetTuple1(i), pt.q[1]);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pkm::postproc
