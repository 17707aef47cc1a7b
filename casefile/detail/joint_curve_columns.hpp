#pragma once
// The columns of a load-deflection curve in the joint stiffness file, shared by its writer and
// its reader (casefile/joint_stiffness_file*.cpp).
#include <cstddef>
#include <vector>

#include "fem/contact/load_step.hpp"

namespace pkm::casefile::detail {

// A curve's columns in [contact.<joint>_<direction>], in the file's order: each key and the
// member of the point it holds (counts are written as integers).
struct CurveColumn {
  const char* key;
  double fem::LoadDeflectionPoint::*number = nullptr;
  std::size_t fem::LoadDeflectionPoint::*count = nullptr;
  int fem::LoadDeflectionPoint::*small_count = nullptr;
};
inline const std::vector<CurveColumn>& curve_columns() {
  static const std::vector<CurveColumn> columns{{"load_n", &fem::LoadDeflectionPoint::load_n},
                                                {"deflection_m", &fem::LoadDeflectionPoint::deflection_m},
                                                {"secant_n_per_m", &fem::LoadDeflectionPoint::secant_n_per_m},
                                                {"tangent_n_per_m", &fem::LoadDeflectionPoint::tangent_n_per_m},
                                                {"active_nodes", nullptr, &fem::LoadDeflectionPoint::active_nodes},
                                                {"iterations", nullptr, nullptr, &fem::LoadDeflectionPoint::iterations},
                                                {"max_penetration_m", &fem::LoadDeflectionPoint::max_penetration_m}};
  return columns;
}

}  // namespace pkm::casefile::detail
