#pragma once
// A convergence table (after deal.II's ConvergenceTable): rows of (mesh size h, number of
// DOFs, error), the observed rates between consecutive rows, and a printable table.
// The observed rate between rows i-1 and i is log(e_{i-1}/e_i) / log(h_{i-1}/h_i); with
// DOFs only (h = 0), h is taken as N^(-1/dim).
#include <cstdint>
#include <string>
#include <vector>

namespace pkm::fem {

class ConvergenceTable {
 public:
  struct Row {
    double h;
    std::int64_t dofs;
    double error;
  };
  /// `dim` is the spatial dimension used to turn DOF counts into a size (h ~ N^(-1/dim)).
  explicit ConvergenceTable(std::string quantity, int dim = 3) : quantity_(std::move(quantity)), dim_(dim) {}
  /// Adds a row; h <= 0 means "use the DOF count". Throws InputError for error < 0 or dofs <= 0.
  void add(double h, std::int64_t dofs, double error);
  [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }
  /// Observed rates, one per row after the first.
  [[nodiscard]] std::vector<double> rates() const;
  /// Least-squares slope of log(error) against log(h) over all rows.
  [[nodiscard]] double fitted_rate() const;
  /// Fixed-width text table (h, DOFs, error, rate).
  [[nodiscard]] std::string str() const;

 private:
  [[nodiscard]] double size(const Row& r) const;
  std::string quantity_;
  int dim_;
  std::vector<Row> rows_;
};

}  // namespace pkm::fem
