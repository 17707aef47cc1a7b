#include "postproc/report_extrapolation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/text_escape.hpp"
#include "postproc/html_cell.hpp"

namespace pkm::postproc {

using nlohmann::json;

namespace {

json six_arrays() {
  json a = json::array();
  for (int k = 0; k < 6; ++k) a.push_back(json::array());
  return a;
}

}  // namespace

json extrapolation_summary(const json& poses, const std::map<std::string, json>& records, const std::string& model) {
  json out = {{"model", model}};
  json order = six_arrays(), error = six_arrays(), change = six_arrays();
  std::array<std::vector<double>, 6> orders;
  std::array<double, 6> error_max{}, error_sum{}, change_max{}, change_sum{};
  std::array<std::size_t, 6> monotone{}, extrapolated{};
  std::array<json, 6> where;
  long long significant = 0, entries = 0;
  std::size_t n = 0;
  for (const auto& p : poses) {
    const auto it = records.find(p.at("key").get<std::string>());
    const json* b = nullptr;
    if (it != records.end() && it->second.contains("models") && it->second["models"].contains(model)) {
      const json& m = it->second["models"][model];
      if (m.contains("richardson")) b = &m["richardson"];
    }
    if (b == nullptr) {
      for (std::size_t k = 0; k < 6; ++k) order[k].push_back(nullptr), error[k].push_back(nullptr);
      for (std::size_t k = 0; k < 6; ++k) change[k].push_back(nullptr);
      continue;
    }
    if (n++ == 0) {
      out["ratio"] = b->at("ratio");
      out["element_sizes_m"] = b->at("element_sizes_m");
      out["order_band"] = b->at("order_band");
    }
    significant += b->at("significant_entries").get<long long>();
    entries += b->at("extrapolated_entries").get<long long>();
    for (std::size_t k = 0; k < 6; ++k) {
      // The change between the two finest meshes, whether or not the three are asymptotic.
      const double fine = b->at("eigenvalues")[2][k].get<double>();
      const double c = std::abs(fine - b->at("eigenvalues")[1][k].get<double>()) / std::abs(fine);
      change[k].push_back(c);
      change_max[k] = std::max(change_max[k], c);
      change_sum[k] += c;
      const json& o = b->at("eigenvalue_orders")[k];
      if (o.is_null()) {
        order[k].push_back(nullptr), error[k].push_back(nullptr);
        continue;
      }
      ++monotone[k];
      order[k].push_back(o);
      if (!b->at("eigenvalue_extrapolated")[k].get<bool>()) {
        error[k].push_back(nullptr);
        continue;
      }
      ++extrapolated[k];
      orders[k].push_back(o.get<double>());
      const double star = b->at("extrapolated_eigenvalues")[k].get<double>();
      const double e = std::abs(fine - star) / std::abs(star);
      error[k].push_back(e);
      error_sum[k] += e;
      if (e >= error_max[k]) error_max[k] = e, where[k] = p.at("index");
    }
  }
  if (n == 0) return nullptr;
  out["poses"] = n;
  out["entries"] = {{"significant", significant}, {"extrapolated", entries}};
  json per = json::array();
  for (std::size_t k = 0; k < 6; ++k) {
    json e = {{"monotone", monotone[k]},
              {"extrapolated", extrapolated[k]},
              {"finest_change_max", change_max[k]},
              {"finest_change_mean", change_sum[k] / static_cast<double>(n)}};
    if (extrapolated[k] > 0) {
      auto& o = orders[k];
      std::sort(o.begin(), o.end());
      const std::size_t m = o.size();
      e["order_min"] = o.front();
      e["order_max"] = o.back();
      e["order_median"] = m % 2 == 1 ? o[m / 2] : 0.5 * (o[m / 2 - 1] + o[m / 2]);
      e["error_max"] = error_max[k];
      e["error_mean"] = error_sum[k] / static_cast<double>(extrapolated[k]);
      e["where_index"] = where[k];
    }
    per.push_back(e);
  }
  out["eigenvalues"] = per;
  out["order"] = order;
  out["error"] = error;
  out["finest_change"] = change;
  return out;
}

namespace {

// One table row per eigenvalue; `worst` and `change_worst` (with their eigenvalue) the largest
// estimated error (-1 when none was extrapolated) and finest change over the six.
std::string extrapolation_rows(const json& s, double& worst, std::size_t& worst_k, double& change_worst,
                               std::size_t& change_k) {
  std::string rows;
  worst = -1.0, change_worst = -1.0, worst_k = 0, change_k = 0;
  for (std::size_t k = 0; k < 6; ++k) {
    const json& e = s.at("eigenvalues")[k];
    const double change = e.at("finest_change_max").get<double>();
    if (change > change_worst) change_worst = change, change_k = k;
    rows += fmt::format("<tr><th>&lambda;{}</th>", k + 1) + html_value_cell(change, "{:.2e}") +
            fmt::format("<td>{}</td><td>{}</td>", e.at("monotone").get<std::size_t>(),
                        e.at("extrapolated").get<std::size_t>());
    if (e.contains("order_min")) {
      rows += html_value_cell(e["order_min"].get<double>(), "{:.2f}") +
              html_value_cell(e["order_median"].get<double>(), "{:.2f}") +
              html_value_cell(e["order_max"].get<double>(), "{:.2f}") +
              html_value_cell(e["error_max"].get<double>(), "{:.2e}") +
              html_value_cell(e["error_mean"].get<double>(), "{:.2e}") +
              fmt::format("<td>{}</td>", e["where_index"].get<long long>());
      if (e["error_max"].get<double>() > worst) worst = e["error_max"].get<double>(), worst_k = k;
    } else {
      rows += "<td>–</td><td>–</td><td>–</td><td>–</td><td>–</td><td>–</td>";
    }
    rows += "</tr>\n";
  }
  return rows;
}

}  // namespace

std::string extrapolation_html(const std::string& set_name, const json& s) {
  const std::string model = core::html_escape(s.at("model").get<std::string>());
  const auto& h = s.at("element_sizes_m");
  const auto& band = s.at("order_band");
  double worst = 0.0, change_worst = 0.0;
  std::size_t worst_k = 0, change_k = 0;
  const std::string rows = extrapolation_rows(s, worst, worst_k, change_worst, change_k);
  std::string words = fmt::format("Between the two finest meshes the eigenvalues move by at most {:.2e} (&lambda;{}). ",
                                  change_worst, change_k + 1);
  if (worst < 0.0) {
    words += fmt::format(
        "No eigenvalue's observed order fell in the band [{:g}, {:g}] at any pose: the three meshes are not in the "
        "asymptotic range (the orders say how far from it), nothing is extrapolated, and the finest mesh's values "
        "stand.",
        band[0].get<double>(), band[1].get<double>());
  } else {
    words += fmt::format(
        "Where extrapolated, the finest mesh's eigenvalues are within {:.2e} of the extrapolated ones (the largest "
        "estimated error is that of &lambda;{}).",
        worst, worst_k + 1);
  }
  return fmt::format(
      "<p data-extrapolation=\"{}\">{} is the reduced solid leg on three meshes, element sizes {:.3g}, {:.3g} and "
      "{:.3g} mm (ratio {:g}), Richardson-extrapolated at each of the {} poses: each eigenvalue with its own observed "
      "order p = ln((f1 &minus; f2)/(f2 &minus; f3))/ln r, extrapolated only when the three values are monotone with "
      "p in the order band [{:g}, {:g}] (docs/superelements.md), and {} of {} significant entries of K over the set. "
      "{} The finest change is |&lambda;<sub>fine</sub> &minus; &lambda;<sub>medium</sub>|/|&lambda;<sub>fine</sub>|, "
      "the estimated error of the finest mesh |&lambda;<sub>fine</sub> &minus; &lambda;*|/|&lambda;*|.</p>\n"
      "<table class=\"stats\" data-set=\"{}\" data-extrapolation-table=\"{}\"><caption>Richardson extrapolation of "
      "{}</caption><tr><th></th><th>finest change max</th><th>monotone poses</th><th>extrapolated poses</th>"
      "<th>order min</th><th>order median</th><th>order max</th><th>error max</th><th>error mean</th><th>pose of the "
      "max</th></tr>\n{}</table>\n",
      model, model, h[0].get<double>() * 1e3, h[1].get<double>() * 1e3, h[2].get<double>() * 1e3,
      s.at("ratio").get<double>(), s.at("poses").get<std::size_t>(), band[0].get<double>(), band[1].get<double>(),
      s.at("entries").at("extrapolated").get<long long>(), s.at("entries").at("significant").get<long long>(), words,
      core::html_escape(set_name), model, model, rows);
}

}  // namespace pkm::postproc
