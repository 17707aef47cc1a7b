#pragma once
// Uncertain inputs and the propagation of their spread to the stiffness responses
// (docs/sensitivity.md, "Uncertainty"):
//   first order:  R ~ R(c) + sum_p dR/dp (p - c_p) about the inputs' centres c, so
//                 sd(R) = sqrt(sum_p (dR/dp)^2 var(p)) (independent inputs) and, for intervals,
//                 the linear worst case R(c) -/+ sum_p |dR/dp| (hi_p - lo_p)/2;
//   Monte Carlo:  seeded samples of every uncertain input (mt19937_64), the model evaluated at
//                 each: mean, standard deviation, the 2.5 and 97.5 percentiles, min and max.
// The first order is exact for a response linear in the inputs and drifts from the Monte Carlo
// as the spread grows: the joint springs enter K through 1/(... + 1/Ksp + 1/Krp).
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sensitivity/inputs.hpp"
#include "sensitivity/responses.hpp"

namespace pkm::sensitivity {

enum class Distribution {
  interval,  ///< uniform on [a, b]
  normal,    ///< mean a, standard deviation b
};

/// An uncertain input: one of the case's inputs (Input), or, with `joint` >= 0, an input of the
/// joint solids (joint_solid_input_table()[joint]), which only the FE legs whose joints are the
/// joint solids' matrices use (their derivatives: sensitivity/joint_solid_derivatives.hpp).
struct UncertainInput {
  Input input = Input::s_joint_stiffness;  ///< a case input (when joint < 0)
  Distribution distribution = Distribution::interval;
  double a = 0.0, b = 0.0;  ///< SI: [lower, upper] or (mean, standard deviation)
  std::string where;        ///< the case key that gave it, for messages
  int joint = -1;           ///< >= 0: the joint-solid input of that index instead of `input`
  [[nodiscard]] double centre() const noexcept;
  [[nodiscard]] double standard_deviation() const noexcept;
  [[nodiscard]] bool is_joint() const noexcept { return joint >= 0; }
  [[nodiscard]] std::string_view key() const noexcept;  ///< the case key
  [[nodiscard]] std::string_view symbol() const noexcept;
  [[nodiscard]] std::string_view si_unit() const noexcept;
};

struct UncertaintySpec {
  std::vector<UncertainInput> inputs;
  int monte_carlo_samples = 0;  ///< 0: first order only
  /// The Monte Carlo samples of the legs whose solids the spread changes (a joint-solid input
  /// uncertain; for the reduced solid leg, an input that changes its link bodies): the first
  /// min(this, monte_carlo_samples) of the samples every model draws, each of which condenses
  /// those solids anew. 0: those legs have the first order only.
  int solid_monte_carlo_samples = 0;
  std::uint64_t seed = 20261220;
};

/// Whether some uncertain input of `spec` is a joint solid's (UncertainInput::is_joint).
[[nodiscard]] bool spreads_joint_solids(const UncertaintySpec& spec) noexcept;
/// Whether some uncertain case input of `spec` changes the reduced solid leg's link bodies
/// (changes_link_bodies).
[[nodiscard]] bool spreads_link_bodies(const UncertaintySpec& spec) noexcept;

/// Throws core::Error (input) naming `where` and the values: a number that is not finite, an
/// interval with lower > upper,
/// a negative standard deviation, a value outside the input's domain (a stiffness, length or
/// modulus that is not positive; nu outside (-1, 0.5)), or a normal distribution whose mass
/// below the lowest allowed value exceeds 1e-9 (mean - 6 sd at or below it), and an input
/// given twice.
void validate(const UncertaintySpec& spec);

/// `base` with every uncertain case input at its centre (the joint-solid inputs are the case's
/// [joints] keys: pipeline::case_at_centres sets them).
[[nodiscard]] InputValues centred(const InputValues& base, const UncertaintySpec& spec);

struct ResponseBand {
  std::string name;
  std::string unit;
  double centre = 0.0;          ///< R at the inputs' centres
  double first_order_sd = 0.0;  ///< sqrt(sum (dR/dp)^2 var p)
  double linear_low = 0.0;      ///< R(c) - sum |dR/dp| half-width (intervals; 3 sd for normals)
  double linear_high = 0.0;
  int samples = 0;  ///< Monte Carlo samples (0: none)
  double mc_mean = 0.0, mc_sd = 0.0, mc_p025 = 0.0, mc_p975 = 0.0, mc_min = 0.0, mc_max = 0.0;
};

/// One model's response bands under the uncertain inputs.
struct ModelUncertainty {
  std::string model;
  std::vector<ResponseBand> bands;
  int drawn_samples = 0;   ///< the Monte Carlo samples drawn for this model (0: first order only)
  int failed_samples = 0;  ///< of them, those skipped (the model failed there)
};

/// The first-order bands of the responses evaluated (with derivatives) at the centres. A
/// joint-solid input enters through Response::joint_derivative; a response without them (a
/// model the joint solids do not enter) has a derivative of exactly zero there.
[[nodiscard]] std::vector<ResponseBand> first_order_bands(const std::vector<Response>& at_centre,
                                                          const UncertaintySpec& spec);

/// Whether some uncertain input of `spec` enters some differentiable response: a derivative that
/// is not exactly zero (an input a model does not use has exactly zero derivatives). A model the
/// spread does not move would draw the same model at every Monte Carlo sample.
[[nodiscard]] bool spread_moves(const std::vector<Response>& responses, const UncertaintySpec& spec);

/// One Monte Carlo sample: the case inputs, and the joint-solid inputs' values (their index in
/// joint_solid_input_table(), the value in SI) in the order of the spec.
struct InputSample {
  InputValues inputs;
  std::vector<std::pair<std::size_t, double>> joint_values;
};

/// The spec.monte_carlo_samples seeded samples of the uncertain inputs about `centre` that
/// add_monte_carlo draws, given to `use` one at a time: every uncertain input drawn for every
/// sample, in the spec's order (a joint-solid input too), so that n samples are the first n of
/// any larger count.
void for_each_sample(const UncertaintySpec& spec, const InputValues& centre,
                     const std::function<void(const InputSample&)>& use);
/// The same samples, all of them at once.
[[nodiscard]] std::vector<InputSample> draw_samples(const UncertaintySpec& spec, const InputValues& centre);

/// Monte Carlo: spec.monte_carlo_samples evaluations of `model` (response values by name) at
/// the samples of for_each_sample, filled into `bands` by name: models and counts share their
/// samples, whether or not a model uses every input. A response missing from a sample (an entry that dropped below
/// significance) is skipped there; a sample for which `model` returns no response at all (it
/// failed there: an unreachable pose, a singular model) or a value that is not finite is skipped
/// and counted. Returns the number of such failed samples.
int add_monte_carlo(std::vector<ResponseBand>& bands, const UncertaintySpec& spec, const InputValues& centre,
                    const std::function<std::vector<Response>(const InputSample&)>& model);

}  // namespace pkm::sensitivity
