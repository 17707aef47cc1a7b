// VTK lives in postproc/ only.
#include "postproc/point_cloud_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <stdexcept>

#include "postproc/vtk_xml_file.hpp"

namespace pkm::postproc {

void write_workspace_vtp(const std::string& path, const geometry::WorkspaceOptions& o,
                         const geometry::WorkspaceResult& r) {
  const auto n = static_cast<vtkIdType>(r.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  const auto names = geometry::coordinate_names(o.configuration);
  std::array<vtkNew<vtkDoubleArray>, 3> q;
  for (std::size_t k = 0; k < 3; ++k) {
    q[k]->SetName(names[k]);
    q[k]->SetNumberOfTuples(n);
  }
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& pt = r.points[static_cast<std::size_t>(i)];
    points->SetPoint(i, pt.tip.x(), pt.tip.y(), pt.tip.z());
    verts->InsertNextCell(1, &i);
    for (std::size_t k = 0; k < 3; ++k) q[k]->SetValue(i, pt.q[k]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  for (auto& a : q) poly->GetPointData()->AddArray(a);

  write_vtk_xml_atomically<vtkXMLPolyDataWriter>(path, poly.Get());
}

}  // namespace pkm::postproc
