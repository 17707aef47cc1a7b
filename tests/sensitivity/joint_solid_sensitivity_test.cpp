// The joint solids' own inputs (sensitivity/joint_solid_derivatives.hpp): the derivative of the
// joint matrix against central differences of the joint condensed anew (materials) and on its
// mesh morphed by the design velocity (dimensions); the design velocities against the exact
// geometry's part volumes (OCC) at the changed dimension; and the legs' derivatives with bonded
// joint solids against central differences of the leg rebuilt from the changed case.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "casefile/case_file.hpp"
#include "fem/solid_shapes.hpp"
#include "mesh/joint_models.hpp"
#include "mesh/joint_superelement.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/superelement_store.hpp"
#include "sensitivity/joint_solid_derivatives.hpp"
#include "sensitivity/joint_solid_input.hpp"
#include "sensitivity/uncertainty.hpp"
#include "sensitivity_fd.hpp"

namespace pkm::sensitivity {
namespace {

using testing::kRelativeStep;  // h = 1e-4 p (sensitivity_fd.hpp)

// A joint, its parts turned by `angle_rad` (the R joint's clevis about the pin, the S joint's
// housing about x), on a coarse mesh.
struct JointCase {
  mesh::JointType type;
  double angle_rad;
};

mesh::JointBody coarse_body(mesh::JointType type, double angle_rad = 0.0) {
  mesh::JointBody b;
  b.type = type;
  b.revolute.clevis_angle_rad = type == mesh::JointType::revolute ? angle_rad : 0.0;
  b.spherical.housing_tilt_rad = type == mesh::JointType::spherical ? angle_rad : 0.0;
  for (mesh::JointMeshOptions* m : {&b.spherical.mesh, &b.revolute.mesh}) {
    m->element_size_m = 3.0e-3;
    m->interface_element_size_m = 1.5e-3;
  }
  return b;
}

mesh::JointMesh mesh_of(const mesh::JointBody& b) {
  return b.type == mesh::JointType::spherical ? mesh::mesh_spherical_joint(b.spherical)
                                              : mesh::mesh_revolute_joint(b.revolute);
}

core::Matrix6 joint_matrix(const mesh::JointMesh& m, mesh::JointType type) {
  return mesh::joint_stiffness_matrix(mesh::condense_joint_mesh(m, "joint"), type);
}

// Rotations times the joint's size (10 mm): every entry in N/m, comparable with the others.
core::Matrix6 scaled(const core::Matrix6& k) {
  core::Matrix6 d = core::Matrix6::Identity();
  for (int i = 3; i < 6; ++i) d(i, i) = 10e-3;
  return d * k * d;
}

double relative_difference(const core::Matrix6& a, const core::Matrix6& b) {
  return (scaled(a) - scaled(b)).cwiseAbs().maxCoeff() / scaled(b).cwiseAbs().maxCoeff();
}

std::vector<std::uint32_t> node_parts(const mesh::JointMesh& m) {
  std::vector<std::uint32_t> parts(m.mesh.nodes.size(), 0U);
  for (std::size_t e = 0; e < m.mesh.elements.size(); ++e)
    for (std::size_t a = 0; a < 10; ++a)
      parts[static_cast<std::size_t>(m.mesh.elements[e][a])] |= 1U << m.element_part[e];
  return parts;
}

mesh::JointMesh morphed(mesh::JointMesh m, const std::vector<fem::Vec3>& v, double s) {
  for (std::size_t n = 0; n < m.mesh.nodes.size(); ++n) m.mesh.nodes[n] += s * v[n];
  return m;
}

// The volume of each part of the tet10 mesh, by the elements' own quadrature of det J.
std::vector<double> part_volumes(const mesh::JointMesh& m) {
  std::vector<double> out(m.part_names.size(), 0.0);
  for (std::size_t e = 0; e < m.mesh.elements.size(); ++e) {
    Eigen::Matrix<double, 10, 3> x;
    for (int a = 0; a < 10; ++a)
      x.row(a) = m.mesh.nodes[static_cast<std::size_t>(m.mesh.elements[e][static_cast<std::size_t>(a)])].transpose();
    for (const auto& q : fem::Tet10::quadrature) {
      const Eigen::Matrix3d j = fem::Tet10::gradients({q.xi, q.eta, q.zeta}).transpose() * x;
      out[static_cast<std::size_t>(m.element_part[e])] += q.weight * j.determinant();
    }
  }
  return out;
}

// The body with the dimension `key` (a _mm key of joint_solid_inputs) at `value_m`.
mesh::JointBody with_dimension(mesh::JointBody b, const std::string& key, double value_m) {
  auto& s = b.spherical;
  auto& r = b.revolute;
  const std::map<std::string, double*> fields{
      {"joints.spherical.ball_diameter_mm", &s.ball_diameter_m},
      {"joints.spherical.neck_diameter_mm", &s.neck_diameter_m},
      {"joints.spherical.stud_length_mm", &s.stud_length_m},
      {"joints.spherical.housing_diameter_mm", &s.housing_diameter_m},
      {"joints.spherical.housing_depth_mm", &s.housing_depth_m},
      {"joints.spherical.housing_top_mm", &s.housing_top_m},
      {"joints.revolute.pin_diameter_mm", &r.pin_diameter_m},
      {"joints.revolute.eye_outer_diameter_mm", &r.eye_outer_diameter_m},
      {"joints.revolute.eye_thickness_mm", &r.eye_thickness_m},
      {"joints.revolute.arm_length_mm", &r.arm_length_m},
      {"joints.revolute.lug_outer_diameter_mm", &r.lug_outer_diameter_m},
      {"joints.revolute.lug_thickness_mm", &r.lug_thickness_m},
      {"joints.revolute.lug_height_mm", &r.lug_height_m},
      {"joints.revolute.axial_gap_mm", &r.axial_gap_m},
  };
  *fields.at(key) = value_m;
  return b;
}

// The parts a material key of joint_solid_inputs belongs to, by the mesh's part names.
std::vector<std::size_t> parts_of_material(const mesh::JointMesh& m, const std::string& key) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < m.part_names.size(); ++p) {
    const std::string owner = m.part_names[p].rfind("lug", 0) == 0 ? "clevis" : m.part_names[p];
    if (key.find("." + owner + "_") != std::string::npos) out.push_back(p);
  }
  return out;
}

class JointSolidSensitivity : public ::testing::TestWithParam<JointCase> {
 protected:
  [[nodiscard]] mesh::JointBody body() const { return coarse_body(GetParam().type, GetParam().angle_rad); }
};

TEST_P(JointSolidSensitivity, MaterialDerivativesAreCentralDifferencesOfTheJointCondensedAnew) {
  const mesh::JointBody body = this->body();
  const mesh::JointMesh mesh = mesh_of(body);
  const auto joint = std::make_shared<const fem::Superelement>(mesh::condense_joint_mesh(mesh, "joint"));
  const core::Matrix6 k = mesh::joint_stiffness_matrix(*joint, body.type);
  const auto inputs = joint_solid_inputs(body);
  const auto dk = joint_matrix_derivatives(joint, body);
  ASSERT_EQ(dk->size(), inputs.size());
  core::Matrix6 euler = core::Matrix6::Zero();  // sum over the parts of E_p dK/dE_p
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const bool youngs = inputs[i].key.ends_with("_youngs_modulus_pa");
    if (!youngs && !inputs[i].key.ends_with("_poisson_ratio")) continue;
    const auto parts = parts_of_material(mesh, inputs[i].key);
    ASSERT_FALSE(parts.empty()) << inputs[i].key;
    const double h = kRelativeStep * inputs[i].value_si;
    auto at = [&](double s) {
      mesh::JointMesh m = mesh;
      for (const std::size_t p : parts)
        (youngs ? m.part_materials[p].youngs_modulus_pa : m.part_materials[p].poisson_ratio) += s;
      return joint_matrix(m, body.type);
    };
    const core::Matrix6 fd = (at(h) - at(-h)) / (2.0 * h);
    const double diff = relative_difference(fd, (*dk)[i]);
    std::printf("%s: |dK_j/dp - central difference| / |dK_j/dp| = %.2e\n", inputs[i].key.c_str(), diff);
    EXPECT_LT(diff, 1e-6) << inputs[i].key;
    if (youngs) euler += inputs[i].value_si * (*dk)[i];
  }
  // K_j is homogeneous of degree 1 in the parts' moduli together: sum_p E_p dK/dE_p = K_j.
  EXPECT_LT(relative_difference(euler, k), 1e-10);
}

TEST_P(JointSolidSensitivity, ShapeDerivativesAreCentralDifferencesOfTheJointCondensedOnItsMorphedMesh) {
  const mesh::JointBody body = this->body();
  const mesh::JointMesh mesh = mesh_of(body);
  const auto joint = std::make_shared<const fem::Superelement>(mesh::condense_joint_mesh(mesh, "joint"));
  const auto inputs = joint_solid_inputs(body);
  const auto dk = joint_matrix_derivatives(joint, body);
  const auto parts = node_parts(mesh);
  int dimensions = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!inputs[i].key.ends_with("_mm")) continue;
    if (!inputs[i].differentiated) {
      EXPECT_TRUE((*dk)[i].array().isNaN().all()) << inputs[i].key;
      continue;
    }
    ++dimensions;
    const auto v = joint_design_velocity(body, inputs[i].key, mesh.mesh.nodes, parts);
    const double h = kRelativeStep * inputs[i].value_si;
    const core::Matrix6 fd =
        (joint_matrix(morphed(mesh, v, h), body.type) - joint_matrix(morphed(mesh, v, -h), body.type)) / (2.0 * h);
    const double diff = relative_difference(fd, (*dk)[i]);
    // p/|K| |dK/dp|: how much the dimension matters at all (an elasticity of the matrix).
    const double elasticity = inputs[i].value_si * scaled((*dk)[i]).cwiseAbs().maxCoeff() /
                              scaled(mesh::joint_stiffness_matrix(*joint, body.type)).cwiseAbs().maxCoeff();
    std::printf("%s: elasticity of max|K_j| %.3g; |dK_j/dp - central difference| / |dK_j/dp| = %.2e\n",
                inputs[i].key.c_str(), elasticity, diff);
    EXPECT_LT(diff, 1e-6) << inputs[i].key;
    EXPECT_GT(elasticity, 1e-3) << inputs[i].key << " moves nothing: is its velocity zero?";
  }
  // Every dimension but, with the housing tilted, the S rims'.
  EXPECT_EQ(dimensions, body.type == mesh::JointType::revolute ? 8 : (GetParam().angle_rad == 0.0 ? 6 : 3));
}

TEST_P(JointSolidSensitivity, DesignVelocitiesChangeThePartsVolumesAsTheExactGeometryDoes) {
  // The morphed mesh is the joint of the changed dimension: its parts' volumes change at the
  // rate of the exact (OCC) geometry's, measured by Gmsh's model at p -/+ 1e-3 p.
  const mesh::JointBody body = this->body();
  const mesh::JointMesh mesh = mesh_of(body);
  const auto parts = node_parts(mesh);
  for (const auto& in : joint_solid_inputs(body)) {
    if (!in.key.ends_with("_mm") || !in.differentiated) continue;
    const auto v = joint_design_velocity(body, in.key, mesh.mesh.nodes, parts);
    const double hm = kRelativeStep * in.value_si;
    const auto plus = part_volumes(morphed(mesh, v, hm)), minus = part_volumes(morphed(mesh, v, -hm));
    const double hg = 1e-3 * in.value_si;
    const auto gplus = mesh_of(with_dimension(body, in.key, in.value_si + hg)).part_volumes_m3;
    const auto gminus = mesh_of(with_dimension(body, in.key, in.value_si - hg)).part_volumes_m3;
    double scale = 0.0, worst = 0.0;
    for (std::size_t p = 0; p < plus.size(); ++p) scale = std::max(scale, std::abs(gplus[p] - gminus[p]) / (2 * hg));
    ASSERT_GT(scale, 0.0) << in.key;
    for (std::size_t p = 0; p < plus.size(); ++p) {
      const double rate_mesh = (plus[p] - minus[p]) / (2 * hm), rate_geometry = (gplus[p] - gminus[p]) / (2 * hg);
      worst = std::max(worst, std::abs(rate_mesh - rate_geometry) / scale);
      std::printf("%s, %s: dV/dp mesh %.6e, geometry %.6e m^3/m\n", in.key.c_str(), mesh.part_names[p].c_str(),
                  rate_mesh, rate_geometry);
    }
    EXPECT_LT(worst, 2e-3) << in.key;  // the coarse mesh's curved faces: measured <= 7.5e-4 (the stud)
  }
}

TEST(JointSolidEuler, EveryDimensionTogetherIsTheJointScaled) {
  // Scaling every length of the joint by t scales its matrix as t (forces on translations),
  // t^2 (the couplings) and t^3 (moments on rotations), so sum_i L_i dK_j/dL_i = n_ij K_ij with
  // n = 1 + the number of rotation indices: Euler's identity, which holds only if the
  // dimensions' design velocities together carry every face as the scaling does. The discrete
  // derivatives differ from it by what the summed velocities do inside the mesh beyond the
  // scaling (a motion along the faces): the discretisation's, which the singular corners (the
  // interface's rims, the neck leaving the ball) keep from vanishing fast. Measured at these
  // 3 / 1.5 mm meshes: S 1.3e-3, R 1.2e-2; at 1.5 / 0.75 mm: S 3.4e-3, R 5.3e-3.
  for (const auto type : {mesh::JointType::spherical, mesh::JointType::revolute}) {
    const mesh::JointBody body = coarse_body(type);
    const mesh::JointMesh mesh = mesh_of(body);
    const auto joint = std::make_shared<const fem::Superelement>(mesh::condense_joint_mesh(mesh, "joint"));
    const core::Matrix6 k = mesh::joint_stiffness_matrix(*joint, body.type);
    const auto inputs = joint_solid_inputs(body);
    const auto dk = joint_matrix_derivatives(joint, body);
    for (const auto& in : inputs) ASSERT_TRUE(in.differentiated) << in.key;
    core::Matrix6 sum = core::Matrix6::Zero(), euler = core::Matrix6::Zero();
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (inputs[i].key.ends_with("_mm")) sum += inputs[i].value_si * (*dk)[i];
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) euler(a, b) = (1.0 + (a >= 3 ? 1.0 : 0.0) + (b >= 3 ? 1.0 : 0.0)) * k(a, b);
    const double diff = relative_difference(sum, euler);
    std::printf("%s joint: |sum_i L_i dK_j/dL_i - n o K_j| / |n o K_j| = %.2e\n", mesh::name(body.type), diff);
    EXPECT_LT(diff, 0.03);
  }
}

TEST(JointSolidInputs, TheSocketsRimDimensionsNeedTheHousingAlongTheStudWithItsTopAboveTheCentre) {
  // The ball and neck diameters and the housing top have design velocities for the housing
  // along the stud with its top above the ball's centre only; otherwise they are marked (and
  // NaN), the other inputs stay.
  for (const auto& [tilt, top] :
       {std::pair{0.0, 2.5e-3}, std::pair{0.2, 2.5e-3}, std::pair{0.0, 0.0}, std::pair{0.0, -1.0e-3}}) {
    mesh::JointBody body = coarse_body(mesh::JointType::spherical, tilt);
    body.spherical.housing_top_m = top;
    const bool rims = tilt == 0.0 && top > 0.0;
    int marked = 0;
    for (const auto& in : joint_solid_inputs(body)) {
      const bool rim = in.key == "joints.spherical.ball_diameter_mm" || in.key == "joints.spherical.neck_diameter_mm" ||
                       in.key == "joints.spherical.housing_top_mm";
      EXPECT_EQ(in.differentiated, !rim || rims) << in.key << " at tilt " << tilt << ", top " << top;
      marked += in.differentiated ? 0 : 1;
    }
    EXPECT_EQ(marked, rims ? 0 : 3);
  }
}

TEST(JointSolidInputs, TheTableNamesTheInputsOfEveryJointBodyInTheirOrder) {
  // The light table (case keys, symbols, units; what [sensitivity.uncertain] and the batch
  // records read) and the inputs the derivatives are formed for name the same 24 in one order,
  // and setting an input through the table moves that input's value only.
  std::size_t k = 0;
  for (const mesh::JointType t : {mesh::JointType::spherical, mesh::JointType::revolute}) {
    const mesh::JointBody body = coarse_body(t);
    const std::vector<JointSolidInput> inputs = joint_solid_inputs(body);
    for (const auto& in : inputs) {
      ASSERT_LT(k, joint_solid_input_table().size());
      const auto& row = joint_solid_input_table()[k];
      EXPECT_EQ(row.joint, t);
      EXPECT_EQ(row.key, in.key);
      EXPECT_EQ(row.symbol, in.symbol);
      EXPECT_EQ(row.si_unit, in.si_unit);
      mesh::JointBody moved = body;
      set_joint_solid_input(moved.spherical, moved.revolute, k, 1.25 * in.value_si);
      const std::vector<JointSolidInput> after = joint_solid_inputs(moved);
      ASSERT_EQ(after.size(), inputs.size());
      for (std::size_t i = 0; i < after.size(); ++i) {
        EXPECT_EQ(after[i].value_si, after[i].key == in.key ? 1.25 * in.value_si : inputs[i].value_si)
            << in.key << " moved " << after[i].key;
      }
      ++k;
    }
  }
  EXPECT_EQ(k, joint_solid_input_table().size());
}

// Straight, and turned: the clevis by 0.5 rad about the pin, the housing by 0.2 rad about x.
INSTANTIATE_TEST_SUITE_P(
    Joints, JointSolidSensitivity,
    ::testing::Values(JointCase{mesh::JointType::spherical, 0.0}, JointCase{mesh::JointType::revolute, 0.0},
                      JointCase{mesh::JointType::spherical, 0.2}, JointCase{mesh::JointType::revolute, 0.5}),
    [](const auto& p) { return std::string(mesh::name(p.param.type)) + (p.param.angle_rad == 0.0 ? "" : "_turned"); });

// The legs with bonded joint solids: the joint inputs' derivatives of every response against
// central differences of the leg rebuilt from the case with the input changed (its joint
// superelements condensed anew), the materials, at both homes.
TEST(FeJointSolidSensitivity, TheLegsJointMaterialDerivativesEqualCentralDifferencesOfTheRebuiltLeg) {
  pipeline::use_superelement_folder("");
  const std::vector<std::string> coarse{"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                        "joints.mesh.interface_element_size_mm=1.5"};
  pipeline::SensitivityModels which;
  which.paper = which.consistent = false;
  for (const char* home : {"config1_home.toml", "config3_home.toml"}) {
    const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/" + home;
    const auto c = casefile::load_case(path, coarse);
    const auto state = casefile::resolve_state(c);
    const auto m = pipeline::case_sensitivity(c, state, which).front();
    ASSERT_EQ(m.model, "fe_beam");
    ASSERT_EQ(m.joint_inputs.size(), 24U);
    int checked = 0;
    for (const auto& ji : m.joint_inputs) {
      if (ji.input.key.ends_with("_mm")) continue;
      const double h = kRelativeStep * ji.input.value_si;
      auto responses_at = [&](double s) {
        auto o = coarse;
        o.push_back(fmt::format("{}={:.17g}", ji.input.key, ji.input.value_si + s));
        const auto cs = casefile::load_case(path, o);
        return pipeline::case_sensitivity(cs, state, which).front().responses;
      };
      const auto plus = responses_at(h), minus = responses_at(-h);
      ASSERT_EQ(plus.size(), m.responses.size());
      for (std::size_t r = 0; r < m.responses.size(); ++r) {
        if (!m.responses[r].differentiable || !sensitivity::is_principal(m.responses[r])) continue;
        const double fd = (plus[r].value - minus[r].value) / (2 * h);
        // 1e-6 of the derivative plus the central difference's rounding, delta_R / h with
        // delta_R = eps cond(K) ||K|| (sensitivity_fd.hpp: the FE leg's K is C^-1 of a solve).
        const double tol =
            1e-6 * std::abs(ji.derivative[r]) + testing::rounding(m.responses, m.responses[r], 1.1e-16, true) / h;
        EXPECT_NEAR(ji.derivative[r], fd, tol) << home << " " << ji.input.key << " " << m.responses[r].name;
      }
      ++checked;
    }
    EXPECT_EQ(checked, 10);
  }
}

// The leg with the joints' contact tangents (coarse joints): the joint parts' materials against
// finite differences of the leg rebuilt from the case with the input changed (its contact
// tangents computed anew). The derivative holds the contact penalty eps = factor E_min / h; one
// [joints.contact] penalty_factor serves both joints, so a lower E of one part, the new E_min of
// its joint alone, could not be compensated in the other. The difference therefore only raises
// the input (every part is of the same E at the case's values, so E_min and eps stay):
// one-sided, second order, (-3 R(p) + 4 R(p + h) - R(p + 2 h)) / (2 h), h = 1e-3 p, small
// enough to keep the contact's active sets. Its truncation, h^2 |d3R/dp3| / 3, is about 1e-6
// of dR/dp for a response rational in p on the scale p: bar 1e-5 of dR/dp. Its rounding: the
// leg's solve, and the tangents' own (their frozen-set solves: a factorization's rounding, or a
// low-rank update's, refined to a residual of 1e-10; the joints' moduli carry at most 0.2 of
// the leg's K here, so 1e-9 of K taken), times the stencil's weights, 8 / 2. The dimensions are differentiated
// (numbers; their derivatives are checked on the joints' morphed meshes, joints_contact_tangent_shape_derivatives_test:
// a rebuilt leg remeshes its joints).
TEST(FeJointSolidSensitivity, WithContactTangentJointsTheMaterialDerivativesAreDifferencesOfTheRebuiltLeg) {
  pipeline::use_superelement_folder("");
  const std::vector<std::string> coarse{"fe.joint_springs=\"contact_tangent_solids\"", "joints.mesh.element_size_mm=3",
                                        "joints.mesh.interface_element_size_mm=1.5", "joints.contact.level=0"};
  pipeline::SensitivityModels which;
  which.paper = which.consistent = false;
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";
  const auto c = casefile::load_case(path, coarse);
  const auto state = casefile::resolve_state(c);
  const auto m = pipeline::case_sensitivity(c, state, which).front();
  ASSERT_EQ(m.model, "fe_beam");
  ASSERT_EQ(m.joint_inputs.size(), 24U);
  pipeline::SensitivityModels rebuilt = which;  // the responses only
  rebuilt.joint_inputs = false;
  int checked = 0, dimensions = 0;
  double worst = 0.0;
  for (const auto& ji : m.joint_inputs) {
    if (ji.input.material_parts == 0U) {
      EXPECT_TRUE(ji.input.differentiated) << ji.input.key;
      for (const double d : ji.derivative) EXPECT_TRUE(std::isfinite(d)) << ji.input.key;
      ++dimensions;
      continue;
    }
    // Every part's E, and the two-part clevis's nu.
    if (ji.input.poisson_ratio && ji.input.key != "joints.revolute.clevis_poisson_ratio") continue;
    const double h = 1e-3 * ji.input.value_si;
    auto responses_at = [&](double s) {
      auto o = coarse;
      o.push_back(fmt::format("{}={:.17g}", ji.input.key, ji.input.value_si + s));
      const auto cs = casefile::load_case(path, o);
      return pipeline::case_sensitivity(cs, state, rebuilt).front().responses;
    };
    const auto one = responses_at(h), two = responses_at(2 * h);
    ASSERT_EQ(one.size(), m.responses.size());
    for (std::size_t r = 0; r < m.responses.size(); ++r) {
      if (!m.responses[r].differentiable || !sensitivity::is_principal(m.responses[r])) continue;
      const double fd = (-3.0 * m.responses[r].value + 4.0 * one[r].value - two[r].value) / (2 * h);
      const double round = 4.0 *
                           (testing::rounding(m.responses, m.responses[r], 1.1e-16, true) +
                            testing::rounding(m.responses, m.responses[r], 1e-9)) /
                           h;
      EXPECT_NEAR(ji.derivative[r], fd, 1e-5 * std::abs(ji.derivative[r]) + round)
          << ji.input.key << " " << m.responses[r].name;
      if (round < 1e-3 * std::abs(ji.derivative[r]))
        worst = std::max(worst, std::abs(ji.derivative[r] - fd) / std::abs(ji.derivative[r]));
    }
    ++checked;
  }
  std::printf(
      "contact-tangent leg: %d joint materials checked, worst relative error %.2e where the rounding is below 1e-3\n",
      checked, worst);
  EXPECT_GT(worst, 0.0) << "no response whose rounding allows a comparison";
  EXPECT_EQ(checked, 6);
  EXPECT_EQ(dimensions, 14);
}

// Euler's sum over the moduli of response r of model m: sum_p p dR/dp over the links' E, the
// drive Ksm and every joint part's E (R times the sum of their elasticities).
double moduli_euler_sum(const ModelSensitivity& m, std::size_t r) {
  const Response& resp = m.responses[r];
  double e = resp.elasticity[slot(Input::servo_torsional_stiffness)] + resp.elasticity[slot(Input::youngs_modulus)];
  for (const auto& ji : m.joint_inputs)
    if (ji.input.key.ends_with("_youngs_modulus_pa")) e += ji.elasticity[r];
  return e * resp.value;
}

TEST(FeJointSolidSensitivity, WithBondedJointSolidsBothLegsAreHomogeneousOfDegreeOneInEveryModulus) {
  // With the joints as the joint solids, K is linear in the links' E, the drive and the joint
  // parts' E together (Ksp and Krp do not enter): sum_p p dR/dp = R over those inputs, for the
  // beam leg and the reduced solid leg, to 1e-8 of R plus the FE K's rounding u cond(K) ||K||.
  pipeline::use_superelement_folder("");
  const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml",
                                     {"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                      "joints.mesh.interface_element_size_mm=1.5", "fe.element_size_mm=4"});
  pipeline::SensitivityModels which;
  which.paper = which.consistent = false;
  which.fe_solid_reduced = true;
  const auto models = pipeline::case_sensitivity(c, casefile::resolve_state(c), which);
  ASSERT_EQ(models.size(), 2U);
  for (const auto& m : models) {
    ASSERT_EQ(m.joint_inputs.size(), 24U) << m.model;
    int checked = 0;
    for (std::size_t r = 0; r < m.responses.size(); ++r) {
      const Response& resp = m.responses[r];
      if (!resp.differentiable || resp.name == "det" || resp.name == "trace_compliance" || resp.name == "ksi") continue;
      const double sum = moduli_euler_sum(m, r);
      EXPECT_NEAR(sum, resp.value, 1e-8 * std::abs(resp.value) + testing::rounding(m.responses, resp, 1.1e-16, true))
          << m.model << " " << resp.name;
      EXPECT_EQ(resp.derivative[slot(Input::s_joint_stiffness)], 0.0) << m.model << " " << resp.name;
      ++checked;
    }
    EXPECT_GT(checked, 15) << m.model;
  }
}

TEST(FeJointSolidSensitivity, WithContactTangentJointsTheModuliCarryAllOfKButThePenaltysShare) {
  // With the joints' contact tangents, K is homogeneous of degree 1 in the links' E, the drive,
  // the joint parts' E and the contact penalty eps together; the derivatives hold eps, so over
  // the moduli sum_p (p/R) dR/dp = 1 - s, with s the penalty's share of R: s >= 0 for the
  // diagonal entries and the eigenvalues, which a stiffer joint does not lower (an off-diagonal
  // entry's share has either sign). The penalty (100 E_min / h) is far stiffer than the parts
  // next to it: s is small,
  // here below 1e-3 (measured at the default meshes: 3.6e-5 to 3.9e-5 at the configuration-I
  // home). An error in a joint derivative's size shows as an s of another size or sign.
  pipeline::use_superelement_folder("");
  const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml",
                                     {"fe.joint_springs=\"contact_tangent_solids\"", "joints.mesh.element_size_mm=3",
                                      "joints.mesh.interface_element_size_mm=1.5", "joints.contact.level=0"});
  pipeline::SensitivityModels which;
  which.paper = which.consistent = false;
  const auto m = pipeline::case_sensitivity(c, casefile::resolve_state(c), which).front();
  ASSERT_EQ(m.joint_inputs.size(), 24U);
  int checked = 0;
  double smallest = 1.0, largest = 0.0;
  for (std::size_t r = 0; r < m.responses.size(); ++r) {
    const Response& resp = m.responses[r];
    const bool diagonal = resp.name.size() == 3 && resp.name[0] == 'K' && resp.name[1] == resp.name[2];
    if (!resp.differentiable || !(diagonal || resp.name.starts_with("lambda"))) continue;
    const double sum = moduli_euler_sum(m, r);
    const double share = (resp.value - sum) / resp.value;
    const double round =
        (1e-8 * std::abs(resp.value) + testing::rounding(m.responses, resp, 1.1e-16, true)) / std::abs(resp.value);
    EXPECT_GE(share, -round) << resp.name;
    EXPECT_LE(share, 1e-3 + round) << resp.name;
    if (round < 1e-7) smallest = std::min(smallest, share), largest = std::max(largest, share);
    ++checked;
  }
  std::printf(
      "contact-tangent leg: the penalty's share of K_ii and the eigenvalues, 1 - the moduli's elasticities: %.2e to "
      "%.2e\n",
      smallest, largest);
  EXPECT_EQ(checked, 12);
}

// A spread of a joint solid's own input (the R eye's E, an interval off the case's value) with
// Ksp's: the FE beam leg with bonded joint solids takes its first-order band about the
// interval's centre, R(c) that of the leg rebuilt from the case with the key at the centre, and
// sd = |dR/dE| sd(E) with dR/dE the central difference of that leg, its joints condensed anew
// (h = 1e-3 E: 1e-5, the difference's truncation; a dimension would remesh the joint, whose
// noise no difference of this size resolves); Ksp does not enter it, and it draws no Monte
// Carlo sample (each would condense its joints anew). The paper's model, which the joint solids
// do not enter, has Ksp's band alone and its Monte Carlo.
TEST(FeJointSolidSensitivity, ASpreadOfAJointSolidsInputGivesTheFirstOrderBandAboutItsCentre) {
  pipeline::use_superelement_folder("");
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";
  const std::vector<std::string> coarse{"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                        "joints.mesh.interface_element_size_mm=1.5",
                                        "sensitivity.monte_carlo_samples=50"};
  auto with = [&](std::vector<std::string> o, const std::string& extra) {
    o.push_back(extra);
    return casefile::load_case(path, o);
  };
  const auto c =
      with(coarse, "sensitivity.uncertain={\"R E_eye\"={interval=[2.0e11, 2.3e11]}, Ksp={interval=[2e8, 3e8]}}");
  const auto state = casefile::resolve_state(c);
  pipeline::SensitivityModels which;
  which.consistent = false;
  const auto bands = pipeline::case_uncertainty(c, state, which, *c.uncertainty);
  ASSERT_EQ(bands.size(), 2u);
  const auto only_ksp = with(coarse, "sensitivity.uncertain={Ksp={interval=[2e8, 3e8]}}");
  const auto paper_alone = pipeline::case_uncertainty(only_ksp, state, {true, false, false}, *only_ksp.uncertainty);
  pipeline::SensitivityModels fe_only;
  fe_only.paper = fe_only.consistent = false;
  fe_only.joint_inputs = false;
  auto responses = [&](double e) {
    return pipeline::case_sensitivity(with(coarse, fmt::format("joints.revolute.eye_youngs_modulus_pa={:.17g}", e)),
                                      state, fe_only)
        .front()
        .responses;
  };
  const double e = 2.15e11, h = 1e-3 * e, sd_t = 0.3e11 / std::sqrt(12.0);
  const auto centre = responses(e), up = responses(e + h), down = responses(e - h);
  int checked = 0;
  for (const auto& b : bands[1].bands) {
    const auto at = [&](const std::vector<Response>& rs) {
      return std::find_if(rs.begin(), rs.end(), [&](const Response& r) { return r.name == b.name; });
    };
    if (at(centre) == centre.end() || !at(centre)->differentiable || !sensitivity::is_principal(*at(centre))) continue;
    EXPECT_NEAR(b.centre, at(centre)->value, 1e-12 * std::abs(b.centre)) << b.name;
    const double fd = (at(up)->value - at(down)->value) / (2 * h);
    const double round = testing::rounding(centre, *at(centre), 1.1e-16, true) / h;
    EXPECT_NEAR(b.first_order_sd, std::abs(fd) * sd_t, 1e-5 * b.first_order_sd + round * sd_t) << b.name;
    EXPECT_EQ(b.samples, 0) << b.name;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  ASSERT_EQ(bands[0].model, "paper");
  for (std::size_t i = 0; i < bands[0].bands.size(); ++i) {
    EXPECT_EQ(bands[0].bands[i].first_order_sd, paper_alone[0].bands[i].first_order_sd) << bands[0].bands[i].name;
    EXPECT_EQ(bands[0].bands[i].samples, 50) << bands[0].bands[i].name;
  }
  // The eye's E alone: the paper model, which it does not enter, has a band of 0 and draws no
  // sample (each would be the same model).
  const auto only_eye = with(coarse, "sensitivity.uncertain={\"R E_eye\"={interval=[2.0e11, 2.3e11]}}");
  for (const auto& b :
       pipeline::case_uncertainty(only_eye, state, {true, false, false}, *only_eye.uncertainty)[0].bands) {
    EXPECT_EQ(b.first_order_sd, 0.0) << b.name;
    EXPECT_EQ(b.samples, 0) << b.name;
  }
}

// With [sensitivity] solid_monte_carlo_samples = n the beam leg with bonded joint solids draws
// the first n of the samples that the paper model draws all of, each with its joints formed
// anew (condensed for their matrices only): its Monte Carlo is the mean, sd, extremes and
// percentiles of the leg rebuilt at each drawn sample through the case's own path (the
// [joints] keys set on the command line, the joints condensed through the store), to 1e-9.
// The spread is of materials (the R eye's E, the S stud's nu) and Ksp, which does not enter the
// leg: the joints' meshes stay, and the samples' mean is the first order's value at the samples'
// mean inputs to their second order (relative spreads <= 2.4e-2: 1e-4).
TEST(FeJointSolidSensitivity, WithSolidMonteCarloSamplesTheJointSolidLegDrawsTheFirstSamplesItsJointsFormedAnew) {
  pipeline::use_superelement_folder("");
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";
  const std::vector<std::string> coarse{"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                        "joints.mesh.interface_element_size_mm=1.5"};
  auto with = [&](std::vector<std::string> o, const std::vector<std::string>& extra) {
    o.insert(o.end(), extra.begin(), extra.end());
    return casefile::load_case(path, o);
  };
  constexpr int kJointSamples = 4;
  const auto c = with(coarse, {"sensitivity.monte_carlo_samples=40",
                               fmt::format("sensitivity.solid_monte_carlo_samples={}", kJointSamples),
                               "sensitivity.uncertain={\"R E_eye\"={interval=[2.1e11, 2.2e11]}, Ksp={interval=[2e8, "
                               "3e8]}, \"S nu_stud\"={normal=[0.3, 0.002]}}"});
  const auto state = casefile::resolve_state(c);
  pipeline::SensitivityModels which;
  which.consistent = false;
  const auto bands = pipeline::case_uncertainty(c, state, which, *c.uncertainty);
  ASSERT_EQ(bands.size(), 2u);
  ASSERT_EQ(bands[1].model, "fe_beam");
  for (const auto& b : bands[0].bands) EXPECT_EQ(b.samples, 40) << "paper " << b.name;

  // The drawn samples' joint values, and the leg rebuilt at each through the case's keys.
  auto spec = *c.uncertainty;
  spec.monte_carlo_samples = kJointSamples;
  const auto samples = sensitivity::draw_samples(spec, pipeline::case_inputs(c));
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(kJointSamples));
  pipeline::SensitivityModels fe_only;
  fe_only.paper = fe_only.consistent = false;
  const auto eye = *sensitivity::find_joint_solid_input("joints.revolute.eye_youngs_modulus_pa");
  const auto stud_nu = *sensitivity::find_joint_solid_input("joints.spherical.stud_poisson_ratio");
  std::map<std::string, std::vector<double>> rebuilt;
  double mean_eye = 0.0, mean_nu = 0.0;
  for (const auto& sample : samples) {
    ASSERT_EQ(sample.joint_values.size(), 2u);
    double e = 0.0, nu = 0.0;
    for (const auto& [index, value] : sample.joint_values) (index == eye ? e : nu) = value;
    EXPECT_GE(e, 2.1e11);
    EXPECT_LE(e, 2.2e11);
    mean_eye += e / kJointSamples;
    mean_nu += nu / kJointSamples;
    const auto leg =
        pipeline::case_sensitivity(with(coarse, {fmt::format("joints.revolute.eye_youngs_modulus_pa={:.17g}", e),
                                                 fmt::format("joints.spherical.stud_poisson_ratio={:.17g}", nu)}),
                                   state, fe_only);
    for (const auto& r : leg.front().responses) rebuilt[r.name].push_back(r.value);
  }
  // The first order about the centres, with the joint derivatives at the centres.
  const auto at_centre = pipeline::case_sensitivity(pipeline::case_at_centres(c, *c.uncertainty), state, fe_only);
  int checked = 0;
  for (const auto& b : bands[1].bands) {
    const auto it = rebuilt.find(b.name);
    if (it == rebuilt.end() || it->second.size() != samples.size()) continue;
    const auto r = std::find_if(at_centre[0].responses.begin(), at_centre[0].responses.end(),
                                [&](const Response& x) { return x.name == b.name; });
    if (r == at_centre[0].responses.end() || !r->differentiable || !sensitivity::is_principal(*r)) continue;
    std::vector<double> x = it->second;
    std::sort(x.begin(), x.end());
    double mean = 0.0;
    for (const double v : x) mean += v / static_cast<double>(x.size());
    double ss = 0.0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    const double sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
    const double scale = std::abs(mean);
    EXPECT_EQ(b.samples, kJointSamples) << b.name;
    EXPECT_NEAR(b.mc_mean, mean, 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_sd, sd, 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_min, x.front(), 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_max, x.back(), 1e-9 * scale) << b.name;
    // The percentiles: linear interpolation between the order statistics at q (n - 1).
    const auto quantile = [&x](double q) {
      const double pos = q * static_cast<double>(x.size() - 1);
      const auto lo = static_cast<std::size_t>(pos);
      return x[lo] + (pos - static_cast<double>(lo)) * (x[std::min(lo + 1, x.size() - 1)] - x[lo]);
    };
    EXPECT_NEAR(b.mc_p025, quantile(0.025), 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_p975, quantile(0.975), 1e-9 * scale) << b.name;
    const double first_order = r->value + r->joint_derivative.at(eye) * (mean_eye - 2.15e11) +
                               r->joint_derivative.at(stud_nu) * (mean_nu - 0.3);
    EXPECT_NEAR(mean, first_order, 1e-4 * scale) << b.name;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// The same with the joints' contact tangents (coarse joints at 500 N): each of the first 2
// samples solves its joints' contact again, and the leg's Monte Carlo is the mean, sd and
// extremes of the leg rebuilt at each drawn sample through the case's own path (the [joints]
// key set, the tangents of the case), to 1e-9.
TEST(FeJointSolidSensitivity, WithSolidMonteCarloSamplesTheContactTangentLegSolvesEachSamplesContactAgain) {
  pipeline::use_superelement_folder("");
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";
  const std::vector<std::string> coarse{"fe.joint_springs=\"contact_tangent_solids\"", "joints.mesh.element_size_mm=3",
                                        "joints.mesh.interface_element_size_mm=1.5", "joints.contact.level=0"};
  auto with = [&](std::vector<std::string> o, const std::vector<std::string>& extra) {
    o.insert(o.end(), extra.begin(), extra.end());
    return casefile::load_case(path, o);
  };
  const auto c = with(coarse, {"sensitivity.monte_carlo_samples=10", "sensitivity.solid_monte_carlo_samples=2",
                               "sensitivity.uncertain.\"R E_eye\"={interval=[2.0e11, 2.1e11]}"});
  const auto state = casefile::resolve_state(c);
  pipeline::SensitivityModels fe_only;
  fe_only.paper = fe_only.consistent = false;
  const auto bands = pipeline::case_uncertainty(c, state, fe_only, *c.uncertainty);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_EQ(bands[0].drawn_samples, 2);
  EXPECT_EQ(bands[0].failed_samples, 0);
  auto spec = *c.uncertainty;
  spec.monte_carlo_samples = 2;
  std::map<std::string, std::vector<double>> rebuilt;
  for (const auto& sample : sensitivity::draw_samples(spec, pipeline::case_inputs(c))) {
    ASSERT_EQ(sample.joint_values.size(), 1u);
    fe_only.joint_inputs = false;
    const auto leg = pipeline::case_sensitivity(
        with(coarse, {fmt::format("joints.revolute.eye_youngs_modulus_pa={:.17g}", sample.joint_values[0].second)}),
        state, fe_only);
    for (const auto& r : leg.front().responses) rebuilt[r.name].push_back(r.value);
  }
  int checked = 0;
  for (const auto& b : bands[0].bands) {
    const auto it = rebuilt.find(b.name);
    if (it == rebuilt.end() || it->second.size() != 2 || b.samples == 0) continue;
    const auto& x = it->second;
    const double mean = 0.5 * (x[0] + x[1]), scale = std::abs(mean);
    EXPECT_EQ(b.samples, 2) << b.name;
    EXPECT_NEAR(b.mc_mean, mean, 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_sd, std::abs(x[0] - x[1]) / std::sqrt(2.0), 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_min, std::min(x[0], x[1]), 1e-9 * scale) << b.name;
    EXPECT_NEAR(b.mc_max, std::max(x[0], x[1]), 1e-9 * scale) << b.name;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(FeJointSolidSensitivity, LegsWithoutJointSolidsHaveNoJointInputs) {
  pipeline::SensitivityModels which;
  which.paper = which.consistent = false;
  for (const char* joints : {"\"along_link\"", "\"all_coupled\""}) {
    const auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml",
                                       {std::string("fe.joint_springs=") + joints});
    EXPECT_TRUE(pipeline::case_sensitivity(c, casefile::resolve_state(c), which).front().joint_inputs.empty())
        << joints;
  }
}

}  // namespace
}  // namespace pkm::sensitivity
