#include "batch/report_sensitivity.hpp"

#include <fmt/format.h>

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
  json out = json::object();
  for (const auto& m : models) {
    // The inputs and the spread as the first record with this model's sensitivity states them.
    const json* first = nullptr;
    for (const auto& p : poses) {
      const auto it = records.find(p.at("key").get<std::string>());
      const ModelResult* mr = it == records.end() ? nullptr : model_of(it->second, m);
      if (mr != nullptr && !mr->sensitivity.is_null()) {
        first = &mr->sensitivity;
        break;
      }
    }
    if (first == nullptr) continue;
    const json& keys = (*first)["inputs"];
    json symbols = json::array();
    for (const auto& k : keys) {
      const auto input = sensitivity::find_input(k.get<std::string>());
      symbols.push_back(input ? sensitivity::info(*input).symbol : k.get<std::string>());
    }
    const std::size_t n_inputs = keys.size();
    json elasticity = json::array(), dominant = json::array(), relative_sd = json::array();
    bool has_sd = false;
    for (int d = 0; d < 6; ++d) {
      const std::string name = fmt::format("K{0}{0}", d + 1);
      json e_d = json::array();
      for (std::size_t k = 0; k < n_inputs; ++k) e_d.push_back(json::array());
      json dom = json::array(), sd = json::array();
      for (const auto& p : poses) {
        const auto it = records.find(p.at("key").get<std::string>());
        const json* s = nullptr;
        double kdd = 0.0;
        const ModelResult* mr = it == records.end() ? nullptr : model_of(it->second, m);
        if (mr != nullptr && !mr->sensitivity.is_null() && mr->sensitivity["derivatives"].contains(name)) {
          s = &mr->sensitivity;
          kdd = mr->k(d, d);
        }
        double best = 1e-9;  // an elasticity at or below this is rounding: the input does not move K
        json best_k = nullptr;
        for (std::size_t k = 0; k < n_inputs; ++k) {
          const json& dv = s != nullptr ? (*s)["derivatives"][name][k] : json(nullptr);
          if (dv.is_null() || kdd == 0.0) {
            e_d[k].push_back(nullptr);
            continue;
          }
          const double e = dv.get<double>() * (*s)["input_values"][k].get<double>() / kdd;
          e_d[k].push_back(e);
          if (std::abs(e) > best) best = std::abs(e), best_k = k;
        }
        dom.push_back(best_k);
        // sd relative to K at the spread's centres, where the first order is taken.
        const bool banded = s != nullptr && s->contains("first_order_sd") && (*s)["first_order_sd"].contains(name) &&
                            s->contains("first_order_centre") && (*s)["first_order_centre"].contains(name) &&
                            (*s)["first_order_centre"][name].get<double>() != 0.0;
        if (banded) {
          sd.push_back((*s)["first_order_sd"][name].get<double>() /
                       std::abs((*s)["first_order_centre"][name].get<double>()));
          has_sd = true;
        } else {
          sd.push_back(nullptr);
        }
      }
      elasticity.push_back(e_d);
      dominant.push_back(dom);
      relative_sd.push_back(sd);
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
    json entry = {{"inputs", symbols}, {"elasticity", elasticity}, {"dominant", dominant}, {"dominant_share", shares}};
    if (has_sd) {
      entry["relative_sd"] = relative_sd;
      entry["spread"] = first->value("spread", "");
    }
    out[m] = entry;
  }
  return out;
}

}  // namespace pkm::batch
