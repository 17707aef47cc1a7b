// VTK lives in postproc/ only.
#include "postproc/joint_vtk.hpp"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fmt/format.h>
#include <array>
#include <stdexcept>
#include <utility>

#include "postproc/vtk_xml_file.hpp"

namespace pkm::postproc {

void write_joint_vtu(const std::string& path, const mesh::JointMesh& joint, const joints::JointStiffness& stiffness,
                     const std::string& convention) {
  const auto n = static_cast<vtkIdType>(joint.mesh.nodes.size());
  const auto nd = static_cast<Eigen::Index>(stiffness.direction_ids.size());
  if (stiffness.displacement_m.rows() != 3 * n || stiffness.displacement_m.cols() != nd ||
      stiffness.von_mises_pa.rows() != n || stiffness.von_mises_pa.cols() != nd) {
    throw std::invalid_argument(fmt::format(
        "write_joint_vtu({}): the stiffness has no fields for this mesh ({} nodes, {} directions; displacement {}x{}, "
        "von Mises {}x{}): extract it with with_fields = true",
        path, n, nd, stiffness.displacement_m.rows(), stiffness.displacement_m.cols(), stiffness.von_mises_pa.rows(),
        stiffness.von_mises_pa.cols()));
  }
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& p = joint.mesh.nodes[static_cast<std::size_t>(i)];
    points->SetPoint(i, p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(joint.mesh.elements.size()));
  vtkNew<vtkIntArray> part;
  part->SetName("part_id");
  std::array<vtkIdType, 10> ids{};
  for (std::size_t e = 0; e < joint.mesh.elements.size(); ++e) {
    for (std::size_t k = 0; k < 10; ++k) ids[k] = joint.mesh.elements[e][k];
    grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids.data());
    part->InsertNextValue(joint.element_part[e]);
  }
  grid->GetCellData()->AddArray(part);

  for (Eigen::Index d = 0; d < nd; ++d) {
    const std::string name = mesh::name(stiffness.direction_ids[static_cast<std::size_t>(d)]);
    vtkNew<vtkDoubleArray> disp, mises;
    disp->SetName(("displacement_m_" + name).c_str());
    disp->SetNumberOfComponents(3);
    disp->SetNumberOfTuples(n);
    mises->SetName(("von_mises_Pa_" + name).c_str());
    mises->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
      disp->SetTuple3(i, stiffness.displacement_m(3 * i, d), stiffness.displacement_m(3 * i + 1, d),
                      stiffness.displacement_m(3 * i + 2, d));
      mises->SetValue(i, stiffness.von_mises_pa(i, d));
    }
    grid->GetPointData()->AddArray(disp);
    grid->GetPointData()->AddArray(mises);
  }
  for (const auto& [name, set] :
       {std::pair{"mounting", &joint.mounting_nodes}, std::pair{"loaded", &joint.loaded_nodes}}) {
    vtkNew<vtkIntArray> flag;
    flag->SetName(name);
    flag->SetNumberOfTuples(n);
    flag->Fill(0);
    for (std::int32_t i : *set) flag->SetValue(i, 1);
    grid->GetPointData()->AddArray(flag);
  }

  vtkNew<vtkStringArray> parts, dirs, conv;
  parts->SetName("part_names");
  for (const auto& p : joint.part_names) parts->InsertNextValue(p);
  dirs->SetName("direction_names");
  for (const auto d : stiffness.direction_ids) dirs->InsertNextValue(mesh::name(d));
  conv->SetName("convention");
  conv->InsertNextValue(convention);
  vtkNew<vtkDoubleArray> k;
  k->SetName("stiffness_n_per_m");
  for (double v : stiffness.stiffness_n_per_m) k->InsertNextValue(v);
  grid->GetFieldData()->AddArray(parts);
  grid->GetFieldData()->AddArray(dirs);
  grid->GetFieldData()->AddArray(k);
  grid->GetFieldData()->AddArray(conv);
  write_vtk_xml_atomically<vtkXMLUnstructuredGridWriter>(path, grid.Get());
}

namespace {

// The contact model's sizes agree: points, the three-component displacement, the point arrays,
// the cells' parts.
bool consistent(const joints::JointContactFields& f) {
  const auto n = static_cast<Eigen::Index>(f.points.size());
  return f.displacement_m.rows() == 3 && f.displacement_m.cols() == n && f.von_mises_pa.size() == n &&
         f.contact_pressure_pa.size() == n && f.gap_m.size() == n && f.active.size() == f.points.size() &&
         f.paired.size() == f.points.size() && f.cell_part.size() == f.cells.size();
}

// The contact model's mesh: its points, tet10 cells and cell data part_id.
vtkSmartPointer<vtkUnstructuredGrid> contact_mesh_grid(const joints::JointContactFields& f) {
  const auto n = static_cast<vtkIdType>(f.points.size());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& p = f.points[static_cast<std::size_t>(i)];
    points->SetPoint(i, p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(f.cells.size()));
  vtkNew<vtkIntArray> part;
  part->SetName("part_id");
  std::array<vtkIdType, 10> ids{};
  for (std::size_t e = 0; e < f.cells.size(); ++e) {
    for (std::size_t k = 0; k < 10; ++k) ids[k] = f.cells[e][k];
    grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids.data());
    part->InsertNextValue(f.cell_part[e]);
  }
  grid->GetCellData()->AddArray(part);
  return grid;
}

void add_point_vectors(vtkUnstructuredGrid& grid, const std::string& name, const Eigen::MatrixXd& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(v.cols());
  for (Eigen::Index i = 0; i < v.cols(); ++i) a->SetTuple3(i, v(0, i), v(1, i), v(2, i));
  grid.GetPointData()->AddArray(a);
}

void add_point_scalars(vtkUnstructuredGrid& grid, const std::string& name, const Eigen::VectorXd& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfTuples(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a->SetValue(i, v(i));
  grid.GetPointData()->AddArray(a);
}

void add_point_flags(vtkUnstructuredGrid& grid, const joints::JointContactFields& f) {
  for (const auto& [name, v] : {std::pair{"contact_active", &f.active}, std::pair{"contact_paired", &f.paired}}) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v->size()));
    for (std::size_t i = 0; i < v->size(); ++i) a->SetValue(static_cast<vtkIdType>(i), (*v)[i]);
    grid.GetPointData()->AddArray(a);
  }
}

void add_field_strings(vtkUnstructuredGrid& grid, const char* name, const std::vector<std::string>& values) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  for (const auto& v : values) a->InsertNextValue(v);
  grid.GetFieldData()->AddArray(a);
}

}  // namespace

void write_joint_contact_vtu(const std::string& path, const joints::JointContactFields& f,
                             const std::vector<std::string>& part_names, const std::string& direction,
                             const std::string& convention) {
  if (!consistent(f)) {
    throw std::invalid_argument(
        fmt::format("write_joint_contact_vtu({}): fields of inconsistent sizes for {} points", path, f.points.size()));
  }
  const auto grid = contact_mesh_grid(f);
  add_point_vectors(*grid, "displacement_m", f.displacement_m);
  add_point_scalars(*grid, "von_mises_Pa", f.von_mises_pa);
  add_point_scalars(*grid, "contact_pressure_Pa", f.contact_pressure_pa);
  add_point_scalars(*grid, "gap_m", f.gap_m);
  add_point_flags(*grid, f);
  add_field_strings(*grid, "part_names", part_names);
  add_field_strings(*grid, "direction", {direction});
  vtkNew<vtkDoubleArray> load, ld;
  load->SetName("load_n");
  load->InsertNextValue(f.load_n);
  ld->SetName("load_direction");
  for (int k = 0; k < 3; ++k) ld->InsertNextValue(f.direction(k));
  grid->GetFieldData()->AddArray(load);
  grid->GetFieldData()->AddArray(ld);
  add_field_strings(*grid, "convention", {convention});
  write_vtk_xml_atomically<vtkXMLUnstructuredGridWriter>(path, grid.Get());
}

void write_joint_tangent_vtu(const std::string& path, const std::vector<joints::JointContactFields>& columns,
                             const std::vector<std::string>& column_names, const std::vector<std::string>& part_names,
                             const std::string& convention) {
  if (columns.empty() || columns.size() != column_names.size())
    throw std::invalid_argument(
        fmt::format("write_joint_tangent_vtu({}): {} fields for {} names", path, columns.size(), column_names.size()));
  for (const auto& c : columns) {
    if (!consistent(c) || c.points.size() != columns[0].points.size() || c.cells.size() != columns[0].cells.size())
      throw std::invalid_argument(
          fmt::format("write_joint_tangent_vtu({}): fields of inconsistent sizes (not one contact model)", path));
  }
  const auto grid = contact_mesh_grid(columns[0]);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    add_point_vectors(*grid, "displacement_m_" + column_names[i], columns[i].displacement_m);
    add_point_scalars(*grid, "von_mises_Pa_" + column_names[i], columns[i].von_mises_pa);
    add_point_scalars(*grid, "contact_pressure_Pa_" + column_names[i], columns[i].contact_pressure_pa);
  }
  add_point_scalars(*grid, "gap_m", columns[0].gap_m);
  add_point_flags(*grid, columns[0]);
  add_field_strings(*grid, "part_names", part_names);
  add_field_strings(*grid, "unit_loads", column_names);
  add_field_strings(*grid, "convention", {convention});
  write_vtk_xml_atomically<vtkXMLUnstructuredGridWriter>(path, grid.Get());
}

}  // namespace pkm::postproc
