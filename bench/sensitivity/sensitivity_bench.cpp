// The cost of all derivatives at one pose against one evaluation of the same model, for the
// analytic models, the FE beam leg and the reduced solid leg, and the two FE legs with bonded
// joint solids (with the joint solids' own inputs). The bar: all derivatives <= 5x one
// evaluation.
//   evaluation:  inverse kinematics, K and its responses' values (entries, eigenvalues, det,
//                trace(K^-1), KSI) -- analytic; the FE leg meshed, solved and condensed -- FE
//   derivatives: the same plus dK/dp for every input and every response's derivatives
// Run: ./build/bench/sensitivity/sensitivity_bench [CASE] (default: cases/config1_home.toml)
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <string>

#include "analytic/component_stiffness.hpp"
#include "analytic/indices.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/fe_beam_sensitivity.hpp"
#include "pipeline/fe_joint_sensitivity.hpp"
#include "pipeline/fe_solid_sensitivity.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"
#include "sensitivity/analytic_derivatives.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"

namespace {

using namespace pkm;
using Clock = std::chrono::steady_clock;

template <class F>
double seconds_per_call(int n, F&& f) {
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) f(i);
  return std::chrono::duration<double>(Clock::now() - t0).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";
  const auto c = casefile::load_case(path);
  const auto pose = casefile::resolve_pose(c);
  const auto inputs = pipeline::case_inputs(c);
  double sink = 0.0;
  fmt::print("case {}: all derivatives ({} inputs) at one pose vs one evaluation (bar: <= 5x)\n", c.name,
             sensitivity::kInputCount);
  for (auto kind : {analytic::ModelKind::paper, analytic::ModelKind::consistent}) {
    auto o = c.analytic;
    o.model = kind;
    if (kind == analytic::ModelKind::consistent) o = analytic::consistent_counterpart(c.analytic);
    const auto k = analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m);
    const int n = 200000;
    auto moved = [&](int i) {  // a slightly different pose every call, as in a sweep
      geometry::PoseCoordinates q = pose;
      q.q[0] += 1e-9 * (i % 1000);
      return geometry::inverse_kinematics(c.mechanism, q);
    };
    const double t_eval = seconds_per_call(n, [&](int i) {
      const auto r = analytic::evaluate_stiffness(k, moved(i));
      const auto ix = analytic::stiffness_indices(r.stiffness.k);
      sink += ix.compliance_trace + r.stiffness.k(0, 0);
    });
    const double t_deriv = seconds_per_call(n, [&](int i) {
      const auto d = sensitivity::analytic_stiffness_derivatives(k, c.physical, moved(i));
      const auto rs = sensitivity::stiffness_responses(d.result.stiffness, d.dk, inputs);
      sink += rs.back().derivative[0];
    });
    fmt::print("  {:<10} evaluation {:8.3f} us, all derivatives {:8.3f} us: ratio {:.2f}\n", analytic::to_string(kind),
               t_eval * 1e6, t_deriv * 1e6, t_deriv / t_eval);
  }
  {
    casefile::FeSpec fe = c.fe;
    fe.discretisation = casefile::FeDiscretisation::beam;
    const auto state = geometry::inverse_kinematics(c.mechanism, pose);
    const auto k = analytic::resolve_constants(c.physical, c.analytic, c.mechanism.platform_side_m);
    const analytic::StiffnessMatrix convention = analytic::evaluate_stiffness(k, state).stiffness;
    const int n = 40;
    const double t_eval = seconds_per_call(n, [&](int) {
      const auto ev = pipeline::evaluate_fe(c, fe, state, convention);
      const auto ix = analytic::stiffness_indices(ev->condensation.stiffness);
      sink += ix.compliance_trace;
    });
    const double t_deriv = seconds_per_call(n, [&](int) {
      const auto ev = pipeline::evaluate_fe(c, fe, state, convention);
      const auto d = pipeline::fe_beam_case_derivatives(c, fe, state, *ev, convention);
      const auto rs = sensitivity::stiffness_responses(d.stiffness, d.dk, inputs);
      sink += rs.back().derivative[0];
    });
    fmt::print("  {:<10} evaluation {:8.3f} ms, all derivatives {:8.3f} ms: ratio {:.2f} ({})\n", "fe_beam",
               t_eval * 1e3, t_deriv * 1e3, t_deriv / t_eval, casefile::describe(fe));
  }
  {
    // The reduced solid leg: its superelements condensed once (in memory) before the timing,
    // as a batch or a second command finds them in the store.
    pipeline::use_superelement_folder("");
    casefile::FeSpec fe = c.fe;
    fe.discretisation = casefile::FeDiscretisation::solid_reduced;
    const auto state = geometry::inverse_kinematics(c.mechanism, pose);
    const auto k = analytic::resolve_constants(c.physical, c.analytic, c.mechanism.platform_side_m);
    const analytic::StiffnessMatrix convention = analytic::evaluate_stiffness(k, state).stiffness;
    (void)pipeline::evaluate_fe(c, fe, state, convention);
    const int n = 200;
    const double t_eval = seconds_per_call(n, [&](int) {
      const auto ev = pipeline::evaluate_fe(c, fe, state, convention);
      const auto ix = analytic::stiffness_indices(ev->condensation.stiffness);
      sink += ix.compliance_trace;
    });
    const auto derivatives = [&](int) {
      const auto ev = pipeline::evaluate_fe(c, fe, state, convention);
      const auto d = pipeline::fe_solid_reduced_case_derivatives(c, fe, state, *ev, convention);
      const auto rs = sensitivity::stiffness_responses(d.stiffness, d.dk, inputs);
      sink += rs.back().derivative[0];
    };
    // The bodies' dS/dE, dS/d nu, dS/dD, dS/dd and dS/dL are condensed at the first call, once
    // per superelement.
    const double t_first = seconds_per_call(1, derivatives);
    const double t_deriv = seconds_per_call(n, derivatives);
    fmt::print(
        "  {:<10} evaluation {:8.3f} ms, all derivatives {:8.3f} ms: ratio {:.2f} ({}; the first call {:.1f} ms, the "
        "bodies' material and shape derivatives condensed)\n",
        "fe_solid_reduced", t_eval * 1e3, t_deriv * 1e3, t_deriv / t_eval, casefile::describe(fe), t_first * 1e3);
  }
  for (const char* springs : {"bonded_solids", "contact_tangent_solids"}) {
    // The legs with the joints as bonded joint solids or their contact tangents ([joints]
    // default meshes, formed once in memory before the timing): every input of the case and the
    // joint solids' 24 inputs. The joint matrices' derivatives are formed at the first call, once
    // per process: condensed on each joint superelement, or the contact solved again on each
    // joint's mesh and differentiated on its frozen active set.
    const auto cj = casefile::load_case(path, {fmt::format("fe.joint_springs=\"{}\"", springs)});
    const auto state = geometry::inverse_kinematics(cj.mechanism, pose);
    const auto k = analytic::resolve_constants(cj.physical, cj.analytic, cj.mechanism.platform_side_m);
    const analytic::StiffnessMatrix convention = analytic::evaluate_stiffness(k, state).stiffness;
    for (auto discretisation : {casefile::FeDiscretisation::beam, casefile::FeDiscretisation::solid_reduced}) {
      casefile::FeSpec fe = cj.fe;
      fe.discretisation = discretisation;
      (void)pipeline::evaluate_fe(cj, fe, state, convention);
      const int n = 100;
      const double t_eval = seconds_per_call(n, [&](int) {
        const auto ev = pipeline::evaluate_fe(cj, fe, state, convention);
        sink += analytic::stiffness_indices(ev->condensation.stiffness).compliance_trace;
      });
      const auto derivatives = [&](int) {
        const auto ev = pipeline::evaluate_fe(cj, fe, state, convention);
        const auto d = discretisation == casefile::FeDiscretisation::beam
                           ? pipeline::fe_beam_case_derivatives(cj, fe, state, *ev, convention)
                           : pipeline::fe_solid_reduced_case_derivatives(cj, fe, state, *ev, convention);
        const auto rs = sensitivity::stiffness_responses(d.stiffness, d.dk, inputs);
        const auto joints = pipeline::fe_joint_input_sensitivities(cj, fe, *ev, d.stiffness, rs);
        sink += rs.back().derivative[0] + joints.back().derivative[0];
      };
      const double t_first = seconds_per_call(1, derivatives);
      const double t_deriv = seconds_per_call(n, derivatives);
      fmt::print(
          "  {:<10} evaluation {:8.3f} ms, all derivatives {:8.3f} ms: ratio {:.2f} ({}; with the joint solids' 24 "
          "inputs; the first call {:.1f} ms, the joint matrices' derivatives formed)\n",
          discretisation == casefile::FeDiscretisation::beam ? "fe_beam" : "fe_solid_reduced", t_eval * 1e3,
          t_deriv * 1e3, t_deriv / t_eval, casefile::describe(fe), t_first * 1e3);
    }
  }
  return std::isfinite(sink) ? 0 : 1;
}
