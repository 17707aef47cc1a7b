#include "mesh/tube_mesher.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "fem/solid_kernel.hpp"
#include "mesh/gmsh_session.hpp"

namespace pkm::mesh {
namespace {

int gmsh_type(fem::SolidType t) {
  switch (t) {
    case fem::SolidType::Tet4:
      return 4;
    case fem::SolidType::Tet10:
      return 11;
    case fem::SolidType::Hex8:
      return 5;
    case fem::SolidType::Hex20:
      return 17;
  }
  return 0;
}

template <class E>
std::vector<Eigen::Vector3d> pkm_reference_nodes() {
  const auto a = E::node_coordinates();
  return {a.begin(), a.end()};
}

std::vector<Eigen::Vector3d> reference_nodes(int gmsh_element_type) {
  switch (gmsh_element_type) {
    case 4:
      return pkm_reference_nodes<fem::Tet4>();
    case 11:
      return pkm_reference_nodes<fem::Tet10>();
    case 5:
      return pkm_reference_nodes<fem::Hex8>();
    case 17:
      return pkm_reference_nodes<fem::Hex20>();
    default:
      throw GmshError(fmt::format("gmsh_to_pkm_order: unsupported Gmsh element type {}", gmsh_element_type));
  }
}

void build_tet_geometry(const TubeMeshOptions& o) {
  const double ro = 0.5 * o.outer_diameter_m;
  const double ri = 0.5 * o.inner_diameter_m;
  const int outer = gmsh::model::occ::addCylinder(0, 0, 0, o.length_m, 0, 0, ro);
  if (ri > 0.0) {
    const int inner = gmsh::model::occ::addCylinder(0, 0, 0, o.length_m, 0, 0, ri);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::cut({{3, outer}}, {{3, inner}}, out, map);
  }
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", o.element_size_m);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * o.element_size_m);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
}

void build_hex_geometry(const TubeMeshOptions& o) {
  if (!(o.inner_diameter_m > 0.0)) throw GmshError("mesh_tube: hex meshes need a hollow tube (inner diameter > 0)");
  const double ro = 0.5 * o.outer_diameter_m;
  const double ri = 0.5 * o.inner_diameter_m;
  using gmsh::model::occ::addPoint;
  const int centre = addPoint(0, 0, 0);
  std::array<int, 4> pin{}, pout{};
  for (int q = 0; q < 4; ++q) {
    const double phi = 0.5 * std::numbers::pi * q;
    pin[static_cast<std::size_t>(q)] = addPoint(0, ri * std::cos(phi), ri * std::sin(phi));
    pout[static_cast<std::size_t>(q)] = addPoint(0, ro * std::cos(phi), ro * std::sin(phi));
  }
  std::array<int, 4> radial{}, arc_in{}, arc_out{};
  for (int q = 0; q < 4; ++q)
    radial[static_cast<std::size_t>(q)] =
        gmsh::model::occ::addLine(pin[static_cast<std::size_t>(q)], pout[static_cast<std::size_t>(q)]);
  for (int q = 0; q < 4; ++q) {
    const auto a = static_cast<std::size_t>(q);
    const auto b = static_cast<std::size_t>((q + 1) % 4);
    arc_in[a] = gmsh::model::occ::addCircleArc(pin[a], centre, pin[b]);
    arc_out[a] = gmsh::model::occ::addCircleArc(pout[a], centre, pout[b]);
  }
  gmsh::vectorpair faces;
  std::vector<int> surfaces;
  for (int q = 0; q < 4; ++q) {
    const auto a = static_cast<std::size_t>(q);
    const auto b = static_cast<std::size_t>((q + 1) % 4);
    const int loop = gmsh::model::occ::addCurveLoop({radial[a], arc_out[a], -radial[b], -arc_in[a]});
    surfaces.push_back(gmsh::model::occ::addPlaneSurface({loop}));
    faces.push_back({2, surfaces.back()});
  }
  gmsh::model::occ::remove({{0, centre}});
  gmsh::model::occ::synchronize();
  const int nc = o.circumferential_divisions / 4;
  for (int q = 0; q < 4; ++q) {
    const auto a = static_cast<std::size_t>(q);
    gmsh::model::mesh::setTransfiniteCurve(radial[a], o.radial_divisions + 1);
    gmsh::model::mesh::setTransfiniteCurve(arc_in[a], nc + 1);
    gmsh::model::mesh::setTransfiniteCurve(arc_out[a], nc + 1);
  }
  for (int s : surfaces) {
    gmsh::model::mesh::setTransfiniteSurface(s);
    gmsh::model::mesh::setRecombine(2, s);
  }
  gmsh::vectorpair out;
  gmsh::model::occ::extrude(faces, o.length_m, 0, 0, out, {o.axial_divisions}, {}, true);
  gmsh::model::occ::synchronize();
  // The four volumes share faces; extrusion already produces a conforming mesh because the
  // sector faces share their radial curves.
}

// det J of a tet10 at its quadrature points and nodes, relative to the straight tet's.
bool tet10_valid(const SolidMesh& m, const std::array<std::int32_t, 20>& el) {
  fem::SolidCoords<10> x;
  for (int a = 0; a < 10; ++a) x.col(a) = m.nodes[static_cast<std::size_t>(el[static_cast<std::size_t>(a)])];
  const double v = (x.col(1) - x.col(0)).cross(x.col(2) - x.col(0)).dot(x.col(3) - x.col(0));
  auto ok = [&](const Eigen::Vector3d& xi) { return (x * fem::Tet10::gradients(xi)).determinant() > 0.05 * v; };
  for (const auto& q : fem::Tet10::quadrature)
    if (!ok(Eigen::Vector3d(q.xi, q.eta, q.zeta))) return false;
  for (const auto& p : fem::Tet10::node_coordinates())
    if (!ok(p)) return false;
  return true;
}

// Moves the mid-edge nodes of tet10 elements that curving inverted (or nearly) back to
// their edge midpoints; repeats while straightening a shared edge spoils a neighbour.
int straighten_invalid_tet10(SolidMesh& m) {
  constexpr std::array<std::array<int, 2>, 6> edges{{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
  int count = 0;
  for (int pass = 0; pass < 5; ++pass) {
    int changed = 0;
    for (const auto& el : m.elements) {
      if (tet10_valid(m, el)) continue;
      for (int e = 0; e < 6; ++e) {
        const auto a = static_cast<std::size_t>(el[static_cast<std::size_t>(edges[static_cast<std::size_t>(e)][0])]);
        const auto b = static_cast<std::size_t>(el[static_cast<std::size_t>(edges[static_cast<std::size_t>(e)][1])]);
        m.nodes[static_cast<std::size_t>(el[static_cast<std::size_t>(4 + e)])] = 0.5 * (m.nodes[a] + m.nodes[b]);
      }
      ++changed;
    }
    count += changed;
    if (changed == 0) return count;
  }
  return count;
}

}  // namespace

int straighten_invalid_tet10_elements(SolidMesh& mesh) {
  return mesh.type == fem::SolidType::Tet10 ? straighten_invalid_tet10(mesh) : 0;
}

void validate(const TubeMeshOptions& o) {
  const bool ok = o.outer_diameter_m > 0.0 && o.inner_diameter_m >= 0.0 && o.inner_diameter_m < o.outer_diameter_m &&
                  o.length_m > 0.0 && o.element_size_m > 0.0 && o.radial_divisions > 0 &&
                  o.circumferential_divisions >= 4 && o.circumferential_divisions % 4 == 0 && o.axial_divisions > 0;
  if (!ok) {
    throw GmshError(
        core::ErrorKind::input,
        fmt::format(
            "TubeMeshOptions: need 0 <= d_i < d_o, L > 0, size > 0, divisions > 0 (circumferential a multiple of 4); "
            "got d_o={} d_i={} L={} size={} radial={} circumferential={} axial={}",
            o.outer_diameter_m, o.inner_diameter_m, o.length_m, o.element_size_m, o.radial_divisions,
            o.circumferential_divisions, o.axial_divisions));
  }
}

std::vector<int> gmsh_to_pkm_order(int type) {
  const std::vector<Eigen::Vector3d> pkm = reference_nodes(type);
  std::string name;
  int dim = 0, order = 0, nn = 0, np = 0;
  std::vector<double> local;
  gmsh_call("getElementProperties",
            [&] { gmsh::model::mesh::getElementProperties(type, name, dim, order, nn, local, np); });
  if (nn != static_cast<int>(pkm.size())) {
    throw GmshError(fmt::format("gmsh_to_pkm_order: Gmsh type {} has {} nodes, pkm element {}", type, nn, pkm.size()));
  }
  std::vector<int> perm(pkm.size(), -1);
  for (std::size_t i = 0; i < pkm.size(); ++i) {
    for (int g = 0; g < nn; ++g) {
      const Eigen::Vector3d q(local[static_cast<std::size_t>(3 * g)], local[static_cast<std::size_t>(3 * g + 1)],
                              local[static_cast<std::size_t>(3 * g + 2)]);
      if ((q - pkm[i]).norm() < 1e-9) perm[i] = g;
    }
    if (perm[i] < 0)
      throw GmshError(fmt::format("gmsh_to_pkm_order: no Gmsh node matches pkm node {} of type {}", i, type));
  }
  return perm;
}

TubeMesh mesh_tube(const TubeMeshOptions& o) {
  validate(o);
  GmshSession session(o.verbose);
  TubeMesh result;
  result.options = o;
  result.mesh.type = o.element;
  const bool hex = o.element == fem::SolidType::Hex8 || o.element == fem::SolidType::Hex20;
  const bool quadratic = o.element == fem::SolidType::Tet10 || o.element == fem::SolidType::Hex20;
  const int type = gmsh_type(o.element);
  try {
    gmsh_call("meshing the tube", [&] {
      gmsh::model::add("tube");
      if (hex) {
        build_hex_geometry(o);
      } else {
        build_tet_geometry(o);
      }
      gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 1);
      gmsh::model::mesh::generate(3);
      if (quadratic) {
        // Mid-edge nodes on the true geometry (the few elements this inverts are
        // straightened after reading, see straighten_invalid_tet10).
        gmsh::option::setNumber("Mesh.SecondOrderLinear", o.curved ? 0 : 1);
        gmsh::model::mesh::setOrder(2);
      }
    });
  } catch (const GmshError& e) {
    // The geometry is a validated tube, so what fails here is its mesh at the sizes asked for
    // (a tet size far above the wall thickness leaves Gmsh's surface and volume meshes
    // inconsistent): the inputs' error.
    throw GmshError(core::ErrorKind::input,
                    fmt::format("the tube (outer diameter {:g} mm, inner {:g} mm: a wall of {:g} mm; length {:g} mm) "
                                "cannot be meshed {}: {}; {}",
                                o.outer_diameter_m * 1e3, o.inner_diameter_m * 1e3,
                                0.5e3 * (o.outer_diameter_m - o.inner_diameter_m), o.length_m * 1e3,
                                hex ? fmt::format("with {} radial x {} circumferential x {} axial hex elements",
                                                  o.radial_divisions, o.circumferential_divisions, o.axial_divisions)
                                    : fmt::format("with tet elements of size {:g} mm", o.element_size_m * 1e3),
                                e.what(), hex ? "other divisions may mesh it" : "a smaller element size meshes it"));
  }
  const std::vector<int> perm = gmsh_to_pkm_order(type);
  std::vector<std::size_t> etags, enodes;
  std::vector<std::size_t> ntags;
  std::vector<double> coords, params;
  gmsh_call("reading the tube mesh", [&] {
    gmsh::model::mesh::getElementsByType(type, etags, enodes);
    gmsh::model::mesh::getNodes(ntags, coords, params, -1, -1, false, false);
  });
  const std::size_t nn = perm.size();
  if (etags.empty()) throw GmshError(fmt::format("mesh_tube: Gmsh produced no elements of type {}", type));
  std::unordered_map<std::size_t, std::size_t> pos;  // gmsh tag -> coords index
  pos.reserve(ntags.size());
  for (std::size_t i = 0; i < ntags.size(); ++i) pos[ntags[i]] = i;
  std::unordered_map<std::size_t, std::int32_t> index;  // gmsh tag -> compact index (used nodes only)
  index.reserve(ntags.size());
  result.mesh.elements.resize(etags.size());
  for (std::size_t e = 0; e < etags.size(); ++e) {
    auto& el = result.mesh.elements[e];
    el.fill(-1);
    for (std::size_t i = 0; i < nn; ++i) {
      const std::size_t tag = enodes[e * nn + static_cast<std::size_t>(perm[i])];
      auto [it, fresh] = index.try_emplace(tag, static_cast<std::int32_t>(result.mesh.nodes.size()));
      if (fresh) {
        const std::size_t p = pos.at(tag);
        result.mesh.nodes.emplace_back(coords[3 * p], coords[3 * p + 1], coords[3 * p + 2]);
      }
      el[i] = it->second;
    }
  }
  if (o.element == fem::SolidType::Tet10) result.straightened_elements = straighten_invalid_tet10(result.mesh);
  const double tol = 1e-9 * o.length_m;
  for (std::size_t i = 0; i < result.mesh.nodes.size(); ++i) {
    const double x = result.mesh.nodes[i].x();
    if (std::abs(x) < tol) result.root_nodes.push_back(static_cast<std::int32_t>(i));
    if (std::abs(x - o.length_m) < tol) result.tip_nodes.push_back(static_cast<std::int32_t>(i));
  }
  return result;
}

std::vector<fem::NodeId> add_to_model(const SolidMesh& mesh, fem::Model& model, std::int32_t material) {
  std::vector<fem::NodeId> ids;
  ids.reserve(mesh.nodes.size());
  for (const fem::Vec3& p : mesh.nodes) ids.push_back(model.add_node(p, 3));
  const int n = fem::num_nodes(mesh.type);
  std::array<fem::NodeId, 20> ns{};
  for (const auto& el : mesh.elements) {
    for (int i = 0; i < n; ++i)
      ns[static_cast<std::size_t>(i)] = ids[static_cast<std::size_t>(el[static_cast<std::size_t>(i)])];
    model.add_solid(mesh.type, material, std::span<const fem::NodeId>(ns.data(), static_cast<std::size_t>(n)));
  }
  return ids;
}

TubeCantilever make_tube_cantilever(const TubeMesh& tube, const fem::IsotropicMaterial& material,
                                    TipCoupling coupling) {
  TubeCantilever c;
  const std::int32_t mat = c.model.add_solid_material(material);
  c.mesh_nodes = add_to_model(tube.mesh, c.model, mat);
  for (std::int32_t n : tube.root_nodes)
    c.model.add_support(c.mesh_nodes[static_cast<std::size_t>(n)], fem::kTranslations);
  c.reference = c.model.add_node(fem::Vec3(tube.options.length_m, 0, 0), 6);
  std::vector<fem::NodeId> tip;
  tip.reserve(tube.tip_nodes.size());
  for (std::int32_t n : tube.tip_nodes) tip.push_back(c.mesh_nodes[static_cast<std::size_t>(n)]);
  if (coupling == TipCoupling::Distributing) {
    c.model.add_distributing_coupling(c.reference, tip);
  } else {
    c.model.add_rigid_coupling(c.reference, tip);
  }
  return c;
}

}  // namespace pkm::mesh
