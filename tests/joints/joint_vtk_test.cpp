// postproc::write_joint_vtu on a hand-made one-element joint (a tet10 in pkm::fem = VTK node
// order), read back with vtkXMLUnstructuredGridReader: sizes, cell type, part ids and names,
// the named per-direction arrays and every value against what was written; a stiffness
// without fields is refused.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "joints/bonded_extraction.hpp"
#include "postproc/joint_vtk.hpp"
#include "tests/support/temp_folder.hpp"

namespace pkm::postproc {
namespace {

mesh::JointMesh one_tet() {
  mesh::JointMesh j;
  const fem::Vec3 c[4] = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}, {0, 0, 1e-3}};
  for (const auto& p : c) j.mesh.nodes.push_back(p);
  // Mid-edge nodes (0,1) (1,2) (2,0) (0,3) (1,3) (2,3).
  for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}})
    j.mesh.nodes.push_back(0.5 * (c[a] + c[b]));
  std::array<std::int32_t, 20> e{};  // tet10 uses the first 10
  for (int i = 0; i < 10; ++i) e[static_cast<std::size_t>(i)] = i;
  j.mesh.elements.push_back(e);
  j.element_part = {1};
  j.part_names = {"stud", "housing"};
  j.mounting_nodes = {0, 1, 2};
  j.loaded_nodes = {3};
  return j;
}

joints::JointStiffness fields(const mesh::JointMesh& j) {
  joints::JointStiffness s;
  s.direction_ids = mesh::directions_of(mesh::JointType::spherical);  // radial, axial
  s.stiffness_n_per_m = {2e7, 5e8};
  const auto n = static_cast<Eigen::Index>(j.mesh.nodes.size());
  s.displacement_m.resize(3 * n, 2);
  s.von_mises_pa.resize(n, 2);
  for (Eigen::Index i = 0; i < 3 * n; ++i) {
    s.displacement_m(i, 0) = 1e-9 * static_cast<double>(i + 1);
    s.displacement_m(i, 1) = -2e-9 * static_cast<double>(i + 1);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    s.von_mises_pa(i, 0) = 1e3 * static_cast<double>(i);
    s.von_mises_pa(i, 1) = 7e3 * static_cast<double>(i);
  }
  return s;
}

TEST(JointVtk, RoundTripThroughVtkXmlReader) {
  const auto j = one_tet();
  const auto s = fields(j);
  const auto dir = pkm::testing::fresh_temp_path("joint-vtk");
  const std::string path = (dir / "joint.vtu").string();
  write_joint_vtu(path, j, s, "test convention");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 10);
  ASSERT_EQ(g->GetNumberOfCells(), 1);
  EXPECT_EQ(g->GetCellType(0), VTK_QUADRATIC_TETRA);
  for (int i = 0; i < 10; ++i) {
    double p[3];
    g->GetPoint(i, p);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p[k], j.mesh.nodes[static_cast<std::size_t>(i)][k]);
  }
  vtkDataArray* part = g->GetCellData()->GetArray("part_id");
  ASSERT_NE(part, nullptr);
  EXPECT_EQ(part->GetTuple1(0), 1.0);
  auto* names = vtkStringArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("part_names"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(1), "housing");
  vtkDataArray* k = g->GetFieldData()->GetArray("stiffness_n_per_m");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->GetTuple1(1), 5e8);
  for (Eigen::Index d = 0; d < 2; ++d) {
    const std::string name = d == 0 ? "radial" : "axial";  // the VTK arrays are named by the direction
    vtkDataArray* u = g->GetPointData()->GetArray(("displacement_m_" + name).c_str());
    vtkDataArray* vm = g->GetPointData()->GetArray(("von_mises_Pa_" + name).c_str());
    ASSERT_NE(u, nullptr) << name;
    ASSERT_NE(vm, nullptr) << name;
    ASSERT_EQ(u->GetNumberOfComponents(), 3);
    for (vtkIdType i = 0; i < 10; ++i) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(u->GetComponent(i, c), s.displacement_m(3 * i + c, d));
      EXPECT_EQ(vm->GetTuple1(i), s.von_mises_pa(i, d));
    }
  }
  vtkDataArray* mounting = g->GetPointData()->GetArray("mounting");
  ASSERT_NE(mounting, nullptr);
  EXPECT_EQ(mounting->GetTuple1(2), 1.0);
  EXPECT_EQ(mounting->GetTuple1(3), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(JointVtk, StiffnessWithoutFieldsIsRefused) {
  const auto j = one_tet();
  joints::JointStiffness s;
  s.direction_ids = {mesh::JointDirection::spherical_radial};
  EXPECT_THROW(write_joint_vtu("/tmp/never.vtu", j, s, ""), std::invalid_argument);
}

// The contact writer: a hand-made contact field on two tets (the second uses a copy of a
// node of the first, as the master side of an interface does): every array value by value,
// NaN pressure and gap off the paired nodes.
joints::JointContactFields two_cell_contact_fields() {
  const auto j = one_tet();
  joints::JointContactFields f;
  f.load_n = 1000.0;
  f.direction = fem::Vec3(0, 0, -1);
  f.points = j.mesh.nodes;
  f.points.push_back(j.mesh.nodes[3]);  // point 10: a copy of node 3
  std::array<std::int32_t, 10> a{}, b{};
  for (int i = 0; i < 10; ++i) a[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)] = i;
  b[3] = 10;
  f.cells = {a, b};
  f.cell_part = {0, 1};
  const auto n = static_cast<Eigen::Index>(f.points.size());
  f.displacement_m.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) f.displacement_m(c, i) = 1e-9 * static_cast<double>(3 * i + c + 1);
  f.von_mises_pa = Eigen::VectorXd::LinSpaced(n, 1e6, 2e6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.contact_pressure_pa = Eigen::VectorXd::Constant(n, nan);
  f.gap_m = Eigen::VectorXd::Constant(n, nan);
  f.active.assign(static_cast<std::size_t>(n), 0);
  f.paired.assign(static_cast<std::size_t>(n), 0);
  f.contact_pressure_pa(3) = 2.5e8;  // paired, in contact
  f.gap_m(3) = -1e-9;
  f.active[3] = 1;
  f.paired[3] = 1;
  f.contact_pressure_pa(0) = 0.0;  // paired, open
  f.gap_m(0) = 3e-7;
  f.paired[0] = 1;
  return f;
}

TEST(JointVtk, ContactFieldsRoundTripThroughVtkXmlReader) {
  auto f = two_cell_contact_fields();
  const auto n = static_cast<Eigen::Index>(f.points.size());
  const auto dir = pkm::testing::fresh_temp_path("joint-contact-vtk");
  const std::string path = (dir / "contact.vtu").string();
  write_joint_contact_vtu(path, f, {"stud", "housing"}, "axial", "test convention");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), n);
  ASSERT_EQ(g->GetNumberOfCells(), 2);
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  g->GetCellPoints(1, npts, pts);
  ASSERT_EQ(npts, 10);
  EXPECT_EQ(pts[3], 10);
  EXPECT_EQ(g->GetCellData()->GetArray("part_id")->GetTuple1(1), 1.0);
  vtkDataArray* u = g->GetPointData()->GetArray("displacement_m");
  vtkDataArray* vm = g->GetPointData()->GetArray("von_mises_Pa");
  vtkDataArray* p = g->GetPointData()->GetArray("contact_pressure_Pa");
  vtkDataArray* gap = g->GetPointData()->GetArray("gap_m");
  vtkDataArray* act = g->GetPointData()->GetArray("contact_active");
  vtkDataArray* pair = g->GetPointData()->GetArray("contact_paired");
  for (auto* x : {u, vm, p, gap, act, pair}) ASSERT_NE(x, nullptr);
  for (vtkIdType i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(u->GetComponent(i, c), f.displacement_m(c, i));
    EXPECT_EQ(vm->GetTuple1(i), f.von_mises_pa(i));
    if (f.paired[static_cast<std::size_t>(i)] != 0) {
      EXPECT_EQ(p->GetTuple1(i), f.contact_pressure_pa(i));
      EXPECT_EQ(gap->GetTuple1(i), f.gap_m(i));
    } else {
      EXPECT_TRUE(std::isnan(p->GetTuple1(i))) << i;
      EXPECT_TRUE(std::isnan(gap->GetTuple1(i))) << i;
    }
    EXPECT_EQ(act->GetTuple1(i), f.active[static_cast<std::size_t>(i)]);
    EXPECT_EQ(pair->GetTuple1(i), f.paired[static_cast<std::size_t>(i)]);
  }
  EXPECT_EQ(g->GetFieldData()->GetArray("load_n")->GetTuple1(0), 1000.0);
  EXPECT_EQ(g->GetFieldData()->GetArray("load_direction")->GetTuple1(2), -1.0);
  auto* d = vtkStringArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("direction"));
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->GetValue(0), "axial");
  std::filesystem::remove_all(dir);
  f.gap_m.resize(3);
  EXPECT_THROW(write_joint_contact_vtu(path, f, {}, "axial", ""), std::invalid_argument);
}

// The contact tangent's drawing: one named displacement, von Mises and pressure array per unit
// load, value by value; the preload's gap and status once; the unit loads' names as field data;
// fields of different models refused.
TEST(JointVtk, TangentFieldsRoundTripThroughVtkXmlReader) {
  auto ux = two_cell_contact_fields();
  auto rx = ux;
  rx.displacement_m *= -3.0;
  rx.von_mises_pa *= 2.0;
  rx.contact_pressure_pa(3) = -4e7;  // a pressure increment may be negative
  const auto n = static_cast<Eigen::Index>(ux.points.size());
  const auto dir = pkm::testing::fresh_temp_path("joint-tangent-vtk");
  const std::string path = (dir / "tangent.vtu").string();
  write_joint_tangent_vtu(path, {ux, rx}, {"ux", "rx"}, {"stud", "housing"}, "test convention");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), n);
  ASSERT_EQ(g->GetNumberOfCells(), 2);
  for (const auto& [name, f] : {std::pair{std::string("ux"), &ux}, std::pair{std::string("rx"), &rx}}) {
    vtkDataArray* u = g->GetPointData()->GetArray(("displacement_m_" + name).c_str());
    vtkDataArray* vm = g->GetPointData()->GetArray(("von_mises_Pa_" + name).c_str());
    vtkDataArray* p = g->GetPointData()->GetArray(("contact_pressure_Pa_" + name).c_str());
    for (auto* x : {u, vm, p}) ASSERT_NE(x, nullptr) << name;
    for (vtkIdType i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(u->GetComponent(i, c), f->displacement_m(c, i));
      EXPECT_EQ(vm->GetTuple1(i), f->von_mises_pa(i));
      if (f->paired[static_cast<std::size_t>(i)] != 0) {
        EXPECT_EQ(p->GetTuple1(i), f->contact_pressure_pa(i));
      }
    }
  }
  EXPECT_EQ(g->GetPointData()->GetArray("gap_m")->GetTuple1(3), ux.gap_m(3));
  EXPECT_EQ(g->GetPointData()->GetArray("contact_active")->GetTuple1(3), 1.0);
  auto* loads = vtkStringArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("unit_loads"));
  ASSERT_NE(loads, nullptr);
  ASSERT_EQ(loads->GetNumberOfValues(), 2);
  EXPECT_EQ(loads->GetValue(1), "rx");
  std::filesystem::remove_all(dir);
  rx.points.pop_back();
  EXPECT_THROW(write_joint_tangent_vtu(path, {ux, rx}, {"ux", "rx"}, {}, ""), std::invalid_argument);
  EXPECT_THROW(write_joint_tangent_vtu(path, {ux}, {"ux", "rx"}, {}, ""), std::invalid_argument);
}

}  // namespace
}  // namespace pkm::postproc
