#include "fem/convergence_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fem/error.hpp"

namespace pkm::fem {

void ConvergenceTable::add(double h, std::int64_t dofs, double error) {
  if (!(error >= 0.0) || dofs <= 0) {
    throw InputError(fmt::format("ConvergenceTable::add: need error >= 0 and dofs > 0, got {} and {}", error, dofs));
  }
  rows_.push_back({h, dofs, error});
}

double ConvergenceTable::size(const Row& r) const {
  return r.h > 0.0 ? r.h : std::pow(static_cast<double>(r.dofs), -1.0 / dim_);
}

std::vector<double> ConvergenceTable::rates() const {
  std::vector<double> out;
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    out.push_back(std::log(rows_[i - 1].error / rows_[i].error) / std::log(size(rows_[i - 1]) / size(rows_[i])));
  }
  return out;
}

double ConvergenceTable::fitted_rate() const {
  const auto n = static_cast<double>(rows_.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Row& r : rows_) {
    const double x = std::log(size(r));
    const double y = std::log(r.error);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::string ConvergenceTable::str() const {
  std::string s = fmt::format("{:>12} {:>10} {:>14} {:>7}   ({})\n", "h", "DOFs", "error", "rate", quantity_);
  const std::vector<double> r = rates();
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    s += fmt::format("{:>12.4e} {:>10} {:>14.6e} {:>7}\n", size(rows_[i]), rows_[i].dofs, rows_[i].error,
                     i == 0 ? std::string("-") : fmt::format("{:.2f}", r[i - 1]));
  }
  return s;
}

}  // namespace pkm::fem
