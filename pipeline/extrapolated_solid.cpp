#include "pipeline/extrapolated_solid.hpp"

#include <fmt/format.h>

#include "casefile/case_error.hpp"
#include "geometry/leg_parameters.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/link_body.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {

std::array<double, 3> extrapolation_element_sizes(double finest_m, double ratio) {
  return {finest_m * ratio * ratio, finest_m * ratio, finest_m};
}

void require_extrapolatable(const casefile::FeSpec& fe, const std::string& case_path) {
  if (fe.solid.element != fem::SolidType::Tet10) {
    throw casefile::CaseError(fmt::format(
        "{}: [fe] solid_element = \"hex20\": fe_solid_reduced_extrapolated refines the links' meshes by a constant "
        "ratio, which a hex20 tube (set by integer radial and circumferential divisions) cannot be; use tet10",
        case_path));
  }
}

namespace {

casefile::CaseError unmeshable_level(const casefile::CaseFile& c, const casefile::FeSpec& fe, double ratio,
                                     const std::array<double, 3>& sizes_m, std::size_t level,
                                     const mesh::GmshError& e) {
  // The coarse levels are the likely ones: h r^2 may exceed what the tube's wall can take.
  return casefile::CaseError(fmt::format(
      "{}: fe_solid_reduced_extrapolated: the links cannot be meshed at the element size {:.4g} mm (level {} of 3, "
      "h r^{} with [fe] element_size_mm = {:g} and [study] extrapolation_ratio = {:g}): {}; choose a smaller "
      "element size or ratio",
      c.path, sizes_m[level] * 1e3, level + 1, 2 - level, fe.solid.element_size_m * 1e3, ratio, e.what()));
}

}  // namespace

void prepare_extrapolation_levels(const casefile::CaseFile& c, const casefile::FeSpec& fe, double ratio,
                                  const std::vector<geometry::Configuration>& configurations) {
  require_extrapolatable(fe, c.path);
  // What evaluate_fe builds each level's reduced leg from (leg_evaluation.cpp).
  mesh::LegFeProperties props = fe_properties(c);
  props.poisson_ratio = fe.poisson_ratio;
  const auto sizes = extrapolation_element_sizes(fe.solid.element_size_m, ratio);
  for (std::size_t l = 0; l < 3; ++l) {
    mesh::LegSolidOptions o = fe.solid;
    o.element_size_m = sizes[l];
    o.joint_springs = fe.joint_springs;
    for (const auto configuration : configurations) {
      for (int limb = 0; limb < 3; ++limb) {
        const double length_m = geometry::link_length_m(c.mechanism, configuration, limb);
        try {
          (void)superelement_cache().link(mesh::link_body(length_m, props, o));
        } catch (const mesh::GmshError& e) {
          throw unmeshable_level(c, fe, ratio, sizes, l, e);
        }
      }
    }
  }
}

ExtrapolatedSolidLeg evaluate_extrapolated_solid_reduced(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                                         const geometry::LegState& state,
                                                         const analytic::StiffnessMatrix& convention, double ratio,
                                                         fem::OrderBand band) {
  require_extrapolatable(fe, c.path);
  ExtrapolatedSolidLeg out;
  out.ratio = ratio;
  out.band = band;
  out.element_sizes_m = extrapolation_element_sizes(fe.solid.element_size_m, ratio);
  std::array<core::Matrix6, 3> levels;
  for (std::size_t l = 0; l < 3; ++l) {
    casefile::FeSpec level = fe;
    level.discretisation = casefile::FeDiscretisation::solid_reduced;
    level.solid.element_size_m = out.element_sizes_m[l];
    std::unique_ptr<FeEvaluation> ev;
    try {
      ev = evaluate_fe(c, level, state, convention);
    } catch (const mesh::GmshError& e) {
      throw unmeshable_level(c, fe, ratio, out.element_sizes_m, l, e);
    }
    out.dofs[l] = static_cast<std::int64_t>(ev->analysis->dofs().size());
    levels[l] = ev->stiffness.k;
  }
  out.stiffness = fem::extrapolate_stiffness(levels, ratio, band);
  return out;
}

}  // namespace pkm::pipeline
