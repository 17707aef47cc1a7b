#pragma once
// Text and JSON of an analytic 6x6 stiffness: the matrix with its reference point, frame,
// homogenisation and units, the indices of Section 4, the per-limb springs and shares.
#include <nlohmann/json.hpp>
#include <string>

#include "analytic/fit.hpp"
#include "analytic/indices.hpp"
#include "analytic/stiffness_model.hpp"
#include "analytic/subworkspace.hpp"
#include "postproc/matrix_json.hpp"

namespace pkm::postproc {

/// The convention lines alone: model, reference point, frame O, order, homogenisation, units.
[[nodiscard]] std::string stiffness_convention_text(const analytic::StiffnessMatrix& k,
                                                    const analytic::ModelOptions& options);

/// Convention block: reference point (name and position), frame O, order, homogenisation, units.
[[nodiscard]] std::string stiffness_text(const analytic::StiffnessResult& r, const analytic::StiffnessIndices& ix,
                                         const analytic::ModelOptions& options);
[[nodiscard]] nlohmann::json stiffness_json(const analytic::StiffnessResult& r, const analytic::StiffnessIndices& ix,
                                            const analytic::ModelOptions& options);

/// The fit: target, fitted pose, strokes and D0, model vs printed entry by entry
/// (normalised residuals in half units of the last printed digit).
[[nodiscard]] std::string fit_text(const analytic::FitResult& f, const analytic::PrintedMatrix& target,
                                   const analytic::PrintedComparison& stated,
                                   const geometry::PoseCoordinates& stated_pose);
[[nodiscard]] nlohmann::json fit_json(const analytic::FitResult& f, const analytic::PrintedMatrix& target,
                                      const analytic::PrintedComparison& stated,
                                      const geometry::PoseCoordinates& stated_pose);

/// The claims of Section 4.2 as text and JSON.
[[nodiscard]] std::string claims_text(const std::vector<analytic::ClaimCheck>& claims);
[[nodiscard]] nlohmann::json claims_json(const std::vector<analytic::ClaimCheck>& claims);

/// Writes the sweep as CSV (atomically): i1,i2,q1,q2,q3,feasible,kx..kw; the header names
/// the coordinates with units and the stiffness convention in a leading comment line.
void write_sweep_csv(const std::string& path, geometry::Configuration c, const analytic::ModelOptions& options,
                     const std::vector<analytic::SweepPoint>& points);

}  // namespace pkm::postproc
