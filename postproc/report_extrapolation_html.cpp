#include "postproc/report_extrapolation_html.hpp"

#include <fmt/format.h>

#include "core/text_escape.hpp"
#include "postproc/html_cell.hpp"

namespace pkm::postproc {

using nlohmann::json;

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
