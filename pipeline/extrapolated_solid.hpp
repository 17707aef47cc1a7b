#pragma once
// The reduced solid leg (FeDiscretisation::solid_reduced) on three tet10 meshes whose element
// sizes are h r^2, h r and h (h the case's [fe] element_size_mm, r the ratio), and the
// Richardson extrapolation of its 6x6 stiffness (fem/richardson_stiffness.hpp): the solid
// leg's stiffness with the links' discretisation error removed, and the observed orders that
// say whether the three meshes are in the asymptotic range. The joints (springs or their own
// superelements) are not refined: only the links' meshes change between the levels.
#include <array>
#include <cstdint>
#include <vector>

#include "analytic/stiffness_model.hpp"
#include "casefile/case_file.hpp"
#include "fem/richardson_stiffness.hpp"
#include "geometry/pose.hpp"

namespace pkm::pipeline {

struct ExtrapolatedSolidLeg {
  double ratio = 0.0;
  fem::OrderBand band;                      ///< the observed orders accepted as asymptotic
  std::array<double, 3> element_sizes_m{};  ///< coarse to fine; the finest is [fe]'s
  std::array<std::int64_t, 3> dofs{};       ///< of the reduced legs (what each pose solves)
  fem::ExtrapolatedStiffness stiffness;     ///< in `convention` (reference point, homogenisation), frame O
};

/// The element sizes h r^2, h r, h.
[[nodiscard]] std::array<double, 3> extrapolation_element_sizes(double finest_m, double ratio);

/// Throws casefile::CaseError naming `case_path` unless `fe` is a tet10 solid (a hex20 tube's
/// mesh is set by integer divisions, which cannot be refined by a constant ratio).
void require_extrapolatable(const casefile::FeSpec& fe, const std::string& case_path);

/// The link superelements of the three levels, for every link of `configurations`, built (or read
/// from the superelement cache) now: the links do not change with the pose, so a batch calls
/// this once, before its first pose, and a level Gmsh cannot mesh is the case's error then
/// (CaseError as evaluate_extrapolated_solid_reduced throws) rather than every pose's.
void prepare_extrapolation_levels(const casefile::CaseFile& c, const casefile::FeSpec& fe, double ratio,
                                  const std::vector<geometry::Configuration>& configurations);

/// `fe`'s solid settings at the three sizes, each level's reduced leg at `state` condensed at
/// `convention`'s reference point and homogenised as `convention` says, then extrapolated with
/// the observed orders in `band`. A level Gmsh cannot mesh is the case's error (CaseError naming
/// the level's size, [fe] element_size_mm and the ratio).
[[nodiscard]] ExtrapolatedSolidLeg evaluate_extrapolated_solid_reduced(const casefile::CaseFile& c,
                                                                       const casefile::FeSpec& fe,
                                                                       const geometry::LegState& state,
                                                                       const analytic::StiffnessMatrix& convention,
                                                                       double ratio, fem::OrderBand band);

}  // namespace pkm::pipeline
