#pragma once
// The sensitivity of a case's stiffness at a pose for each model: the analytic models (exact
// closed-form derivatives) and the FE beam leg (the adjoint of its condensation), all in the
// convention of the case's [analytic] options (reference point, homogenisation, frame O).
#include <optional>
#include <ostream>
#include <vector>

#include "casefile/case_file.hpp"
#include "core/error.hpp"
#include "sensitivity/model_sensitivity.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::pipeline {

/// Which models to differentiate, and what the architecture's derivatives hold fixed.
struct SensitivityModels {
  bool paper = true;
  bool consistent = true;
  bool fe_beam = true;  ///< the case's [fe] beam options (theory, elements), whatever its discretisation
  sensitivity::PoseHold hold = sensitivity::PoseHold::coordinates;
  /// The reduced solid leg (links as superelements): every input (D and d with rigid faces), by
  /// the adjoint on the recovered solid fields (sensitivity/fe_solid_derivatives.hpp).
  bool fe_solid_reduced = false;
  /// The FE legs with joint solids (bonded, contact tangents) also differentiate their own inputs
  /// (ModelSensitivity::joint_inputs); off where only the case's inputs matter (a Monte Carlo
  /// sample).
  bool joint_inputs = true;
};

/// The inputs' values in the case: [physical], [fe] poisson_ratio and [mechanism].
[[nodiscard]] sensitivity::InputValues case_inputs(const casefile::CaseFile& c);

/// The case with the inputs' values replaced by `v` ([physical], [fe] poisson_ratio, [mechanism]).
[[nodiscard]] casefile::CaseFile case_with_inputs(casefile::CaseFile c, const sensitivity::InputValues& v);

/// The case with every uncertain input of `spec` at its centre: the case's inputs
/// (sensitivity::centred) and the joint solids' ([joints] keys).
[[nodiscard]] casefile::CaseFile case_at_centres(const casefile::CaseFile& c, const sensitivity::UncertaintySpec& spec);

/// Whether `e` is a Monte Carlo sample's own failure, skipped and counted: an unreachable pose, a
/// model that cannot be solved or a joint without a contact tangent (numerical), a body that
/// cannot be meshed at the sample's drawn dimensions (mesh::GmshError of kind input).
[[nodiscard]] bool is_sample_failure(const core::Error& e);

/// The case of a Monte Carlo sample: `c` with the sample's case inputs and joint-solid inputs
/// ([joints] keys); with `joints`, a representation that uses joint matrices, its joints formed
/// for the sample (sampled_joint_matrices) and given as matrices (case_with_joint_matrices).
/// Nothing when the sample's joints cannot be formed (is_sample_failure: a failed sample); throws
/// what forming them throws otherwise.
[[nodiscard]] std::optional<casefile::CaseFile> case_of_sample(const casefile::CaseFile& c,
                                                               const sensitivity::InputSample& v,
                                                               std::optional<mesh::JointRepresentation> joints);

/// Each chosen model's K, dK/dp and responses at `state` (solved from c.mechanism). The analytic models use the case's
/// [analytic] options for its own model and the same convention for the other (the consistent
/// counterpart, or the paper's default readings); the FE beam leg is condensed at the case's
/// reference point and homogenised as the case says. Throws what the models throw; the FE
/// model requires [analytic] units = "si".
[[nodiscard]] std::vector<sensitivity::ModelSensitivity> case_sensitivity(const casefile::CaseFile& c,
                                                                          const geometry::LegState& state,
                                                                          const SensitivityModels& which = {});

/// The bands of each chosen model: first order from the derivatives at the inputs' centres,
/// and Monte Carlo (spec.monte_carlo_samples evaluations of the model, seeded), each set of
/// inputs solving the pose again (the architecture may be uncertain): at q = state.coordinates,
/// or by the forward kinematics at state's strokes when which.hold is strokes. With `log`,
/// the Monte Carlo of the FE models reports its progress there. The reduced solid leg's samples
/// reuse its superelements. A leg that condenses solids for every sample (the reduced solid leg
/// when an uncertain input changes its link bodies, sensitivity::changes_link_bodies: E, nu, D,
/// d, the link lengths; a leg whose joints are the joint solids under a spread of their inputs)
/// draws the first spec.solid_monte_carlo_samples samples, each condensing its bodies anew
/// (0: the first order only).
[[nodiscard]] std::vector<sensitivity::ModelUncertainty> case_uncertainty(const casefile::CaseFile& c,
                                                                          const geometry::LegState& state,
                                                                          const SensitivityModels& which,
                                                                          const sensitivity::UncertaintySpec& spec,
                                                                          std::ostream* log = nullptr);

}  // namespace pkm::pipeline
