#include "postproc/sensitivity_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "postproc/stiffness_report.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::postproc {

namespace {

using sensitivity::info;
using sensitivity::Input;
using sensitivity::input_table;
using sensitivity::kInputCount;

std::string convention_text(const sensitivity::ModelSensitivity& m) {
  return stiffness_convention_text(m.stiffness, m.convention);
}

std::string distribution_text(const sensitivity::UncertainInput& u) {
  if (u.distribution == sensitivity::Distribution::interval) {
    return fmt::format("{} uniform on [{:.6g}, {:.6g}] {}", u.symbol(), u.a, u.b, u.si_unit());
  }
  return fmt::format("{} normal, mean {:.6g}, sd {:.6g} {}", u.symbol(), u.a, u.b, u.si_unit());
}

}  // namespace

std::string uncertainty_conventions_text(const sensitivity::UncertaintySpec& spec) {
  std::string s = "uncertain inputs (independent; the others at the case's values):\n";
  for (const auto& u : spec.inputs) s += "  " + distribution_text(u) + "\n";
  s += "first order: about the centres (interval midpoints, normal means), sd = sqrt(sum (dR/dp)^2 var p); linear\n"
       "             range R(c) -/+ sum |dR/dp| h (h: interval half-width, 3 sd for a normal)\n";
  const bool joints = sensitivity::spreads_joint_solids(spec);
  if (joints) {
    s += "joint solids: their inputs enter only the FE legs whose joints are the joint solids ([fe] joint_springs =\n"
         "             \"bonded_solids\" or \"contact_tangent_solids\"); every other model's derivative in them is\n"
         "             exactly 0\n";
  }
  s += fmt::format("Monte Carlo: {} seeded samples (seed {}), the model evaluated at each; percentiles 2.5 and 97.5\n",
                   spec.monte_carlo_samples, spec.seed);
  // The legs that condense solids for every sample: the reduced solid leg when the spread
  // changes its link bodies, a leg whose joints are the joint solids when it changes those.
  const bool link_bodies = sensitivity::spreads_link_bodies(spec);
  if (link_bodies || joints) {
    const char* solids = link_bodies && joints ? "the reduced solid leg's link bodies, the joint solids"
                         : link_bodies         ? "the reduced solid leg's link bodies"
                                               : "the joint solids of a leg whose joints they are";
    const int n = std::min(spec.monte_carlo_samples, spec.solid_monte_carlo_samples);
    s += fmt::format("             a leg whose solids the spread changes ({})\n", solids);
    s += n > 0 ? fmt::format(
                     "             draws the first {} of them ([sensitivity] solid_monte_carlo_samples),\n"
                     "             each condensing those solids anew\n",
                     n)
               : std::string(
                     "             has the first order only ([sensitivity] solid_monte_carlo_samples = N\n"
                     "             draws the first N, each condensing those solids anew)\n");
  }
  return s;
}

std::string sensitivity_conventions_text(sensitivity::PoseHold hold) {
  const std::string held =
      hold == sensitivity::PoseHold::strokes
          ? "held fixed: the three actuator strokes (--hold strokes) and every other input; the\n"
            "            architecture (a, l1, l, L, b, D0) moves the pose q with it (dq = -J^-1 ds/dp, the\n"
            "            forward kinematics differentiated) and the joint frames\n"
          : "held fixed: the pose coordinates q (the platform's independent coordinates; --hold q) and\n"
            "            every other input; the architecture (a, l1, l, L, b, D0) moves the joint frames at\n"
            "            that q (the inverse kinematics differentiated; a pose given by strokes or as the home\n"
            "            is held at its q)\n";
  return held +
         "n/a:        no derivative (a repeated eigenvalue; det, trace(K^-1) of a singular K); in a band, also\n"
         "            an uncertain input the model does not differentiate\n"
         "—:          an input the model's method does not differentiate (null in the JSON, not ranked): a\n"
         "            joint solid's dimension without a design velocity (the S ball and neck diameters and\n"
         "            the housing top, with the housing tilted or its top at or below the ball's centre)\n"
         "derivative: dR/dp per SI unit of the input p (the unit column of the inputs table)\n"
         "elasticity: e = (p/R) dR/dp, the relative change of R per relative change of p (0.1 = 1 % per 10 %)\n"
         "responses:  significant entries of K (|K_ij| >= 1e-6 max|K|, i <= j), eigenvalues of (K + K^T)/2\n"
         "            ascending, det K, trace(K^-1), KSI = lambda_min/lambda_max\n";
}

nlohmann::json sensitivity_json(const SensitivityReport& r) {
  nlohmann::json j;
  j["case"] = r.case_name;
  j["case_path"] = r.case_path;
  j["pose"] = r.pose;
  j["conventions"] = sensitivity_conventions_text(r.hold);
  j["hold"] = sensitivity::to_string(r.hold);
  j["inputs"] = nlohmann::json::array();
  for (const auto& i : input_table()) {
    j["inputs"].push_back({{"key", i.key},
                           {"symbol", i.symbol},
                           {"si_unit", i.si_unit},
                           {"value", sensitivity::value(r.inputs, i.input)}});
  }
  j["models"] = nlohmann::json::array();
  for (const auto& m : r.models) {
    nlohmann::json jm{{"model", m.model}, {"method", m.method}, {"convention", convention_text(m)}};
    jm["responses"] = nlohmann::json::array();
    for (const auto& resp : m.responses) {
      nlohmann::json d = nlohmann::json::object(), e = nlohmann::json::object();
      for (std::size_t u = 0; u < kInputCount; ++u) {
        const char* key = input_table()[u].key;
        d[key] = resp.differentiable ? nlohmann::json(resp.derivative[u]) : nlohmann::json(nullptr);
        e[key] = resp.differentiable ? nlohmann::json(resp.elasticity[u]) : nlohmann::json(nullptr);
      }
      nlohmann::json ranking = nlohmann::json::array();
      for (Input i : sensitivity::ranked_inputs(resp)) {
        if (!std::isnan(resp.elasticity[static_cast<std::size_t>(i)])) ranking.push_back(info(i).key);
      }
      jm["responses"].push_back({{"name", resp.name},
                                 {"unit", resp.unit},
                                 {"value", std::isfinite(resp.value) ? nlohmann::json(resp.value) : nullptr},
                                 {"differentiable", resp.differentiable},
                                 {"derivative", d},
                                 {"elasticity", e},
                                 {"ranking", ranking}});
    }
    if (!m.joint_inputs.empty()) {
      jm["joint_inputs"] = nlohmann::json::array();
      for (const auto& ji : m.joint_inputs) {
        nlohmann::json d = nlohmann::json::object(), e = nlohmann::json::object();
        for (std::size_t k = 0; k < m.responses.size() && k < ji.derivative.size(); ++k) {
          const bool known = m.responses[k].differentiable && std::isfinite(ji.derivative[k]);
          d[m.responses[k].name] = known ? nlohmann::json(ji.derivative[k]) : nlohmann::json(nullptr);
          e[m.responses[k].name] = known ? nlohmann::json(ji.elasticity[k]) : nlohmann::json(nullptr);
        }
        jm["joint_inputs"].push_back({{"key", ji.input.key},
                                      {"symbol", ji.input.symbol},
                                      {"si_unit", ji.input.si_unit},
                                      {"value", ji.input.value_si},
                                      {"differentiated", ji.input.differentiated},
                                      {"derivative", d},
                                      {"elasticity", e}});
      }
    }
    j["models"].push_back(jm);
  }
  if (!r.bands.empty()) {
    nlohmann::json u = nlohmann::json::array();
    for (const auto& in : r.uncertainty.inputs) {
      u.push_back({{"key", in.key()},
                   {"distribution", in.distribution == sensitivity::Distribution::interval ? "interval" : "normal"},
                   {"a_si", in.a},
                   {"b_si", in.b}});
    }
    j["uncertainty"] = {{"inputs", u},
                        {"monte_carlo_samples", r.uncertainty.monte_carlo_samples},
                        {"seed", r.uncertainty.seed},
                        {"conventions", uncertainty_conventions_text(r.uncertainty)},
                        {"models", nlohmann::json::array()}};
    for (const auto& m : r.bands) {
      nlohmann::json jb = nlohmann::json::array();
      for (const auto& b : m.bands) {
        jb.push_back({{"name", b.name},
                      {"unit", b.unit},
                      {"centre", b.centre},
                      {"first_order_sd", b.first_order_sd},
                      {"linear_low", b.linear_low},
                      {"linear_high", b.linear_high},
                      {"samples", b.samples},
                      {"mc_mean", b.mc_mean},
                      {"mc_sd", b.mc_sd},
                      {"mc_p025", b.mc_p025},
                      {"mc_p975", b.mc_p975},
                      {"mc_min", b.mc_min},
                      {"mc_max", b.mc_max}});
      }
      j["uncertainty"]["models"].push_back({{"model", m.model}, {"bands", jb}});
    }
  }
  return j;
}

}  // namespace pkm::postproc
