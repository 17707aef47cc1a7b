#include "batch/report_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sensitivity/inputs.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

const ModelResult* model_of(const PoseRecord& r, const std::string& model) {
  const auto it = r.models.find(model);
  return it == r.models.end() ? nullptr : &it->second;
}

}  // namespace

json sensitivity_map_data(const json& poses, const std::map<std::string, PoseRecord>& records,
                          const std::vector<std::string>& models) {
  const auto& table = sensitivity::input_table();
  json out = json::object();
  for (const auto& m : models) {
    // The model's sensitivity at each pose of the set (null where it has none).
    std::vector<const ModelResult*> at;
    const SensitivityRecord* first = nullptr;  // the spread as the first record states it
    for (const auto& p : poses) {
      const auto it = records.find(p.at("key").get<std::string>());
      const ModelResult* mr = it == records.end() ? nullptr : model_of(it->second, m);
      at.push_back(mr != nullptr && mr->sensitivity ? mr : nullptr);
      if (first == nullptr && at.back() != nullptr) first = &*mr->sensitivity;
    }
    if (first == nullptr) continue;
    // The case's inputs, then (for a leg with bonded joint solids) the joint solids' own.
    const SensitivityRecord* with_joints = nullptr;
    for (const ModelResult* mr : at) {
      if (mr != nullptr && mr->sensitivity->joint_inputs) {
        with_joints = &*mr->sensitivity;
        break;
      }
    }
    json symbols = json::array();
    for (const auto& i : table) symbols.push_back(i.symbol);
    if (with_joints != nullptr) {
      for (const auto& sym : with_joints->joint_inputs->symbols) symbols.push_back(sym);
    }
    const std::size_t n_inputs = symbols.size();
    json elasticity = json::array(), dominant = json::array(), relative_sd = json::array(), centre = json::array();
    json mc_relative_sd = json::array(), mc_ratio = json::array(), mc_shift = json::array(), mc_p025 = json::array(),
         mc_p975 = json::array();
    bool has_sd = false, has_mc = false;
    for (int d = 0; d < 6; ++d) {
      const std::string name = fmt::format("K{0}{0}", d + 1);
      json e_d = json::array();
      for (std::size_t k = 0; k < n_inputs; ++k) e_d.push_back(json::array());
      json dom = json::array(), sd = json::array(), at_centres = json::array();
      json mc_sd = json::array(), ratio = json::array(), shift = json::array(), lo = json::array(), hi = json::array();
      for (const ModelResult* mr : at) {
        const SensitivityRecord* s =
            mr != nullptr && mr->sensitivity->derivatives.count(name) != 0 ? &*mr->sensitivity : nullptr;
        const double kdd = s != nullptr ? mr->k(d, d) : 0.0;
        const std::optional<std::vector<double>>* dv = s != nullptr ? &s->derivatives.at(name) : nullptr;
        const JointInputsRecord* joints = s != nullptr && s->joint_inputs ? &*s->joint_inputs : nullptr;
        const std::optional<std::vector<double>>* jv = nullptr;
        if (joints != nullptr) {
          const auto it = joints->derivatives.find(name);
          if (it != joints->derivatives.end()) jv = &it->second;
        }
        double best = 1e-9;  // an elasticity at or below this is rounding: the input does not move K
        json best_k = nullptr;
        for (std::size_t k = 0; k < n_inputs; ++k) {
          const bool joint = k >= table.size();
          const std::optional<std::vector<double>>* v = joint ? jv : dv;
          const std::size_t i = joint ? k - table.size() : k;
          if (v == nullptr || !v->has_value() || i >= (*v)->size() || kdd == 0.0) {
            e_d[k].push_back(nullptr);
            continue;
          }
          const double p = joint ? joints->values[i] : s->input_values[i];
          const double e = (**v)[i] * p / kdd;
          e_d[k].push_back(std::isfinite(e) ? json(e) : json(nullptr));  // NaN: not differentiated
          if (std::abs(e) > best) best = std::abs(e), best_k = k;
        }
        dom.push_back(best_k);
        // sd relative to K at the spread's centres, where the first order is taken.
        const bool banded = s != nullptr && s->first_order_sd && s->first_order_sd->count(name) != 0 &&
                            s->first_order_centre && s->first_order_centre->count(name) != 0 &&
                            s->first_order_centre->at(name) != 0.0;
        if (banded) {
          sd.push_back(s->first_order_sd->at(name) / std::abs(s->first_order_centre->at(name)));
          at_centres.push_back(s->first_order_centre->at(name));
          has_sd = true;
        } else {
          sd.push_back(nullptr);
          at_centres.push_back(nullptr);
        }
        // The Monte Carlo's sd on the same scale, its ratio to the first order's and its mean's
        // shift from K at the centres in first-order sds (1 and 0 where the entry is linear in
        // the inputs over the spread), and its 2.5 and 97.5 percentiles.
        const MonteCarloStatistics* mc = nullptr;
        if (banded && s->monte_carlo) {
          const auto it = s->monte_carlo->responses.find(name);
          if (it != s->monte_carlo->responses.end()) mc = &it->second;
        }
        if (mc != nullptr) {
          const double fo = s->first_order_sd->at(name);
          mc_sd.push_back(mc->sd / std::abs(s->first_order_centre->at(name)));
          ratio.push_back(fo > 0.0 ? json(mc->sd / fo) : json(nullptr));
          shift.push_back(fo > 0.0 ? json((mc->mean - s->first_order_centre->at(name)) / fo) : json(nullptr));
          lo.push_back(mc->p025);
          hi.push_back(mc->p975);
          has_mc = true;
        } else {
          for (json* a : {&mc_sd, &ratio, &shift, &lo, &hi}) a->push_back(nullptr);
        }
      }
      elasticity.push_back(e_d);
      dominant.push_back(dom);
      relative_sd.push_back(sd);
      centre.push_back(at_centres);
      mc_relative_sd.push_back(mc_sd);
      mc_ratio.push_back(ratio);
      mc_shift.push_back(shift);
      mc_p025.push_back(lo);
      mc_p975.push_back(hi);
    }
    // Per entry, the share of the poses (with a result) where each input dominates.
    json shares = json::array();
    for (int d = 0; d < 6; ++d) {
      std::map<std::string, double> count;
      double n = 0.0;
      for (const auto& v : dominant[static_cast<std::size_t>(d)]) {
        if (v.is_null()) continue;
        count[symbols[v.get<std::size_t>()].get<std::string>()] += 1.0;
        n += 1.0;
      }
      json share = json::object();
      for (const auto& [sym, c] : count) share[sym] = c / n;
      shares.push_back(share);
    }
    // The inputs the model's method does not differentiate (null at every pose): the dominant
    // input is chosen among the others.
    json not_differentiated = json::array();
    for (std::size_t k = 0; k < n_inputs; ++k) {
      bool any = false;
      for (const auto& e_d : elasticity) {
        for (const auto& v : e_d[k]) any = any || (v.is_number() && std::isfinite(v.get<double>()));
      }
      if (!any) not_differentiated.push_back(symbols[k]);
    }
    json entry = {{"inputs", symbols},
                  {"elasticity", elasticity},
                  {"dominant", dominant},
                  {"dominant_share", shares},
                  {"not_differentiated", not_differentiated}};
    if (with_joints != nullptr) entry["joint_inputs_from"] = table.size();
    if (has_sd) {
      entry["relative_sd"] = relative_sd;
      entry["centre"] = centre;
      entry["spread"] = first->spread.value_or("");
    }
    if (has_mc) {
      std::int64_t samples = 0, failed = 0;
      for (const ModelResult* mr : at) {
        if (mr == nullptr || !mr->sensitivity->monte_carlo) continue;
        samples = std::max(samples, mr->sensitivity->monte_carlo->samples);
        failed += mr->sensitivity->monte_carlo->failed_samples;
      }
      entry["monte_carlo"] = {{"samples", samples},   {"failed_samples", failed}, {"relative_sd", mc_relative_sd},
                              {"sd_ratio", mc_ratio}, {"mean_shift", mc_shift},   {"p025", mc_p025},
                              {"p975", mc_p975}};
    }
    out[m] = entry;
  }
  return out;
}

}  // namespace pkm::batch
