// The joint superelements (mesh/joint_superelement.hpp) on coarse S and R joint meshes:
// against the bonded extraction of `pkmfem joints` on the same mesh (StaticAnalysis::condense,
// an independent path), the null space of the released matrix, the cache's round trip, and in
// the assembled leg: against a monolithic model in which the six joint solids are meshed into
// the leg with their freedoms released by kinematic couplings, and the stiff-joint limit.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "analytic/subworkspace.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "core/units.hpp"
#include "fem/static_analysis.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "joints/bonded_extraction.hpp"
#include "joints/joint_extraction.hpp"
#include "mesh/joint_drawing.hpp"
#include "mesh/joint_superelement.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/leg_reduced_model.hpp"
#include "mesh/leg_solid_model.hpp"
#include "mesh/superelement_cache.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"
#include "tests/support/temp_folder.hpp"
#include "tests/support/turned_leg.hpp"

namespace pkm::mesh {
namespace {

using joints::extract_bonded_stiffness;
using joints::JointStiffness;

using core::Matrix6;

JointBody coarse(JointType type) {
  JointBody b;
  b.type = type;
  for (JointMeshOptions* m : {&b.spherical.mesh, &b.revolute.mesh}) {
    m->element_size_m = 3.0e-3;
    m->interface_element_size_m = 1.5e-3;
  }
  return b;
}

JointMesh mesh_of(const JointBody& b) {
  return b.type == JointType::spherical ? mesh_spherical_joint(b.spherical) : mesh_revolute_joint(b.revolute);
}

std::vector<int> constrained(JointType type) {
  std::vector<int> c;
  for (int i = 0; i < 6; ++i)
    if (((joint_freedoms(type) >> i) & 1U) == 0) c.push_back(i);
  return c;
}

struct Joint {
  JointMesh mesh;
  fem::Superelement superelement;
  Matrix6 matrix;
};

class JointSuperelement : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (JointType t : {JointType::spherical, JointType::revolute}) {
      auto* j = new Joint;
      j->mesh = mesh_of(coarse(t));
      j->superelement = condense_joint_mesh(j->mesh, describe(coarse(t)));
      j->matrix = joint_stiffness_matrix(j->superelement, t);
      (t == JointType::spherical ? s_ : r_) = j;
    }
  }
  static void TearDownTestSuite() {
    delete s_;
    delete r_;
  }
  static const Joint& of(JointType t) { return t == JointType::spherical ? *s_ : *r_; }
  static inline Joint* s_ = nullptr;
  static inline Joint* r_ = nullptr;
};

// Loaded as `pkmfem joints` loads the joint (mounting face held, a force through the centre with
// no moment), the released matrix has the extraction's compliance: C_cc = K_cc^-1 over the
// constrained directions c, and so 1/(d^T C_tt d) is the extracted stiffness along each d.
TEST_F(JointSuperelement, BondedGivesTheExtractedComplianceAndStiffnesses) {
  for (JointType t : {JointType::spherical, JointType::revolute}) {
    const Joint& j = of(t);
    const JointStiffness extracted = extract_bonded_stiffness(j.mesh);
    const std::vector<int> c = constrained(t);
    const auto n = static_cast<Eigen::Index>(c.size());
    Eigen::MatrixXd kcc(n, n), ccc(n, n);
    for (Eigen::Index a = 0; a < n; ++a) {
      for (Eigen::Index b = 0; b < n; ++b) {
        kcc(a, b) = j.matrix(c[static_cast<std::size_t>(a)], c[static_cast<std::size_t>(b)]);
        ccc(a, b) = extracted.condensation.compliance(c[static_cast<std::size_t>(a)], c[static_cast<std::size_t>(b)]);
      }
    }
    const Eigen::MatrixXd compliance = kcc.inverse();
    // Entries of mixed units: compare each against its own row and column scale.
    for (Eigen::Index a = 0; a < n; ++a) {
      for (Eigen::Index b = 0; b < n; ++b) {
        const double scale = std::sqrt(ccc(a, a) * ccc(b, b));
        EXPECT_LT(std::abs(compliance(a, b) - ccc(a, b)), 1e-9 * scale)
            << to_string(t) << " C(" << a << "," << b << ")";
      }
    }
    const fem::Mat3 ctt = compliance.topLeftCorner<3, 3>();
    for (std::size_t k = 0; k < extracted.directions.size(); ++k) {
      const fem::Vec3& d = extracted.directions[k];
      const double from_matrix = 1.0 / d.dot(ctt * d);
      EXPECT_NEAR(from_matrix / extracted.stiffness_n_per_m[k], 1.0, 1e-9)
          << to_string(t) << " " << mesh::name(extracted.direction_ids[k]);
    }
  }
}

// The joint superelement drawn under unit forces (mount node held, the link node loaded with no
// moment): the recovered solid is, node by node, the field of the bonded extraction on the same
// mesh under a 1 N force along each of its directions (a monolithic solve of the whole mesh).
TEST_F(JointSuperelement, TheDrawnSolidUnderAUnitForceIsTheExtractionsField) {
  for (JointType t : {JointType::spherical, JointType::revolute}) {
    const Joint& j = of(t);
    const JointStiffness extracted = extract_bonded_stiffness(j.mesh, true);
    const DrawnJoint d = draw_joint_unit_loads(std::make_shared<const fem::Superelement>(j.superelement), t);
    ASSERT_EQ(d.case_names.size(), t == JointType::spherical ? 3U : 5U);
    EXPECT_EQ(d.case_names[2], "Fz");
    const fem::Model& m = d.drawn.leg.model;
    const fem::DofMap dofs(m);
    const std::size_t nodes = j.mesh.mesh.nodes.size();
    ASSERT_EQ(m.num_nodes(), nodes + 2) << "the mount and link nodes, then every mesh node";
    double placed = 0.0;
    for (std::size_t n = 0; n < nodes; ++n)
      placed = std::max(placed, (m.node(static_cast<fem::NodeId>(n + 2)).position - j.mesh.mesh.nodes[n]).norm());
    ASSERT_EQ(placed, 0.0);
    EXPECT_EQ(m.solids().size(), j.mesh.mesh.elements.size());
    for (std::size_t k = 0; k < extracted.directions.size(); ++k) {
      const fem::Vec3& dir = extracted.directions[k];
      const Eigen::VectorXd& field = extracted.displacement_m.col(static_cast<Eigen::Index>(k));
      double worst = 0.0;
      for (std::size_t n = 0; n < nodes; ++n) {
        fem::Vec3 u = fem::Vec3::Zero();
        for (int c = 0; c < 3; ++c) {
          const fem::Vec3 uc(d.drawn.displacements(dofs.dof(static_cast<fem::NodeId>(n + 2), 0), c),
                             d.drawn.displacements(dofs.dof(static_cast<fem::NodeId>(n + 2), 1), c),
                             d.drawn.displacements(dofs.dof(static_cast<fem::NodeId>(n + 2), 2), c));
          u += dir[c] * uc;
        }
        worst = std::max(worst, (u - field.segment<3>(static_cast<Eigen::Index>(3 * n))).norm());
      }
      std::cout << to_string(t) << " drawn under a unit force " << mesh::name(extracted.direction_ids[k])
                << ": largest nodal difference to the extraction's field " << worst / field.cwiseAbs().maxCoeff()
                << " of its largest displacement\n";
      EXPECT_LT(worst, 1e-9 * field.cwiseAbs().maxCoeff())
          << to_string(t) << " " << mesh::name(extracted.direction_ids[k]);
    }
  }
}

// The freedoms (S: the rotations, R: about the pin) carry no moment, and nothing else is free:
// the released matrix is zero at them and positive definite on the constrained directions; the
// 12-DOF superelement has exactly the six rigid modes.
TEST_F(JointSuperelement, OnlyTheJointsFreedomsAreFree) {
  for (JointType t : {JointType::spherical, JointType::revolute}) {
    const Joint& j = of(t);
    for (int i = 0; i < 6; ++i) {
      if (((joint_freedoms(t) >> i) & 1U) == 0) continue;
      EXPECT_TRUE(j.matrix.row(i).isZero(0.0) && j.matrix.col(i).isZero(0.0)) << to_string(t) << " DOF " << i;
    }
    EXPECT_EQ((j.matrix - j.matrix.transpose()).cwiseAbs().maxCoeff(), 0.0);
    // Positive definite on the constrained directions: with a unit entry at each freedom the
    // eigenvalues are the constrained block's and ones.
    Matrix6 filled = j.matrix;
    for (int i = 0; i < 6; ++i)
      if (((joint_freedoms(t) >> i) & 1U) != 0) filled(i, i) = 1.0;
    const Eigen::Matrix<double, 6, 1> ev = Eigen::SelfAdjointEigenSolver<Matrix6>(filled).eigenvalues();
    EXPECT_GT(ev(0), 0.0) << to_string(t);

    const auto& se = j.superelement;
    ASSERT_EQ(se.num_boundary_dofs(), 12);
    const Eigen::Matrix<double, 12, 12> k = se.stiffness;
    const Eigen::Matrix<double, 12, 6> modes =
        fem::rigid_modes(se.boundary_positions, se.boundary_num_dofs, fem::Vec3::Zero());
    const double big = k.cwiseAbs().maxCoeff();
    EXPECT_LT((k * modes).cwiseAbs().maxCoeff(), 1e-9 * big) << to_string(t);
    const Eigen::Matrix<double, 12, 1> all =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>>(k).eigenvalues();
    EXPECT_GT(all(6), 1e-9 * big) << to_string(t) << ": a seventh zero mode";
  }
}

TEST_F(JointSuperelement, TheCacheKeepsAJointAndTellsTheTwoApart) {
  EXPECT_NE(identity(coarse(JointType::spherical)), identity(coarse(JointType::revolute)));
  JointBody other = coarse(JointType::revolute);
  other.revolute.pin_diameter_m = 6.0e-3;
  EXPECT_NE(identity(other), identity(coarse(JointType::revolute)));
  JointBody unused = coarse(JointType::revolute);
  unused.spherical.ball_diameter_m = 11.0e-3;  // an S option does not change an R joint
  EXPECT_EQ(identity(unused), identity(coarse(JointType::revolute)));

  const auto folder = pkm::testing::fresh_temp_path("joint-cache");
  Matrix6 built, read;
  {
    SuperelementCache cache(folder.string());
    built = joint_stiffness_matrix(*cache.joint(coarse(JointType::revolute)), JointType::revolute);
    EXPECT_EQ(cache.stats().built, 1);
    EXPECT_TRUE(std::filesystem::exists(cache.file_for(coarse(JointType::revolute))));
  }
  {
    SuperelementCache cache(folder.string());
    read = joint_stiffness_matrix(*cache.joint(coarse(JointType::revolute)), JointType::revolute);
    EXPECT_EQ(cache.stats().read, 1);
    EXPECT_EQ(cache.stats().built, 0);
  }
  EXPECT_EQ(built, read);
  EXPECT_EQ(built, of(JointType::revolute).matrix);  // Gmsh meshes the same options the same way
  std::filesystem::remove_all(folder);
}

// `pkmfem joints` writes the matrices into the joint stiffness file from its bonded extraction's
// compliance (the finest level, here the only one): the superelement's matrix on the same mesh.
TEST_F(JointSuperelement, TheJointStiffnessFileCarriesTheSuperelementsMatrices) {
  casefile::JointsSpec spec;
  spec.spherical = coarse(JointType::spherical).spherical;
  spec.revolute = coarse(JointType::revolute).revolute;
  const auto extraction = joints::extract_joint_stiffness(spec, 1, false, {});
  const auto file = joints::joint_stiffness_file(extraction, spec, "test.toml", "0", "test");
  ASSERT_EQ(file.matrices.size(), 2U);
  for (const auto& m : file.matrices) {
    const JointType t = m.joint;
    const Matrix6& k = of(t).matrix;
    EXPECT_EQ(m.freedoms, t == JointType::spherical ? "rx ry rz" : "ry");
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double scale = std::sqrt(k(i, i) * k(j, j));
        const double v = m.stiffness[static_cast<std::size_t>(6 * i + j)];
        if (scale == 0.0) {
          EXPECT_EQ(v, 0.0) << mesh::name(m.joint) << " (" << i << "," << j << ")";
        } else {
          EXPECT_LT(std::abs(v - k(i, j)), 1e-9 * scale) << mesh::name(m.joint) << " (" << i << "," << j << ")";
        }
      }
    }
  }
}

// --- in the leg -----------------------------------------------------------------------------

geometry::LegState home(geometry::Configuration c) {
  const auto p = geometry::tian2019_parameters();
  return geometry::inverse_kinematics(p, geometry::home_pose(p, c));
}

Matrix6 stiffness_of(const fem::Model& model, fem::NodeId reference) {
  fem::StaticAnalysis analysis(model);
  return analysis.condense(reference).stiffness;
}

// K homogenised by a = 0.28 m (rotations divided by a), every entry in N/m.
Matrix6 homogenised(const Matrix6& k) {
  Eigen::Matrix<double, 6, 1> h;
  h << 1, 1, 1, 1 / 0.28, 1 / 0.28, 1 / 0.28;
  return h.asDiagonal() * k * h.asDiagonal();
}

double max_relative_difference(const Matrix6& a, const Matrix6& b) {
  const Matrix6 ah = homogenised(a), bh = homogenised(b);
  const double big = bh.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (std::abs(bh(i, j)) >= 1e-6 * big) worst = std::max(worst, std::abs(ah(i, j) - bh(i, j)) / std::abs(bh(i, j)));
  return worst;
}

// Meshes the joint solid into `m` at `centre` in the joint frame `q`: its mounting face rigidly
// on `mount` (the slider or the platform), its loaded face on a reference node that carries
// `link` in the joint's constrained directions only (the freedoms released kinematically).
void add_joint_solid(fem::Model& m, const JointMesh& joint, const fem::Vec3& centre, const fem::Mat3& q, JointType type,
                     fem::NodeId mount, fem::NodeId link) {
  JointMesh placed = joint;
  for (fem::Vec3& p : placed.mesh.nodes) p = centre + q * p;
  const std::vector<fem::NodeId> nodes = add_bonded_joint_solids(m, placed);
  auto face = [&](const std::vector<std::int32_t>& f) {
    std::vector<fem::NodeId> out;
    for (std::int32_t n : f) out.push_back(nodes[static_cast<std::size_t>(n)]);
    return out;
  };
  const fem::NodeId mount_ref = m.add_node(centre, 6);
  m.add_rigid_coupling(mount_ref, face(joint.mounting_nodes));
  m.add_rigid_link(mount, mount_ref);
  const fem::NodeId link_ref = m.add_node(centre, 6);
  m.add_rigid_coupling(link_ref, face(joint.loaded_nodes));
  m.add_joint(link_ref, link, q, static_cast<fem::DofMask>(fem::kAllDofs & ~joint_freedoms(type)));
}

// The six joint solids of a leg meshed in: at each limb the R joint between the slider and the
// link's first node, the S joint between the platform node and the link's last node.
void add_joint_solids(LegFeModel& leg, const geometry::LegState& st, const JointMesh& r_joint,
                      const JointMesh& s_joint) {
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = st.limbs[i];
    const auto& limb = leg.limbs[i];
    add_joint_solid(leg.model, r_joint, f.r_joint_centre,
                    joint_frame_in_leg(JointType::revolute, f.link_axis, f.r_joint_axis), JointType::revolute,
                    limb.slider, limb.link_first);
    add_joint_solid(leg.model, s_joint, f.s_joint_centre,
                    joint_frame_in_leg(JointType::spherical, f.link_axis, f.r_joint_axis), JointType::spherical,
                    limb.platform, limb.link_last);
  }
}

// The leg with joint superelements against one model of links and joint solids together: the
// superelement's condensation and release are exact, so the two agree to rounding.
TEST_F(JointSuperelement, TheLegWithJointMatricesIsTheLegWithTheJointSolidsMeshedIn) {
  for (auto configuration : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto st = home(configuration);
    LegFeProperties props;
    props.s_joint_matrix = of(JointType::spherical).matrix;
    props.r_joint_matrix = of(JointType::revolute).matrix;
    LegBeamOptions o;
    o.joint_springs = JointRepresentation::bonded_solids;
    const LegFeModel reduced = build_leg_beam_model(st, props, o);
    const Matrix6 k_reduced = stiffness_of(reduced.model, reduced.reference_node);

    // The same leg with joint matrices 1e-24 of these (nothing, at 1e-8) and the solids meshed in.
    props.s_joint_matrix *= 1e-24;
    props.r_joint_matrix *= 1e-24;
    LegFeModel full = build_leg_beam_model(st, props, o);
    add_joint_solids(full, st, of(JointType::revolute).mesh, of(JointType::spherical).mesh);
    const Matrix6 k_full = stiffness_of(full.model, full.reference_node);
    const double diff = max_relative_difference(k_reduced, k_full);
    std::printf("configuration %s: leg with joint matrices vs joint solids meshed in: %.2e\n",
                configuration == geometry::Configuration::I ? "I" : "III", diff);
    EXPECT_LT(diff, 1e-8);
  }
}

// With solid links too: the reduced solid leg (link and joint superelements) against one model
// of the solid links (the same tet10 4 mm link meshes moved into the pose) with the six joint
// solids meshed in, at the configuration-I home. Both condensations are exact, so the two differ
// by the rounding of the monolithic solve: 4e-9 there for the solid links alone
// (docs/measurements/2026-12-superelements.md).
TEST_F(JointSuperelement, TheReducedLegWithJointMatricesIsTheSolidLegWithTheJointSolidsMeshedIn) {
  const auto st = home(geometry::Configuration::I);
  LegFeProperties props;
  props.s_joint_matrix = of(JointType::spherical).matrix;
  props.r_joint_matrix = of(JointType::revolute).matrix;
  LegSolidOptions o;
  o.element = fem::SolidType::Tet10;
  o.element_size_m = 4e-3;
  o.joint_springs = JointRepresentation::bonded_solids;
  const auto tmp = pkm::testing::fresh_temp_path("reduced-leg-joint-solids");
  SuperelementCache cache(tmp.string(), &std::cerr);
  const LegFeModel reduced = build_leg_reduced_model(st, props, o, cache);
  EXPECT_EQ(reduced.model.superelements().size(), 3U);
  const Matrix6 k_reduced = stiffness_of(reduced.model, reduced.reference_node);

  props.s_joint_matrix *= 1e-24;
  props.r_joint_matrix *= 1e-24;
  LegFeModel full = build_leg_solid_model(st, props, o);
  EXPECT_TRUE(full.model.superelements().empty());
  add_joint_solids(full, st, of(JointType::revolute).mesh, of(JointType::spherical).mesh);
  const Matrix6 k_full = stiffness_of(full.model, full.reference_node);
  // The rounding floor: the same monolithic model of the leg turned rigidly as a whole
  // (tests/support/turned_leg.hpp), its K turned back.
  const Eigen::Matrix3d q = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const geometry::LegState st_turned = pkm::testing::turned_leg_state(st, q);
  LegSolidOptions o_turned = o;
  o_turned.reference_point_m = q * o.reference_point_m;
  LegFeModel full_turned = build_leg_solid_model(st_turned, props, o_turned);
  add_joint_solids(full_turned, st_turned, of(JointType::revolute).mesh, of(JointType::spherical).mesh);
  const Matrix6 floor_k =
      homogenised(pkm::testing::turned_back(stiffness_of(full_turned.model, full_turned.reference_node), q));
  // Entries of K above 1e-4 of the largest (homogenised by a = 0.28 m) to 1e-8; the smaller
  // significant couplings (1e-6 to 1e-4 of it) to the monolithic solve's rounding,
  // u cond(K) max|K| (u the unit roundoff), which their relative difference reaches first.
  const Matrix6 a = homogenised(k_reduced), b = homogenised(k_full);
  const double big = b.cwiseAbs().maxCoeff();
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(0.5 * (b + b.transpose()));
  const double rounding = 1.1e-16 * es.eigenvalues()[5] / es.eigenvalues()[0] * big;
  double worst_large = 0.0, worst_small = 0.0, floor_large = 0.0, floor_small = 0.0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double v = std::abs(b(i, j)), d = std::abs(a(i, j) - b(i, j));
      const double f = std::abs(floor_k(i, j) - b(i, j));
      if (v >= 1e-4 * big) {
        worst_large = std::max(worst_large, d / v);
        floor_large = std::max(floor_large, f / v);
        EXPECT_LT(d, 1e-8 * v) << "K" << i + 1 << j + 1;
      } else if (v >= 1e-6 * big) {
        worst_small = std::max(worst_small, d / v);
        floor_small = std::max(floor_small, f / v);
        EXPECT_LT(d, rounding) << "K" << i + 1 << j + 1;
      }
    }
  }
  // The small couplings' difference is of the size the one model differs from itself turned
  // (within 4 floors, the bar of ReducedLegFloor; one turn here): 1e-8 on them lies below what
  // the monolithic model resolves.
  EXPECT_LE(worst_small, 4.0 * floor_small);
  std::printf(
      "configuration I home: reduced solid leg with joint matrices vs solid links and joint solids in one "
      "model: entries above 1e-4 of the largest %.2e, the couplings from 1e-6 to 1e-4 of it %.2e "
      "(the rounding bound u cond(K) max|K| is %.1e of the smallest of them); the one model against itself "
      "turned: %.2e and %.2e\n",
      worst_large, worst_small, rounding / (1e-6 * big), floor_large, floor_small);
  std::filesystem::remove_all(tmp);
}

// Joint solids made stiffer and stiffer tend to the rigid joints: every constrained direction
// held, the freedoms free; the difference falls as 1/stiffness.
TEST_F(JointSuperelement, StiffJointSolidsTendToTheRigidCouplings) {
  const auto st = home(geometry::Configuration::I);
  LegBeamOptions o;
  o.joint_springs = JointRepresentation::bonded_solids;
  LegFeProperties rigid;
  rigid.s_joint_rigid = fem::kTranslations;
  rigid.r_joint_rigid = fem::DofMask(0b101111);
  const LegFeModel held = build_leg_beam_model(st, rigid, o);
  const Matrix6 k_rigid = stiffness_of(held.model, held.reference_node);
  std::vector<double> diff;
  for (double scale : {1e2, 1e3, 1e4}) {
    LegFeProperties props;
    props.s_joint_matrix = scale * of(JointType::spherical).matrix;
    props.r_joint_matrix = scale * of(JointType::revolute).matrix;
    const LegFeModel leg = build_leg_beam_model(st, props, o);
    diff.push_back(max_relative_difference(stiffness_of(leg.model, leg.reference_node), k_rigid));
    std::printf("joint solids x %.0e: %.3e from rigid joints\n", scale, diff.back());
  }
  EXPECT_LT(diff[2], 1e-3);
  EXPECT_NEAR(diff[0] / diff[1], 10.0, 1.0);
  EXPECT_NEAR(diff[1] / diff[2], 10.0, 1.0);
}

// Every pose of both 37 x 73 maps (Eqs. 44 and 45), with the centre of its map: f(centre, pose).
template <class F>
void for_each_map_pose(const geometry::LegParameters& p, F&& f) {
  for (auto configuration : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto centre = geometry::inverse_kinematics(p, analytic::subworkspace_pose(p, configuration, 0.5, 0.5));
    for (int i = 0; i < 37; ++i)
      for (int j = 0; j < 73; ++j)
        f(centre, geometry::inverse_kinematics(p, analytic::subworkspace_pose(p, configuration, i / 36.0, j / 72.0)));
  }
}

// max_k |a_k - b_k| / b_k over six positive eigenvalues.
double largest_relative_change(const Eigen::Matrix<double, 6, 1>& a, const Eigen::Matrix<double, 6, 1>& b) {
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) worst = std::max(worst, std::abs(a[k] - b[k]) / b[k]);
  return worst;
}

// The six eigenvalues (ascending) of the beam leg at `st` with these joint matrices.
Eigen::Matrix<double, 6, 1> leg_eigenvalues(const geometry::LegState& st, const Matrix6& s, const Matrix6& r) {
  LegBeamOptions o;
  o.joint_springs = JointRepresentation::bonded_solids;
  LegFeProperties props;
  props.s_joint_matrix = s;
  props.r_joint_matrix = r;
  const LegFeModel leg = build_leg_beam_model(st, props, o);
  return Eigen::SelfAdjointEigenSolver<Matrix6>(stiffness_of(leg.model, leg.reference_node)).eigenvalues();
}

// The pose: the eye turns on the pin as the leg moves (the R-joint angle delta = acos(k.s1)
// changes), so the clevis meets the arm at another angle. Over both maps (Eqs. 44 and 45, 37 x 73)
// delta moves by at most Delta from its value at the map's centre; the R joint built with its
// clevis turned by -Delta, 0 and +Delta must move every eigenvalue of the leg by less than 1 % (a
// tenth of what the joint solids change), so that one angle serves every pose of the maps.
TEST_F(JointSuperelement, TheRJointsTurnOverTheMapsMovesTheLegByLessThanOnePercent) {
  const auto p = geometry::tian2019_parameters();
  double delta_max = 0.0;
  for_each_map_pose(p, [&](const geometry::LegState& centre, const geometry::LegState& st) {
    for (std::size_t l = 0; l < 3; ++l) {
      const double d = std::acos(st.limbs[l].link_axis.dot(st.limbs[l].actuator_axis)) -
                       std::acos(centre.limbs[l].link_axis.dot(centre.limbs[l].actuator_axis));
      delta_max = std::max(delta_max, std::abs(d));
    }
  });
  std::printf("the R-joint angle moves by at most %.3f deg over the maps\n", delta_max * 180.0 / core::kPi);
  ASSERT_GT(delta_max, 0.0);
  for (auto configuration : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto st = geometry::inverse_kinematics(p, analytic::subworkspace_pose(p, configuration, 0.5, 0.5));
    auto eigenvalues = [&](const Matrix6& r) { return leg_eigenvalues(st, of(JointType::spherical).matrix, r); };
    const Eigen::Matrix<double, 6, 1> straight = eigenvalues(of(JointType::revolute).matrix);
    for (double angle : {-delta_max, delta_max}) {
      JointBody turned = coarse(JointType::revolute);
      turned.revolute.clevis_angle_rad = angle;
      const Matrix6 r = joint_stiffness_matrix(condense_joint_body(turned), JointType::revolute);
      const Matrix6 c0 = joint_compliance(of(JointType::revolute).matrix, JointType::revolute);
      const Matrix6 c1 = joint_compliance(r, JointType::revolute);
      const double worst = largest_relative_change(eigenvalues(r), straight);
      std::printf(
          "configuration %s, clevis at %+.2f deg: R tilt compliance %+.3f %%, along the link %+.3f %%; the leg's "
          "eigenvalues move by at most %.3f %%\n",
          configuration == geometry::Configuration::I ? "I" : "III", angle * 180.0 / core::kPi,
          100.0 * (c1(3, 3) / c0(3, 3) - 1.0), 100.0 * (c1(2, 2) / c0(2, 2) - 1.0), 100.0 * worst);
      EXPECT_LT(worst, 0.01);
    }
  }
}

// The pose, S joint: the stud turns in its socket as the platform turns against the link. Over
// both maps the stud's axis in the platform frame (the housing is the platform's, mounted along
// the link at the map's centre) moves by at most Theta from its direction at the map's centre.
// That is more than the default socket lets the stud turn before its neck meets the rim (printed),
// so the study uses a shallower socket (its top 1 mm above the ball centre instead of 2.5 mm),
// which clears Theta. The S joint built with its housing tilted by -Theta, 0 and +Theta about x,
// and the same turned a quarter about the stud's axis (a tilt about y: both parts are
// axisymmetric, so that is the matrix rotated about z), must move every eigenvalue of the leg by
// less than 1 %, so that one angle serves every pose of the maps.
TEST_F(JointSuperelement, TheSJointsTurnOverTheMapsMovesTheLegByLessThanOnePercent) {
  const auto p = geometry::tian2019_parameters();
  double theta_max = 0.0;
  for_each_map_pose(p, [&](const geometry::LegState& centre, const geometry::LegState& st) {
    for (std::size_t l = 0; l < 3; ++l) {
      const fem::Vec3 now = st.rotation.transpose() * st.limbs[l].link_axis;
      const fem::Vec3 then = centre.rotation.transpose() * centre.limbs[l].link_axis;
      theta_max = std::max(theta_max, std::acos(std::clamp(now.dot(then), -1.0, 1.0)));
    }
  });
  // The default socket's limit: housing_top tan t + r_neck / cos t = sqrt(r_ball^2 - housing_top^2).
  const SphericalJointOptions defaults;
  const double rb = 0.5 * defaults.ball_diameter_m, rn = 0.5 * defaults.neck_diameter_m, top = defaults.housing_top_m;
  double lo = 0.0, hi = 0.5 * core::kPi - 1e-9;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (top * std::tan(mid) + rn / std::cos(mid) < std::sqrt(rb * rb - top * top) ? lo : hi) = mid;
  }
  std::printf(
      "the S-joint angle moves by at most %.3f deg over the maps; the default socket lets the stud turn by "
      "%.3f deg\n",
      theta_max * 180.0 / core::kPi, lo * 180.0 / core::kPi);
  ASSERT_GT(theta_max, 0.0);
  auto shallow = [](double tilt) {
    JointBody b = coarse(JointType::spherical);
    b.spherical.housing_top_m = 1.0e-3;
    b.spherical.housing_tilt_rad = tilt;
    return joint_stiffness_matrix(condense_joint_body(b), JointType::spherical);
  };
  const Matrix6 base = shallow(0.0);
  Matrix6 quarter = Matrix6::Zero();  // a quarter turn about z, on forces and moments
  const fem::Mat3 rz = Eigen::AngleAxisd(0.5 * core::kPi, fem::Vec3::UnitZ()).toRotationMatrix();
  quarter.topLeftCorner<3, 3>() = rz;
  quarter.bottomRightCorner<3, 3>() = rz;
  std::vector<std::pair<std::string, Matrix6>> turned;
  for (double angle : {-theta_max, theta_max}) {
    const Matrix6 k = shallow(angle);
    turned.emplace_back(fmt::format("{:+.2f} deg about x", angle * 180.0 / core::kPi), k);
    turned.emplace_back(fmt::format("{:+.2f} deg about y", angle * 180.0 / core::kPi),
                        quarter * k * quarter.transpose());
  }
  const Matrix6 c0 = joint_compliance(base, JointType::spherical);
  for (auto configuration : {geometry::Configuration::I, geometry::Configuration::III}) {
    const auto st = geometry::inverse_kinematics(p, analytic::subworkspace_pose(p, configuration, 0.5, 0.5));
    auto eigenvalues = [&](const Matrix6& s_matrix) {
      return leg_eigenvalues(st, s_matrix, of(JointType::revolute).matrix);
    };
    const Eigen::Matrix<double, 6, 1> straight = eigenvalues(base);
    for (const auto& [name, k] : turned) {
      const Matrix6 c1 = joint_compliance(k, JointType::spherical);
      const double worst = largest_relative_change(eigenvalues(k), straight);
      std::printf(
          "configuration %s, housing at %s: S compliance along the stud %+.3f %%, across it (x, y) %+.3f %%, %+.3f %%; "
          "the leg's eigenvalues move by at most %.3f %%\n",
          configuration == geometry::Configuration::I ? "I" : "III", name.c_str(), 100.0 * (c1(2, 2) / c0(2, 2) - 1.0),
          100.0 * (c1(0, 0) / c0(0, 0) - 1.0), 100.0 * (c1(1, 1) / c0(1, 1) - 1.0), 100.0 * worst);
      EXPECT_LT(worst, 0.01) << name;
    }
  }
}

// With [fe] joint_matrices = "joint_stiffness_file", the leg's bonded_solids joints are the
// file's matrices (the finest level `pkmfem joints` ran), not the [joints] solids condensed
// again: the case's FE leg is the beam leg built here from the file's matrices and Ksp, Krp; it
// equals the leg that condenses the same meshes itself; and the key without a file is refused.
TEST_F(JointSuperelement, TheLegTakesTheJointStiffnessFilesMatricesWhenTheCaseSaysSo) {
  casefile::JointsSpec spec;
  spec.spherical = coarse(JointType::spherical).spherical;
  spec.revolute = coarse(JointType::revolute).revolute;
  const auto file =
      joints::joint_stiffness_file(joints::extract_joint_stiffness(spec, 1, false, {}), spec, "test.toml", "0", "test");
  const std::filesystem::path dir = pkm::testing::fresh_temp_folder("joint-matrices");
  casefile::write_joint_stiffness_file((dir / "k.toml").string(), file);
  std::ifstream in(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml");
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.rfind("s_joint_stiffness_n_per_m", 0) == 0 || line.rfind("r_joint_stiffness_n_per_m", 0) == 0) continue;
    text += line + "\n";
    if (line.rfind("[physical]", 0) == 0) text += "joint_stiffness_file = \"k.toml\"\n";
  }
  const std::string case_path = (dir / "case.toml").string();
  std::ofstream(case_path) << text;
  pipeline::use_superelement_folder("");  // memory only
  const auto c = casefile::load_case(
      case_path, {"fe.joint_springs=\"bonded_solids\"", "fe.joint_matrices=\"joint_stiffness_file\""});
  const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  const Matrix6 from_file = pipeline::evaluate_fe(c, c.fe, st, analytic::StiffnessMatrix{})->condensation.stiffness;

  mesh::LegFeProperties props = pipeline::fe_properties(c);
  EXPECT_EQ(props.s_joint_stiffness_n_per_m, file.ksp.value_n_per_m);
  for (const auto& m : file.matrices) {
    Matrix6 k;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) k(i, j) = m.stiffness[static_cast<std::size_t>(6 * i + j)];
    (m.joint == JointType::spherical ? props.s_joint_matrix : props.r_joint_matrix) = k;
  }
  LegBeamOptions o = pipeline::beam_options(c.fe, Eigen::Vector3d::Zero());
  o.joint_springs = JointRepresentation::bonded_solids;
  const LegFeModel leg = build_leg_beam_model(st, props, o);
  fem::AnalysisOptions simplicial;  // the factorization evaluate_fe uses for a beam leg
  simplicial.solver.backend = fem::SolverBackend::CholmodSimplicial;
  const Matrix6 direct = fem::StaticAnalysis(leg.model, simplicial).condense(leg.reference_node).stiffness;
  EXPECT_LT(max_relative_difference(from_file, direct), 1e-12);

  // The same meshes condensed by the leg itself ([joints] at level 0 = the file's only level).
  const auto itself =
      casefile::load_case(case_path, {"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                      "joints.mesh.interface_element_size_mm=1.5"});
  const Matrix6 condensed =
      pipeline::evaluate_fe(itself, itself.fe, st, analytic::StiffnessMatrix{})->condensation.stiffness;
  EXPECT_LT(max_relative_difference(from_file, condensed), 1e-8);

  // A study's content hash covers the file's matrices when the leg takes them, not otherwise.
  const std::string study = text +
                            "\n[study]\nmodels = [\"fe_beam_joint_solids\"]\n[[study.poses]]\nkind = "
                            "\"list\"\nconfiguration = \"I\"\nalpha_deg = [0]\nbeta_deg = [0]\n";
  auto hash = [&](const char* source) {
    return casefile::parse_case(study, case_path, {fmt::format("fe.joint_matrices=\"{}\"", source)})
        .study->content_hash;
  };
  const auto with_file = hash("joint_stiffness_file"), without = hash("joints_section");
  auto changed = file;
  changed.matrices[0].stiffness[0] *= 1.01;  // S joint, ux ux
  casefile::write_joint_stiffness_file((dir / "k.toml").string(), changed);
  EXPECT_NE(hash("joint_stiffness_file"), with_file);
  EXPECT_EQ(hash("joints_section"), without);

  try {
    (void)casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml",
                              {"fe.joint_matrices=\"joint_stiffness_file\""});
    FAIL() << "joint_matrices from a file was accepted without a file";
  } catch (const casefile::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("[fe] joint_matrices"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[physical] joint_stiffness_file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pkm::mesh
