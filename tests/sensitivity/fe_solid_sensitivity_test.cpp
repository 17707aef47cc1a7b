// The reduced solid leg's adjoint derivatives (links as superelements, E and nu on the fields
// recovered from their boundaries) against central finite differences of the leg rebuilt at
// each perturbed input, its superelements condensed anew for E and nu; the tube's section
// derivatives of a link body against central differences of the body's mesh morphed onto the
// new tube and condensed again, and against beam theory, for rigid and distributing faces; and
// Euler's theorem.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include "../analytic/random_poses.hpp"
#include "analytic/physical_parameters.hpp"
#include "casefile/case_file.hpp"
#include "direct_differentiation.hpp"
#include "fem/superelement.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "mesh/link_body.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/pose_evaluation.hpp"
#include "pipeline/superelement_store.hpp"
#include "sensitivity/condensed_body.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"
#include "sensitivity/uncertainty.hpp"
#include "sensitivity_fd.hpp"

namespace pkm::sensitivity {
namespace {

// The homes with a coarse link mesh (4 mm tet10): the superelements are condensed in memory.
casefile::CaseFile coarse_home(geometry::Configuration conf, const std::string& faces = "rigid") {
  const std::string home = conf == geometry::Configuration::I ? "config1_home.toml" : "config3_home.toml";
  return casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + home,
                             {"fe.element_size_mm=4", "fe.face_coupling=\"" + faces + "\""});
}

const pipeline::SensitivityModels kReduced{false, false, false, PoseHold::coordinates, true};

std::vector<Response> reduced_responses(const casefile::CaseFile& c, const geometry::LegState& s) {
  const auto state = geometry::inverse_kinematics(c.mechanism, s.coordinates);
  return pipeline::case_sensitivity(c, state, kReduced).at(0).responses;
}

// The body's mesh carried onto the tube (D', d') of length L' by the radial map
// r' = d'/2 + (r - d/2) (D' - d') / (D - d), angle kept, and the axial map x' = x L'/L (the tip
// node with it), and condensed again.
fem::Superelement morphed_body(const mesh::LinkBody& body, double outer, double inner, double length) {
  mesh::LinkBodyModel m = mesh::build_link_body_model(body);
  const double ro = 0.5 * body.outer_diameter_m, ri = 0.5 * body.inner_diameter_m;
  const double stretch = length / body.length_m;
  for (fem::NodeId n : m.mesh_nodes) {
    const fem::Vec3 x = m.model.node(n).position;
    const double r = std::hypot(x.y(), x.z());
    const double r_new = 0.5 * inner + (r - ri) * (0.5 * outer - 0.5 * inner) / (ro - ri);
    m.model.set_node_position(n, fem::Vec3(x.x() * stretch, x.y() * r_new / r, x.z() * r_new / r));
  }
  m.model.set_node_position(m.tip, fem::Vec3(length, 0.0, 0.0));
  const std::array<fem::NodeId, 2> boundary{m.root, m.tip};
  return fem::condense_to_superelement(m.model, boundary, "morphed link body");
}

// While it lives, the process's superelement store builds a link body that differs from one of
// `bases` (bodies of the case) by less than 1 % in its length or its tube's diameters, and in
// nothing else, by morphing that body's mesh: the leg rebuilt at a perturbed link length or
// section keeps its tubes' topology.
class MorphedLinks {
 public:
  explicit MorphedLinks(std::vector<mesh::LinkBody> bases) {
    pipeline::superelement_cache().set_link_builder(
        [bases = std::move(bases)](const mesh::LinkBody& body) -> std::optional<fem::Superelement> {
          const auto near = [](double x, double y) { return std::abs(x - y) <= 0.01 * y; };
          for (const mesh::LinkBody& base : bases) {
            if (!near(body.length_m, base.length_m) || !near(body.outer_diameter_m, base.outer_diameter_m) ||
                !near(body.inner_diameter_m, base.inner_diameter_m))
              continue;
            mesh::LinkBody b = body;  // the body's material, mesh options and coupling
            b.length_m = base.length_m;
            b.outer_diameter_m = base.outer_diameter_m;
            b.inner_diameter_m = base.inner_diameter_m;
            if (mesh::identity(b) == mesh::identity(body)) return std::nullopt;  // the base itself
            return morphed_body(b, body.outer_diameter_m, body.inner_diameter_m, body.length_m);
          }
          return std::nullopt;
        });
  }
  ~MorphedLinks() { pipeline::superelement_cache().set_link_builder({}); }
  MorphedLinks(const MorphedLinks&) = delete;
  MorphedLinks& operator=(const MorphedLinks&) = delete;
};

// The link bodies of the reduced leg of case `c` at `state`, which MorphedLinks morphs.
std::vector<mesh::LinkBody> case_link_bodies(const casefile::CaseFile& c, const geometry::LegState& state) {
  casefile::FeSpec fe = c.fe;
  fe.discretisation = casefile::FeDiscretisation::solid_reduced;
  std::vector<mesh::LinkBody> bodies;
  for (const auto& limb : state.limbs) {
    bodies.push_back(mesh::link_body(limb.link_length_m, pipeline::leg_properties(c, fe),
                                     pipeline::solid_options(fe, fem::Vec3::Zero())));
  }
  return bodies;
}

// The bar of the FE legs against central differences: 1e-6 of the derivative plus the
// difference's rounding u cond(K) ||K|| / h.
testing::FdTolerance fe_leg_tolerance() {
  testing::FdTolerance tol;
  tol.eps = 1.1e-16;
  tol.scale_with_condition = true;
  return tol;
}

TEST(FeSolidReducedSensitivity, AdjointDerivativesEqualCentralDifferencesOfTheRebuiltLeg) {
  // The bar of the FE beam leg (fe_leg_tolerance). Every input: E, nu, Ksp, Krp, the drive, D and d and the
  // architecture (the leg rebuilt on the bodies' meshes morphed to the perturbed section or link length: MorphedLinks);
  // A and Iz (not used: exactly zero both ways).
  pipeline::use_superelement_folder("");
  const testing::FdTolerance tol = fe_leg_tolerance();
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = coarse_home(conf);
    std::vector<geometry::LegState> states{casefile::resolve_state(c)};
    for (const auto& s : analytic::testing::random_states(conf, 20, 23)) states.push_back(s);
    const MorphedLinks morphed(case_link_bodies(c, states.front()));
    const InputValues v = pipeline::case_inputs(c);
    testing::Worst worst;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto exact = reduced_responses(c, states[i]);
      worst.merge(testing::expect_matches_central_differences(
          exact, v,
          [&](const InputValues& x) { return reduced_responses(pipeline::case_with_inputs(c, x), states[i]); },
          fmt::format("fe_solid_reduced, configuration {}, pose {}", geometry::to_string(conf), i), tol));
    }
    std::cout << fmt::format(
        "[ figures  ] fe_solid_reduced, configuration {}: largest |adjoint - central| / |adjoint| = {:.2e} "
        "(physical inputs), {:.2e} (architecture) where the difference resolves the derivative to 1e-7 (home and 20 "
        "random poses)\n",
        geometry::to_string(conf), worst.physical, worst.geometric);
  }
}

TEST(FeSolidReducedSensitivity, WithDistributingFacesTheAdjointEqualsCentralDifferencesAtTheHomes) {
  // The links' end faces tied by the distributing coupling: D and d carry the RBE3 map's term
  // (sensitivity/condensed_body.hpp). Every input against the leg rebuilt (morphed
  // bodies) at both homes, with the bar above.
  pipeline::use_superelement_folder("");
  const testing::FdTolerance tol = fe_leg_tolerance();
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = coarse_home(conf, "distributing");
    const auto state = casefile::resolve_state(c);
    const auto bases = case_link_bodies(c, state);
    ASSERT_EQ(bases.front().coupling, mesh::FaceCoupling::distributing);
    const MorphedLinks morphed(bases);
    const InputValues v = pipeline::case_inputs(c);
    const auto exact = reduced_responses(c, state);
    for (const auto& r : exact) {
      EXPECT_TRUE(std::isfinite(r.derivative[slot(Input::link_outer_diameter)])) << r.name;
      EXPECT_TRUE(std::isfinite(r.derivative[slot(Input::link_inner_diameter)])) << r.name;
    }
    const auto worst = testing::expect_matches_central_differences(
        exact, v, [&](const InputValues& x) { return reduced_responses(pipeline::case_with_inputs(c, x), state); },
        fmt::format("fe_solid_reduced, distributing faces, configuration {} home", geometry::to_string(conf)), tol);
    std::cout << fmt::format(
        "[ figures  ] fe_solid_reduced, distributing faces, configuration {} home: largest |adjoint - central| / "
        "|adjoint| = {:.2e} (physical inputs), {:.2e} (architecture)\n",
        geometry::to_string(conf), worst.physical, worst.geometric);
  }
}

// The largest |dS/dp - five-point central difference| of the body morphed to p +- h, p +- 2h
// (h = 5e-3 p) over sqrt(S_ii S_jj) / p, for p = D, d and L, each entry checked against `bar`.
double worst_against_morphed_body(const mesh::LinkBody& body, const fem::Superelement& s,
                                  const LinkBodyShapeDerivatives& exact, double bar, const std::string& label) {
  const double dd = body.outer_diameter_m, di = body.inner_diameter_m, ll = body.length_m;
  const auto five_point = [&](int which, double p) {
    const double h = 5e-3 * p;
    const auto at = [&](double step) {
      return morphed_body(body, dd + (which == 0 ? step : 0.0), di + (which == 1 ? step : 0.0),
                          ll + (which == 2 ? step : 0.0))
          .stiffness;
    };
    return Eigen::MatrixXd((-at(2 * h) + 8.0 * at(h) - 8.0 * at(-h) + at(-2 * h)) / (12.0 * h));
  };
  const std::array<std::tuple<const Eigen::MatrixXd*, Eigen::MatrixXd, const char*, double>, 3> checks{
      {{&exact.outer, five_point(0, dd), "D", dd},
       {&exact.inner, five_point(1, di), "d", di},
       {&exact.length, five_point(2, ll), "L", ll}}};
  double worst = 0.0;
  for (const auto& [a, b, what, p] : checks) {
    for (Eigen::Index i = 0; i < 12; ++i) {
      for (Eigen::Index j = 0; j < 12; ++j) {
        const double scale = std::sqrt(s.stiffness(i, i) * s.stiffness(j, j)) / p;
        const double e = std::abs((*a)(i, j) - b(i, j)) / scale;
        worst = std::max(worst, e);
        EXPECT_LE(e, bar) << label << ": dS(" << i << ", " << j << ")/d" << what << ": " << (*a)(i, j) << " vs "
                          << b(i, j);
      }
    }
  }
  return worst;
}

TEST(FeSolidReducedSensitivity, TheLinkBodysShapeDerivativeIsTheMorphedBodysCentralDifferenceAndBeamTheory) {
  // The 280 mm link body, tet10 2 mm, rigid faces, and tet10 3 mm, distributing faces. (1)
  // dS/dD, dS/dd and dS/dL against the five-point central difference of the body morphed to
  // D +- h, D +- 2h (likewise d, L), h = 5e-3 of the value. The condensed bending entries carry
  // a rounding of ~1e-9 of themselves (measured: a two-point difference at h = 3e-5 D is off by
  // 3e-5, at 1e-4 D by 7e-6, i.e. 1e-9 / (h / D)); the stencil's is ~3e-7 at this step and its
  // truncation ~(h / D)^4, so the bar is 1e-6 of sqrt(S_ii S_jj) / p per entry. With
  // distributing faces the RBE3 map's lever arms and polar tensor move with the section, and
  // without their term (condensed_body.hpp) dS/dD and dS/dd are off by up to 1.3 of that scale. (2) The tip
  // block with the root held (axial EA/L, torsion GJ/L): elasticities in D, d and L against beam
  // theory's 2 D^2 / (D^2 - d^2), 4 D^4 / (D^4 - d^4), their d counterparts and -1, within the
  // element's error (the stiffnesses themselves are within 4e-4 at 2 mm; bar 3e-3).
  mesh::LinkBody body;
  body.element_size_m = 2e-3;
  const double dd = body.outer_diameter_m, di = body.inner_diameter_m, ll = body.length_m;
  const fem::Superelement s0 = mesh::condense_link_body(body);
  const auto exact = link_body_shape_derivatives(s0, dd, di, mesh::FaceCoupling::rigid);
  const double worst = worst_against_morphed_body(body, s0, exact, 1e-6, "rigid faces");
  // Beam theory: the tip block (DOFs 6..11) is the cantilever's stiffness with the root held.
  const double a2 = dd * dd - di * di, a4 = std::pow(dd, 4) - std::pow(di, 4);
  const struct {
    Eigen::Index dof;
    const char* name;
    double el_outer, el_inner;
  } closed[] = {{6, "axial", 2 * dd * dd / a2, -2 * di * di / a2},
                {9, "torsion", 4 * std::pow(dd, 4) / a4, -4 * std::pow(di, 4) / a4}};
  for (const auto& c : closed) {
    const double k = s0.stiffness(c.dof, c.dof);
    const double el_d = exact.outer(c.dof, c.dof) * dd / k, el_i = exact.inner(c.dof, c.dof) * di / k;
    const double el_l = exact.length(c.dof, c.dof) * ll / k;
    EXPECT_NEAR(el_d, c.el_outer, 3e-3 * std::abs(c.el_outer)) << c.name;
    EXPECT_NEAR(el_i, c.el_inner, 3e-3 * std::abs(c.el_inner)) << c.name;
    EXPECT_NEAR(el_l, -1.0, 3e-3) << c.name;
    std::cout << fmt::format(
        "[ figures  ] link body tet10 2 mm, {}: d ln k / d ln D = {:.5f} (beam theory {:.5f}), d ln k / d ln d = "
        "{:.5f} ({:.5f}), d ln k / d ln L = {:.5f} (-1)\n",
        c.name, el_d, c.el_outer, el_i, c.el_inner, el_l);
  }
  std::cout << fmt::format(
      "[ figures  ] link body, rigid faces (2 mm): largest |adjoint - central| of dS/dD, dS/dd, dS/dL over "
      "sqrt(S_ii S_jj)/p = {:.2e}\n",
      worst);
  mesh::LinkBody spread = body;
  spread.coupling = mesh::FaceCoupling::distributing;
  spread.element_size_m = 3e-3;
  const fem::Superelement s1 = mesh::condense_link_body(spread);
  const auto exact1 = link_body_shape_derivatives(s1, dd, di, mesh::FaceCoupling::distributing);
  const double worst1 = worst_against_morphed_body(spread, s1, exact1, 1e-6, "distributing faces");
  std::cout << fmt::format(
      "[ figures  ] link body, distributing faces (3 mm): largest |adjoint - central| of dS/dD, dS/dd, dS/dL over "
      "sqrt(S_ii S_jj)/p = {:.2e}\n",
      worst1);
}

TEST(FeSolidReducedSensitivity, TheDistributingFacesTermIsTheCentralDifferenceOfABodyWithItsReferencesOffTheFaces) {
  // In the link bodies the references sit at their faces' centroids and the D, d and L
  // velocities leave them still, so the RBE3 map's translational rows, d theta x (x_ref - xbar)
  // + theta x (v_ref - vbar) (sensitivity/condensed_body.hpp), hardly enter. Here a
  // 40 mm body (tet10 4 mm, distributing faces) has both references moved off their faces (by
  // 2 to 3 mm across and along the axis), and a smooth velocity field moves every node, the
  // references too. dS against the five-point central difference of the body on its nodes moved
  // by +-h v, +-2h v and condensed again. h = 0.01 moves the nodes by about 0.2 % of an element;
  // the difference converges as h^4 (1.4e-5 of sqrt(S_ii S_jj) at h = 0.1, 9.0e-7 at 0.05,
  // 2.3e-8 at 0.02, 1.5e-9 at 0.01); bar 1e-6 per entry. Without the translational rows the
  // difference is 5.4e-2.
  mesh::LinkBody b;
  b.length_m = 0.04;
  b.element_size_m = 4e-3;
  b.coupling = mesh::FaceCoupling::distributing;
  const mesh::LinkBodyModel base = mesh::build_link_body_model(b);
  mesh::LinkBodyModel m = base;
  m.model.set_node_position(m.root, fem::Vec3(-0.002, 0.003, -0.001));
  m.model.set_node_position(m.tip, fem::Vec3(0.042, -0.002, 0.0025));
  const auto velocity = [](const fem::Vec3& x) {
    return fem::Vec3(0.2 * x.y() + 5.0 * x.x() * x.z(), 0.1 * x.x() - 30.0 * x.y() * x.z(),
                     0.15 * x.z() + 4.0 * x.x() * x.y());
  };
  const std::array<fem::NodeId, 2> boundary{m.root, m.tip};
  const auto condensed_at = [&](double step) {
    mesh::LinkBodyModel moved = m;
    for (std::size_t n = 0; n < m.model.nodes().size(); ++n) {
      const fem::Vec3& x = m.model.nodes()[n].position;
      moved.model.set_node_position(static_cast<fem::NodeId>(n), x + step * velocity(x));
    }
    return fem::condense_to_superelement(moved.model, boundary, "offset body");
  };
  const fem::Superelement s = condensed_at(0.0);
  const fem::Model body = condensed_body_model(s);
  const fem::DofMap dofs(body);
  const Eigen::MatrixXd phi =
      fem::recover_interior(s, Eigen::MatrixXd::Identity(s.num_boundary_dofs(), s.num_boundary_dofs()));
  std::vector<fem::Vec3> v;
  for (const fem::Node& n : body.nodes()) v.push_back(velocity(n.position));
  std::vector<DistributingFace> faces(2);
  for (std::size_t face = 0; face < 2; ++face) {
    faces[face].reference = s.boundary_model_nodes[face];
    faces[face].boundary_row = static_cast<Eigen::Index>(6 * face);
    const double xf = face == 0 ? 0.0 : b.length_m;
    for (std::size_t n = 0; n < body.nodes().size(); ++n) {
      if (body.nodes()[n].num_dofs == 3 && std::abs(body.nodes()[n].position.x() - xf) < 1e-9 * b.length_m)
        faces[face].nodes.push_back(static_cast<fem::NodeId>(n));
    }
    ASSERT_GT(faces[face].nodes.size(), 10U);
  }
  const Eigen::MatrixXd exact = condensed_shape_derivative(body, dofs, phi, Eigen::MatrixXd(), {}, v) +
                                distributing_faces_shape_derivative(body, dofs, phi, s.stiffness, faces, v);
  const double h = 0.01;
  const Eigen::MatrixXd fd = (-condensed_at(2 * h).stiffness + 8.0 * condensed_at(h).stiffness -
                              8.0 * condensed_at(-h).stiffness + condensed_at(-2 * h).stiffness) /
                             (12.0 * h);
  double worst = 0.0, largest = 0.0;
  for (Eigen::Index i = 0; i < 12; ++i) {
    for (Eigen::Index j = 0; j < 12; ++j) {
      const double scale = std::sqrt(s.stiffness(i, i) * s.stiffness(j, j));
      const double e = std::abs(exact(i, j) - fd(i, j)) / scale;
      worst = std::max(worst, e);
      largest = std::max(largest, std::abs(fd(i, j)) / scale);
      EXPECT_LE(e, 1e-6) << "dS(" << i << ", " << j << "): " << exact(i, j) << " vs " << fd(i, j);
    }
  }
  std::cout << fmt::format(
      "[ figures  ] a body with its references off the faces, distributing faces, a smooth velocity: largest "
      "|adjoint - central| / sqrt(S_ii S_jj) = {:.2e} (largest |dS| / sqrt(S_ii S_jj) = {:.2e})\n",
      worst, largest);
}

TEST(FeSolidReducedSensitivity, AdjointEqualsDirectDifferentiation) {
  // Direct: the pseudo-loads -dK U (each superelement's R dS R^T on its boundary, dS the body's
  // derivative in its frame) solved on the leg's factorization, K_r dU_r = T^T (-dK U), and
  // dK_ref = -K_ref dC K_ref from the reference node's dU. Against the adjoint
  // K_ref (U^T dK U) K_ref for E (dS = S/E, S linear in E at fixed nu), D and d (the bodies'
  // shape derivatives) at both homes (4 mm tet10, rigid faces).
  pipeline::use_superelement_folder("");
  for (auto conf : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto c = coarse_home(conf);
    const auto ev = testing::fe_leg_at_case_pose(c, casefile::FeDiscretisation::solid_reduced);
    const InputValues v = pipeline::case_inputs(c);
    const auto adj =
        fe_solid_reduced_stiffness_derivatives(ev->leg, ev->unit_loads, ev->condensation, v, mesh::FaceCoupling::rigid);
    const fem::DofMap dofs(ev->leg.model);
    const Eigen::MatrixXd& u = ev->unit_loads.displacements;
    for (Input input : {Input::youngs_modulus, Input::link_outer_diameter, Input::link_inner_diameter}) {
      Eigen::MatrixXd f = Eigen::MatrixXd::Zero(u.rows(), u.cols());
      for (const fem::SuperelementInstance& inst : ev->leg.model.superelements()) {
        Eigen::MatrixXd ds;
        if (input == Input::youngs_modulus) {
          ds = inst.body->stiffness / v.physical.youngs_modulus_pa;  // S is linear in E at fixed nu
        } else {
          const auto s = link_body_shape_derivatives(*inst.body, v.physical.link_outer_diameter_m,
                                                     v.physical.link_inner_diameter_m, mesh::FaceCoupling::rigid);
          ds = input == Input::link_outer_diameter ? s.outer : s.inner;
        }
        const Eigen::MatrixXd ub = fem::boundary_motion_in_body_frame(inst, dofs, u);
        const Eigen::MatrixXd fb = fem::rotate_row_blocks(inst.rotation, Eigen::MatrixXd(-ds * ub));
        Eigen::Index row = 0;
        for (const fem::NodeId n : inst.nodes)
          for (int k = 0; k < dofs.num_dofs(n); ++k) f.row(dofs.dof(n, k)) += fb.row(row++);
      }
      const core::Matrix6 direct = testing::direct_stiffness_derivative(*ev, f);
      const core::Matrix6& a = adj.dk[static_cast<std::size_t>(index(input))];
      const double err = (direct - a).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
      std::cout << fmt::format(
          "[ figures  ] fe_solid_reduced, configuration {}, d/d{}: max |direct - adjoint| / max |adjoint| = {:.2e}\n",
          geometry::to_string(conf), info(input).symbol, err);
      EXPECT_LT(err, 1e-9) << info(input).symbol;
    }
  }
}

TEST(FeSolidReducedSensitivity, StiffnessIsHomogeneousOfDegreeOneInTheModuliWithEitherFaceCoupling) {
  // The link solids are linear in E at fixed nu and the springs in Ksp, Krp and the drive:
  // the four elasticities of every entry and eigenvalue sum to 1, with rigid and with
  // distributing faces; every input is differentiated (finite), the printed A is not used.
  pipeline::use_superelement_folder("");
  for (const std::string faces : {"rigid", "distributing"}) {
    const auto c = coarse_home(geometry::Configuration::I, faces);
    const auto m = pipeline::case_sensitivity(c, casefile::resolve_state(c), kReduced).at(0);
    EXPECT_EQ(m.model, "fe_solid_reduced");
    EXPECT_EQ(m.differentiated, ModelSensitivity::all_differentiated()) << faces;
    int checked = 0;
    for (const auto& r : m.responses) {
      if (!r.differentiable || r.name == "det" || r.name == "trace_compliance" || r.name == "ksi") continue;
      for (int k = 0; k < kInputCount; ++k)
        EXPECT_TRUE(std::isfinite(r.derivative[static_cast<std::size_t>(k)]))
            << faces << ": " << r.name << " / " << info(static_cast<Input>(k)).symbol;
      // Euler: sum_p p dR/dp = R, to 1e-8 of R plus the rounding of an FE K's entries and
      // eigenvalues, u cond(K) ||K|| (sensitivity_fd.hpp), which dominates for a small coupling.
      double sum = 0.0;
      for (Input i : {Input::s_joint_stiffness, Input::r_joint_stiffness, Input::servo_torsional_stiffness,
                      Input::youngs_modulus})
        sum += r.elasticity[slot(i)] * r.value;
      EXPECT_NEAR(sum, r.value, 1e-8 * std::abs(r.value) + testing::rounding(m.responses, r, 1.1e-16, true))
          << faces << ": " << r.name;
      EXPECT_EQ(r.derivative[slot(Input::link_area)], 0.0) << r.name;  // printed A: not used by an FE leg
      ++checked;
    }
    EXPECT_GT(checked, 15) << faces;
  }
}

}  // namespace
}  // namespace pkm::sensitivity

namespace pkm::sensitivity {
namespace {

TEST(FeSolidReducedSensitivity, MonteCarloReusesTheSuperelementsAndEqualsTheFirstOrderForASmallSpread) {
  // +-0.2 % on Ksp and Krp, uniform: the reduced solid leg's samples reuse its superelements
  // and the responses are linear over the spread, so the Monte Carlo sd is the first-order sd
  // to its sampling error (3/sqrt(2N) = 4.7 % at N = 2000) and the mean is the centre's to
  // 3 sd/sqrt(N). An uncertain E changes the link bodies: the first order only (no samples).
  pipeline::use_superelement_folder("");
  auto c = coarse_home(geometry::Configuration::I);
  UncertaintySpec spec;
  spec.monte_carlo_samples = 2000;
  spec.seed = 11;
  spec.inputs = {{Input::s_joint_stiffness, Distribution::interval, 2.495e8, 2.505e8, "Ksp"},
                 {Input::r_joint_stiffness, Distribution::interval, 0.7984e8, 0.8016e8, "Krp"}};
  const auto state = casefile::resolve_state(c);
  const auto u = pipeline::case_uncertainty(c, state, kReduced, spec).at(0);
  ASSERT_EQ(u.model, "fe_solid_reduced");
  const double n = spec.monte_carlo_samples;
  int checked = 0;
  for (const auto& b : u.bands) {
    EXPECT_EQ(b.samples, spec.monte_carlo_samples) << b.name;
    if (!(b.first_order_sd > 1e-9 * std::abs(b.centre))) continue;  // a response these inputs do not move
    ++checked;
    EXPECT_NEAR(b.mc_sd / b.first_order_sd, 1.0, 3.0 / std::sqrt(2.0 * n)) << b.name;
    EXPECT_NEAR(b.mc_mean, b.centre, 3.0 * b.first_order_sd / std::sqrt(n)) << b.name;
  }
  EXPECT_GT(checked, 8);
  spec.inputs.push_back({Input::youngs_modulus, Distribution::interval, 0.99 * c.physical.youngs_modulus_pa,
                         1.01 * c.physical.youngs_modulus_pa, "E"});
  for (const auto& b : pipeline::case_uncertainty(c, state, kReduced, spec).at(0).bands) {
    EXPECT_EQ(b.samples, 0) << b.name;
    if (b.name == "K11") {
      EXPECT_GT(b.first_order_sd, 0.0);
    }
  }
}

// With [sensitivity] solid_monte_carlo_samples = 3 and E and nu uncertain (they change the link
// bodies), the reduced solid leg draws the first 3 of the samples, each with its link bodies
// condensed anew for their stiffness only: its Monte Carlo is the mean, sd and extremes of the
// leg rebuilt at each drawn sample through the case's own path (E and nu set, the bodies from
// the store with their recovery), to 1e-9. The bodies' meshes stay (materials), so the samples'
// mean is the first order at the samples' mean inputs to their second order (relative spreads
// <= 2.4e-2: 1e-4; det, of degree 6 in E, 2e-3).
TEST(FeSolidReducedSensitivity, WithSolidMonteCarloSamplesEachSampleCondensesItsLinkBodiesAnew) {
  pipeline::use_superelement_folder("");
  const auto c = coarse_home(geometry::Configuration::I);
  const double e = c.physical.youngs_modulus_pa;
  UncertaintySpec spec;
  spec.monte_carlo_samples = 30;
  spec.solid_monte_carlo_samples = 3;
  spec.seed = 3;
  spec.inputs = {{Input::youngs_modulus, Distribution::interval, 0.99 * e, 1.01 * e, "E"},
                 {Input::poisson_ratio, Distribution::normal, 0.3, 0.002, "nu"}};
  const auto state = casefile::resolve_state(c);
  const auto u = pipeline::case_uncertainty(c, state, kReduced, spec).at(0);
  ASSERT_EQ(u.model, "fe_solid_reduced");
  auto first = spec;
  first.monte_carlo_samples = 3;
  const auto samples = draw_samples(first, pipeline::case_inputs(c));
  ASSERT_EQ(samples.size(), 3u);
  casefile::FeSpec fe = c.fe;
  fe.discretisation = casefile::FeDiscretisation::solid_reduced;
  std::array<core::Matrix6, kInputCount> none;
  for (auto& d : none) d.setZero();
  std::map<std::string, std::vector<double>> rebuilt;
  double mean_e = 0.0, mean_nu = 0.0;
  for (const auto& sample : samples) {
    auto x = c;
    x.physical.youngs_modulus_pa = sample.inputs.physical.youngs_modulus_pa;
    x.fe.poisson_ratio = sample.inputs.poisson_ratio;
    fe.poisson_ratio = x.fe.poisson_ratio;
    mean_e += x.physical.youngs_modulus_pa / 3.0;
    mean_nu += x.fe.poisson_ratio / 3.0;
    const auto pose = pipeline::evaluate_pose(x, state, {x.analytic, {fe}});
    for (const auto& r : stiffness_responses(pose.fe.front()->stiffness, none, pipeline::case_inputs(x)))
      rebuilt[r.name].push_back(r.value);
  }
  const auto at_centre = reduced_responses(c, state);
  int checked = 0;
  for (const auto& b : u.bands) {
    const auto it = rebuilt.find(b.name);
    const auto r =
        std::find_if(at_centre.begin(), at_centre.end(), [&](const Response& x) { return x.name == b.name; });
    if (it == rebuilt.end() || it->second.size() != 3 || r == at_centre.end() || !r->differentiable) continue;
    std::vector<double> x = it->second;
    std::sort(x.begin(), x.end());
    const double mean = (x[0] + x[1] + x[2]) / 3.0;
    double ss = 0.0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    const double scale = std::abs(mean);
    EXPECT_EQ(b.samples, 3) << b.name;
    EXPECT_NEAR(b.mc_mean, mean, 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_sd, std::sqrt(ss / 2.0), 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_min, x.front(), 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_max, x.back(), 1e-9 * scale) << b.name;
    const double first_order = r->value + r->derivative[slot(Input::youngs_modulus)] * (mean_e - e) +
                               r->derivative[slot(Input::poisson_ratio)] * (mean_nu - 0.3);
    // det is of degree 6 in E: its second order is 15 (dE/E)^2 <= 1.5e-3.
    EXPECT_NEAR(mean, first_order, (b.name == "det" ? 2e-3 : 1e-4) * scale) << b.name;
    ++checked;
  }
  EXPECT_GT(checked, 8);
}

}  // namespace
}  // namespace pkm::sensitivity
