#pragma once
// The paper's printed values (data/paper/tian2019-printed-values.toml, the project's copy), read with toml++ here,
// independently of the library's reader, for the tests.
#include <toml++/toml.h>

#include <string>

#include "analytic/printed_matrix.hpp"

namespace pkm::analytic::testing {

inline PrintedMatrix printed(const std::string& name) {
  const auto root = toml::parse_file(std::string(PKM_PRINTED_VALUES));
  PrintedMatrix m;
  m.name = name;
  m.scale = root[name]["scale"].value<double>().value();
  m.decimals = 4;
  const auto& rows = *root[name]["rows"].as_array();
  for (int i = 0; i < 6; ++i) {
    const auto& row = *rows[static_cast<std::size_t>(i)].as_array();
    for (int j = 0; j < 6; ++j) m.values(i, j) = row[static_cast<std::size_t>(j)].value<double>().value() * m.scale;
  }
  return m;
}

inline double table2(const char* key) {
  const auto root = toml::parse_file(std::string(PKM_PRINTED_VALUES));
  return root["table2_physical"][key].value<double>().value();
}

}  // namespace pkm::analytic::testing
