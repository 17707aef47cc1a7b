// The typed sensitivity and Richardson blocks of a record: what the writer keeps, the
// first-order sd against its closed form, the JSON round trip, and each defect named by its
// path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "batch/record_extrapolation.hpp"
#include "batch/record_sensitivity.hpp"
#include "core/error.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::batch {
namespace {

using nlohmann::json;

sensitivity::Response response(const std::string& name, double value, bool differentiable) {
  sensitivity::Response r;
  r.name = name;
  r.unit = "N/m";
  r.value = value;
  r.differentiable = differentiable;
  for (std::size_t u = 0; u < sensitivity::kInputCount; ++u) r.derivative[u] = 1.0 + static_cast<double>(u);
  return r;
}

// The message of the core::Error the reader throws for `j`, or "" when it reads.
template <class Read>
std::string refusal(Read read, const json& j) {
  try {
    (void)read(j, "models.m.block");
  } catch (const core::Error& e) {
    EXPECT_EQ(e.kind(), core::ErrorKind::io);
    return e.what();
  }
  return {};
}

TEST(SensitivityRecord, KeepsTheRecordedResponsesAndGivesTheFirstOrderSdOfAUniformInput) {
  const sensitivity::InputValues inputs;
  const std::vector<sensitivity::Response> responses{response("K11", 5.0, true), response("K12", 1.0, true),
                                                     response("lambda1", 2.0, false)};
  sensitivity::UncertaintySpec spread;
  spread.inputs.push_back(
      {sensitivity::Input::s_joint_stiffness, sensitivity::Distribution::interval, 2e8, 3e8, "Ksp"});
  const SensitivityRecord r = sensitivity_record(responses, inputs, spread, responses);

  ASSERT_EQ(r.input_values.size(), sensitivity::kInputCount);
  EXPECT_EQ(r.input_values[static_cast<std::size_t>(sensitivity::Input::s_joint_stiffness)],
            inputs.physical.s_joint_stiffness_n_per_m);
  EXPECT_EQ(r.derivatives.count("K12"), 0U);  // off the diagonal: not recorded
  ASSERT_TRUE(r.derivatives.at("K11").has_value());
  EXPECT_FALSE(r.derivatives.at("lambda1").has_value());
  // sd = |dK11/dKsp| (b - a) / sqrt(12), the only uncertain input.
  const double d_ksp = 1.0 + static_cast<double>(sensitivity::Input::s_joint_stiffness);
  ASSERT_TRUE(r.first_order_sd.has_value());
  EXPECT_NEAR(r.first_order_sd->at("K11"), d_ksp * 1e8 / std::sqrt(12.0), 1e-9 * d_ksp * 1e8);
  EXPECT_EQ(r.first_order_sd->count("lambda1"), 0U);  // no derivative: no band

  const json j = to_json(r);
  EXPECT_EQ(j["inputs"].size(), sensitivity::kInputCount);
  EXPECT_EQ(j["inputs"][0], sensitivity::input_table()[0].key);
  for (const auto& v : j["derivatives"]["lambda1"]) EXPECT_TRUE(v.is_null());
  EXPECT_EQ(to_json(sensitivity_record_from_json(j, "b")).dump(), j.dump());
}

TEST(SensitivityRecord, EachDefectIsNamedByItsPath) {
  const json good = to_json(sensitivity_record({response("K11", 5.0, true)}, {}, std::nullopt, {}));
  ASSERT_EQ(refusal(sensitivity_record_from_json, good), "");
  EXPECT_EQ(refusal(sensitivity_record_from_json, json(3)), "models.m.block is 3, not an object");
  json bad = good;
  bad["inputs"][3] = "physical.foo";
  EXPECT_NE(refusal(sensitivity_record_from_json, bad).find("models.m.block.inputs[3] is \"physical.foo\""),
            std::string::npos);
  bad = good;
  bad["derivatives"]["K11"][2] = "x";
  EXPECT_NE(refusal(sensitivity_record_from_json, bad).find("models.m.block.derivatives.K11 holds \"x\""),
            std::string::npos);
  // A null among numbers is an input the model's method does not differentiate: read as NaN,
  // written as null again.
  json partial = good;
  partial["derivatives"]["K11"][8] = nullptr;
  const SensitivityRecord read = sensitivity_record_from_json(partial, "b");
  EXPECT_TRUE(std::isnan(read.derivatives.at("K11")->at(8)));
  EXPECT_EQ(read.derivatives.at("K11")->at(7), good["derivatives"]["K11"][7].get<double>());
  EXPECT_EQ(to_json(read).dump(), partial.dump());
  // The writer: an input the model does not differentiate is null; a derivative that is not
  // finite for one it does is the model's numerical failure.
  auto mask = sensitivity::ModelSensitivity::all_differentiated();
  mask[8] = false;
  sensitivity::Response bad_response = response("K11", 5.0, true);
  bad_response.derivative[8] = std::nan("");
  EXPECT_TRUE(
      to_json(sensitivity_record({bad_response}, {}, std::nullopt, {}, mask))["derivatives"]["K11"][8].is_null());
  bad_response.derivative[3] = std::numeric_limits<double>::infinity();
  try {
    (void)sensitivity_record({bad_response}, {}, std::nullopt, {}, mask);
    ADD_FAILURE() << "a non-finite derivative was recorded";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.kind(), core::ErrorKind::numerical);
    EXPECT_NE(std::string(e.what()).find("dK11/dmu_c is inf"), std::string::npos) << e.what();
  }
  bad = good;
  bad["first_order_sd"] = {{"K11", -1.0}};
  EXPECT_EQ(refusal(sensitivity_record_from_json, bad),
            "models.m.block.first_order_sd.K11 is -1.0, not a finite number >= 0");
  bad = good;
  bad.erase("derivatives");
  EXPECT_EQ(refusal(sensitivity_record_from_json, bad), "models.m.block has no \"derivatives\" object");
}

TEST(SensitivityRecord, TheMonteCarloBlockRoundTripsAndEachDefectIsNamedByItsPath) {
  // The block keeps the responses that have samples and finite statistics.
  sensitivity::ResponseBand k11, k22, none;
  k11.name = "K11", k11.samples = 10, k11.mc_mean = 5.0, k11.mc_sd = 0.5, k11.mc_p025 = 4.1, k11.mc_p975 = 5.9;
  k22.name = "K22", k22.samples = 10, k22.mc_mean = std::nan(""), k22.mc_sd = 0.1;
  none.name = "K33";
  const MonteCarloRecord mc = monte_carlo_record({k11, k22, none}, 10, 1, 0x0123456789abcdefULL);
  ASSERT_EQ(mc.responses.size(), 1U);
  EXPECT_EQ(mc.responses.at("K11").p975, 5.9);
  SensitivityRecord r = sensitivity_record({response("K11", 5.0, true)}, {}, std::nullopt, {});
  r.monte_carlo = mc;
  const json good = to_json(r);
  EXPECT_EQ(good["monte_carlo"]["seed"], "0123456789abcdef");
  EXPECT_EQ(to_json(sensitivity_record_from_json(good, "b")).dump(), good.dump());

  const auto with = [&good](const std::function<void(json&)>& change) {
    json bad = good;
    change(bad["monte_carlo"]);
    return refusal(sensitivity_record_from_json, bad);
  };
  EXPECT_EQ(with([](json& m) { m["samples"] = 0; }),
            "models.m.block.monte_carlo.samples is 0, not an integer in [1, 9223372036854775807]");
  EXPECT_EQ(with([](json& m) { m["failed_samples"] = 11; }),
            "models.m.block.monte_carlo.failed_samples is 11, not an integer in [0, 10]");
  EXPECT_EQ(with([](json& m) { m["seed"] = "0123456789ABCDEF"; }),
            "models.m.block.monte_carlo.seed is \"0123456789ABCDEF\", not 16 hex digits");
  EXPECT_EQ(with([](json& m) { m["seed"] = 81985529216486895; }),
            "models.m.block.monte_carlo.seed is 81985529216486895, not 16 hex digits");
  EXPECT_EQ(with([](json& m) { m["responses"]["K11"]["mean"] = nullptr; }),
            "models.m.block.monte_carlo.responses.K11.mean is null, not a finite number");
  EXPECT_EQ(with([](json& m) { m["responses"]["K11"]["sd"] = -0.5; }),
            "models.m.block.monte_carlo.responses.K11: sd -0.5 < 0 or p025 4.1 > p975 5.9");
  EXPECT_EQ(with([](json& m) { m["responses"]["K11"]["p025"] = 6.0; }),
            "models.m.block.monte_carlo.responses.K11: sd 0.5 < 0 or p025 6 > p975 5.9");
  EXPECT_EQ(with([](json& m) { m["responses"] = json::array(); }),
            "models.m.block.monte_carlo.responses is not an object");
}

json richardson_block() {
  return {
      {"ratio", 1.5},
      {"element_sizes_m", {4.5e-3, 3e-3, 2e-3}},
      {"dofs", {300, 700, 1500}},
      {"eigenvalues", {{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, {1.1, 2.1, 3.1, 4.1, 5.1, 6.1}, {1.2, 2.2, 3.2, 4.2, 5.2, 6.2}}},
      {"eigenvalue_orders", {2.0, nullptr, 1.5, 2.5, 3.0, nullptr}},
      {"eigenvalue_extrapolated", {true, false, true, true, false, false}},
      {"extrapolated_eigenvalues", {1.3, 2.2, 3.3, 4.3, 5.2, 6.2}},
      {"order_band", {0.5, 4.0}},
      {"significant_entries", 12},
      {"extrapolated_entries", 7},
      {"rule", "levels coarse to fine"}};
}

TEST(ExtrapolationRecord, ReadsEveryFieldAndWritesTheSameBlock) {
  const ExtrapolationRecord r = extrapolation_record_from_json(richardson_block(), "b");
  EXPECT_EQ(r.ratio, 1.5);
  EXPECT_EQ(r.dofs[2], 1500);
  EXPECT_EQ(r.eigenvalues[1][3], 4.1);
  EXPECT_EQ(r.eigenvalue_orders[0], 2.0);
  EXPECT_FALSE(r.eigenvalue_orders[1].has_value());
  EXPECT_TRUE(r.eigenvalue_extrapolated[3]);
  EXPECT_EQ(r.order_band[1], 4.0);
  EXPECT_EQ(r.extrapolated_entries, 7);
  EXPECT_EQ(to_json(r).dump(), richardson_block().dump());
}

TEST(ExtrapolationRecord, EachDefectIsNamedByItsPath) {
  json bad = richardson_block();
  bad["element_sizes_m"] = {2e-3, 3e-3, 4.5e-3};
  EXPECT_NE(refusal(extrapolation_record_from_json, bad).find("element_sizes_m is [0.002,0.003,0.0045], not coarse"),
            std::string::npos);
  bad = richardson_block();
  bad["eigenvalue_orders"][4] = "fast";
  EXPECT_EQ(refusal(extrapolation_record_from_json, bad),
            "models.m.block.eigenvalue_orders[4] is \"fast\", not a finite number or null");
  bad = richardson_block();
  bad["extrapolated_entries"] = 13;
  EXPECT_EQ(refusal(extrapolation_record_from_json, bad),
            "models.m.block.extrapolated_entries 13 exceeds significant_entries 12");
  bad = richardson_block();
  bad["ratio"] = 1.0;
  EXPECT_EQ(refusal(extrapolation_record_from_json, bad), "models.m.block.ratio is 1.0, not a number > 1");
  bad = richardson_block();
  bad["dofs"] = {300, 700};
  EXPECT_EQ(refusal(extrapolation_record_from_json, bad),
            "models.m.block.dofs is [300,700], not 3 entries (a positive integer each)");
}

}  // namespace
}  // namespace pkm::batch
