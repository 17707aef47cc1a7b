// One set's summary of the Richardson-extrapolated solid leg in the batch report
// (postproc/detail/report_sections.hpp), in plain words and a table per eigenvalue.
#include <fmt/format.h>

#include "postproc/detail/report_sections.hpp"

namespace pkm::postproc::detail {

using nlohmann::json;

namespace {

// The largest estimated error of the finest mesh (-1 when no eigenvalue was extrapolated) and
// the largest finest change over the six eigenvalues, each with its eigenvalue.
struct Worst {
  double error = -1.0, change = -1.0;
  std::size_t error_k = 0, change_k = 0;
};

DocTable extrapolation_table(const std::string& set_name, const std::string& model, const json& s, Worst& w) {
  DocTable t{{{"", "", false},
              {"finest change max", "", true},
              {"monotone poses", "", true},
              {"extrapolated poses", "", true},
              {"order min", "", true},
              {"order median", "", true},
              {"order max", "", true},
              {"error max", "", true},
              {"error mean", "", true},
              {"pose of the max", "", true}},
             {},
             {}};
  t.caption = fmt::format("Richardson extrapolation of {}", model);
  t.row_headers = true;
  t.attributes = {{"data-set", set_name}, {"data-extrapolation-table", model}};
  for (std::size_t k = 0; k < 6; ++k) {
    const json& e = s.at("eigenvalues")[k];
    const double change = e.at("finest_change_max").get<double>();
    if (change > w.change) w.change = change, w.change_k = k;
    ValueRow row;
    row.text(fmt::format("λ{}", k + 1)).number(change, "{:.2e}");
    row.text(fmt::format("{}", e.at("monotone").get<std::size_t>()));
    row.text(fmt::format("{}", e.at("extrapolated").get<std::size_t>()));
    if (e.contains("order_min")) {
      row.number(e["order_min"].get<double>(), "{:.2f}")
          .number(e["order_median"].get<double>(), "{:.2f}")
          .number(e["order_max"].get<double>(), "{:.2f}")
          .number(e["error_max"].get<double>(), "{:.2e}")
          .number(e["error_mean"].get<double>(), "{:.2e}")
          .text(fmt::format("{}", e["where_index"].get<long long>()));
      if (e["error_max"].get<double>() > w.error) w.error = e["error_max"].get<double>(), w.error_k = k;
    } else {
      for (int i = 0; i < 6; ++i) row.text("–");
    }
    add_row(t, std::move(row));
  }
  return t;
}

}  // namespace

void append_extrapolation(Document& d, const std::string& set_name, const json& s) {
  const std::string model = s.at("model").get<std::string>();
  const auto& h = s.at("element_sizes_m");
  const auto& band = s.at("order_band");
  Worst w;
  DocTable table = extrapolation_table(set_name, model, s, w);
  std::string words = fmt::format("Between the two finest meshes the eigenvalues move by at most {:.2e} (λ{}). ",
                                  w.change, w.change_k + 1);
  if (w.error < 0.0) {
    words += fmt::format(
        "No eigenvalue's observed order fell in the band [{:g}, {:g}] at any pose: the three meshes are not in the "
        "asymptotic range (the orders say how far from it), nothing is extrapolated, and the finest mesh's values "
        "stand.",
        band[0].get<double>(), band[1].get<double>());
  } else {
    words += fmt::format(
        "Where extrapolated, the finest mesh's eigenvalues are within {:.2e} of the extrapolated ones (the largest "
        "estimated error is that of λ{}).",
        w.error, w.error_k + 1);
  }
  d.paragraph({plain(fmt::format(
      "{0} is the reduced solid leg on three meshes, element sizes {1:.3g}, {2:.3g} and {3:.3g} mm (ratio {4:g}), "
      "Richardson-extrapolated at each of the {5} poses: each eigenvalue with its own observed order p = ln((f1 − "
      "f2)/(f2 − f3))/ln r, extrapolated only when the three values are monotone with p in the order band [{6:g}, "
      "{7:g}] (docs/superelements.md), and {8} of {9} significant entries of K over the set. {10} The finest change "
      "is |λ(fine) − λ(medium)|/|λ(fine)|, the estimated error of the finest mesh |λ(fine) − λ*|/|λ*|.",
      model, h[0].get<double>() * 1e3, h[1].get<double>() * 1e3, h[2].get<double>() * 1e3, s.at("ratio").get<double>(),
      s.at("poses").get<std::size_t>(), band[0].get<double>(), band[1].get<double>(),
      s.at("entries").at("extrapolated").get<long long>(), s.at("entries").at("significant").get<long long>(),
      words))});
  d.table(std::move(table));
}

}  // namespace pkm::postproc::detail
