// VTK lives in postproc/ only.
#include "postproc/leg_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "fem/element_results.hpp"
#include "postproc/vtk_xml_file.hpp"

namespace pkm::postproc {

namespace {

vtkNew<vtkDoubleArray> scalar_array(const std::string& name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfTuples(n);
  a->Fill(0.0);
  return a;
}

// Nodal stress of the solid elements, averaged over the elements sharing a node (point
// data stress_Pa as a VTK symmetric tensor XX YY ZZ XY YZ XZ, and von_mises_Pa); nodes of
// no solid element get zeros.
void add_solid_stress(vtkUnstructuredGrid& grid, const fem::Model& m, const fem::DofMap& dofs, const Eigen::VectorXd& u,
                      const std::string& suffix) {
  const auto n = static_cast<vtkIdType>(m.num_nodes());
  const Eigen::MatrixXd nodal = fem::averaged_nodal_stress(m, dofs, u, n);
  vtkNew<vtkDoubleArray> stress, mises;
  stress->SetName(("stress_Pa" + suffix).c_str());
  stress->SetNumberOfComponents(6);
  stress->SetNumberOfTuples(n);
  mises->SetName(("von_mises_Pa" + suffix).c_str());
  mises->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const core::Vector6 s = nodal.col(i);
    // fem order xx yy zz yz xz xy -> VTK XX YY ZZ XY YZ XZ.
    stress->SetTuple6(i, s[0], s[1], s[2], s[5], s[3], s[4]);
    mises->SetValue(i, fem::von_mises(s));
  }
  grid.GetPointData()->AddArray(stress);
  grid.GetPointData()->AddArray(mises);
}

void add_points(vtkUnstructuredGrid& grid, const fem::Model& m) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(m.num_nodes()));
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    const auto& p = m.nodes()[n].position;
    points->SetPoint(static_cast<vtkIdType>(n), p.x(), p.y(), p.z());
  }
  grid.SetPoints(points);
}

int vtk_cell_type(fem::SolidType t) {
  switch (t) {
    case fem::SolidType::Tet4:
      return VTK_TETRA;
    case fem::SolidType::Tet10:
      return VTK_QUADRATIC_TETRA;
    case fem::SolidType::Hex8:
      return VTK_HEXAHEDRON;
    case fem::SolidType::Hex20:
      return VTK_QUADRATIC_HEXAHEDRON;
  }
  return VTK_QUADRATIC_TETRA;
}

// The cells in the order beams, springs (a vertex when grounded), rigid segments, solids,
// with per cell part_id, element_kind (0 beam, 1 spring, 2 rigid, 3 solid) and the beam's
// outer radius (a drawing aid: ParaView draws the tubes at their real size; 0 for the rest).
void add_cells(vtkUnstructuredGrid& grid, const mesh::LegFeModel& leg) {
  const fem::Model& m = leg.model;
  vtkNew<vtkIntArray> part, kind;
  part->SetName("part_id");
  kind->SetName("element_kind");
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("section_outer_radius_m");
  for (std::size_t b = 0; b < m.beams().size(); ++b) {
    const vtkIdType ids[2] = {m.beams()[b].a, m.beams()[b].b};
    grid.InsertNextCell(VTK_LINE, 2, ids);
    part->InsertNextValue(leg.beam_part[b]);
    kind->InsertNextValue(0);
    radius->InsertNextValue(0.5 * m.beams()[b].section.outer_diameter_m);
  }
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    const auto& sp = m.springs()[s];
    if (sp.b == fem::SpringElement::kGround) {
      const vtkIdType id = sp.a;
      grid.InsertNextCell(VTK_VERTEX, 1, &id);
    } else {
      const vtkIdType ids[2] = {sp.a, sp.b};
      grid.InsertNextCell(VTK_LINE, 2, ids);
    }
    part->InsertNextValue(leg.spring_part[s]);
    kind->InsertNextValue(1);
    radius->InsertNextValue(0.0);
  }
  for (const auto& seg : leg.rigid_segments) {
    const vtkIdType ids[2] = {seg[0], seg[1]};
    grid.InsertNextCell(VTK_LINE, 2, ids);
    part->InsertNextValue(leg.rigid_part);
    kind->InsertNextValue(2);
    radius->InsertNextValue(0.0);
  }
  // Solids: pkm::fem's node orders are VTK's (fem/solid_shapes.hpp).
  for (std::size_t e = 0; e < m.solids().size(); ++e) {
    const auto& el = m.solids()[e];
    const int n = fem::num_nodes(el.type);
    std::array<vtkIdType, 20> ids{};
    for (int k = 0; k < n; ++k) ids[static_cast<std::size_t>(k)] = el.nodes[static_cast<std::size_t>(k)];
    grid.InsertNextCell(vtk_cell_type(el.type), n, ids.data());
    part->InsertNextValue(leg.solid_part[e]);
    kind->InsertNextValue(3);
    radius->InsertNextValue(0.0);
  }
  grid.GetCellData()->AddArray(part);
  grid.GetCellData()->AddArray(kind);
  grid.GetCellData()->AddArray(radius);
}

// One load case u: nodal displacement and rotation; per beam cell the tension, the larger
// end's shear, torsion and bending moment; per spring cell |force|; solid stress and von
// Mises. Array names end in `suffix`.
void add_load_case(vtkUnstructuredGrid& grid, const fem::Model& m, const fem::DofMap& dofs, const Eigen::VectorXd& u,
                   const std::string& suffix) {
  vtkNew<vtkDoubleArray> disp, rot;
  disp->SetName(("displacement_m" + suffix).c_str());
  rot->SetName(("rotation_rad" + suffix).c_str());
  disp->SetNumberOfComponents(3);
  rot->SetNumberOfComponents(3);
  disp->SetNumberOfTuples(static_cast<vtkIdType>(m.num_nodes()));
  rot->SetNumberOfTuples(static_cast<vtkIdType>(m.num_nodes()));
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    core::Vector6 un = core::Vector6::Zero();
    const auto node = static_cast<fem::NodeId>(n);
    for (int d = 0; d < dofs.num_dofs(node); ++d) un[d] = u[dofs.dof(node, d)];
    disp->SetTuple3(static_cast<vtkIdType>(n), un[0], un[1], un[2]);
    rot->SetTuple3(static_cast<vtkIdType>(n), un[3], un[4], un[5]);
  }
  grid.GetPointData()->AddArray(disp);
  grid.GetPointData()->AddArray(rot);

  const vtkIdType num_cells = grid.GetNumberOfCells();
  const auto num_beams = static_cast<vtkIdType>(m.beams().size());
  auto axial = scalar_array("axial_force_N" + suffix, num_cells);
  auto shear = scalar_array("shear_force_N" + suffix, num_cells);
  auto torsion = scalar_array("torsion_N_m" + suffix, num_cells);
  auto bending = scalar_array("bending_moment_N_m" + suffix, num_cells);
  auto spring = scalar_array("spring_force_N" + suffix, num_cells);
  for (vtkIdType b = 0; b < num_beams; ++b) {
    const auto f = fem::beam_end_forces(m, dofs, static_cast<std::int32_t>(b), u);
    // Forces the nodes exert on the element: node b's axial force is the tension.
    axial->SetValue(b, f[6]);
    shear->SetValue(b, std::max(std::hypot(f[1], f[2]), std::hypot(f[7], f[8])));
    torsion->SetValue(b, f[9]);
    bending->SetValue(b, std::max(std::hypot(f[4], f[5]), std::hypot(f[10], f[11])));
  }
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    const core::Vector6 f = fem::spring_force(m, dofs, static_cast<std::int32_t>(s), u);
    spring->SetValue(num_beams + static_cast<vtkIdType>(s), f.head<3>().norm());
  }
  for (auto* a : {axial.Get(), shear.Get(), torsion.Get(), bending.Get(), spring.Get()}) {
    grid.GetCellData()->AddArray(a);
  }
  if (!m.solids().empty()) add_solid_stress(grid, m, dofs, u, suffix);
}

// Writes the grid with the load cases `columns`; array names get "_<case name>" appended
// unless `plain_names`.
void write_leg_grid(const std::string& path, const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                    const Eigen::MatrixXd& displacements, const std::vector<Eigen::Index>& columns,
                    const std::vector<std::string>& case_names, bool plain_names, const std::string& convention) {
  vtkNew<vtkUnstructuredGrid> grid;
  add_points(*grid, leg.model);
  add_cells(*grid, leg);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::string suffix = plain_names ? std::string() : "_" + case_names[k];
    add_load_case(*grid, leg.model, dofs, displacements.col(columns[k]), suffix);
  }
  vtkNew<vtkStringArray> parts, cases, conv;
  parts->SetName("part_names");
  for (const auto& p : leg.part_names) parts->InsertNextValue(p);
  cases->SetName("load_case_names");
  for (const auto& c : case_names) cases->InsertNextValue(c);
  conv->SetName("convention");
  conv->InsertNextValue(convention);
  grid->GetFieldData()->AddArray(parts);
  grid->GetFieldData()->AddArray(cases);
  grid->GetFieldData()->AddArray(conv);
  write_vtk_xml_atomically<vtkXMLUnstructuredGridWriter>(path, grid.Get());
}

}  // namespace

void write_leg_vtu(const std::string& path, const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                   const Eigen::MatrixXd& displacements, const std::vector<std::string>& case_names,
                   const std::string& convention) {
  if (static_cast<Eigen::Index>(case_names.size()) != displacements.cols()) {
    throw std::invalid_argument(
        fmt::format("write_leg_vtu: {} case names for {} load cases", case_names.size(), displacements.cols()));
  }
  if (displacements.rows() != dofs.size()) {
    throw std::invalid_argument(
        fmt::format("write_leg_vtu: {} displacement rows for {} DOFs", displacements.rows(), dofs.size()));
  }
  std::vector<Eigen::Index> columns;
  for (Eigen::Index c = 0; c < displacements.cols(); ++c) columns.push_back(c);
  write_leg_grid(path, leg, dofs, displacements, columns, case_names, false, convention);
}

void write_leg_vtu(const std::string& path, const mesh::LegFeModel& leg, const fem::StaticAnalysis& analysis,
                   const fem::StaticSolution& solution, const std::vector<std::string>& case_names,
                   const std::string& convention) {
  write_leg_vtu(path, leg, analysis.dofs(), solution.displacements, case_names, convention);
}

void write_leg_vtu_single_case(const std::string& path, const mesh::LegFeModel& leg,
                               const fem::StaticAnalysis& analysis, const fem::StaticSolution& solution,
                               Eigen::Index load_case, const std::string& case_name, const std::string& convention) {
  if (load_case < 0 || load_case >= solution.displacements.cols()) {
    throw std::invalid_argument(
        fmt::format("write_leg_vtu_single_case: load case {} of {}", load_case, solution.displacements.cols()));
  }
  write_leg_grid(path, leg, analysis.dofs(), solution.displacements, {load_case}, {case_name}, true, convention);
}

void write_leg_vtu_single_case(const std::string& path, const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                               const Eigen::MatrixXd& displacements, Eigen::Index load_case,
                               const std::string& case_name, const std::string& convention) {
  if (load_case < 0 || load_case >= displacements.cols()) {
    throw std::invalid_argument(
        fmt::format("write_leg_vtu_single_case: load case {} of {}", load_case, displacements.cols()));
  }
  write_leg_grid(path, leg, dofs, displacements, {load_case}, {case_name}, true, convention);
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  core::write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const auto& e : entries) {
      fmt::print(out, "    <DataSet timestep=\"{:.17g}\" part=\"0\" name=\"{}\" file=\"{}\"/>\n", e.timestep, e.name,
                 e.file);
    }
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace pkm::postproc
