#include "casefile/printed_values.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include "casefile/case_error.hpp"

namespace pkm::casefile {

analytic::PrintedMatrix read_printed_matrix(const std::string& path, const std::string& name, int decimals) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}: {}", path, e.source().begin.line, e.description()));
  }
  const toml::table* t = root[name].as_table();
  if (t == nullptr) throw CaseError(fmt::format("{}: no table [{}]", path, name));
  analytic::PrintedMatrix m;
  m.name = name;
  m.decimals = decimals;
  const auto scale = (*t)["scale"].value<double>();
  if (!scale || !(*scale > 0.0)) throw CaseError(fmt::format("{}: [{}] scale must be a positive number", path, name));
  m.scale = *scale;
  const toml::array* rows = (*t)["rows"].as_array();
  if (rows == nullptr || rows->size() != 6) throw CaseError(fmt::format("{}: [{}] rows must be 6 arrays", path, name));
  for (std::size_t i = 0; i < 6; ++i) {
    const toml::array* row = (*rows)[i].as_array();
    if (row == nullptr || row->size() != 6) {
      throw CaseError(fmt::format("{}: [{}] row {} must be an array of 6 numbers", path, name, i + 1));
    }
    for (std::size_t j = 0; j < 6; ++j) {
      const auto v = (*row)[j].value<double>();
      if (!v) throw CaseError(fmt::format("{}: [{}] entry ({}, {}) is not a number", path, name, i + 1, j + 1));
      m.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = *v * m.scale;
    }
  }
  return m;
}

}  // namespace pkm::casefile
