#pragma once
// For the batch report: the HTML of one set's summary of the Richardson-extrapolated solid leg
// (batch/report_extrapolation.hpp, which reduces the records to it).
#include <nlohmann/json.hpp>
#include <string>

namespace pkm::postproc {

/// The HTML paragraph and table of one set's summary, in plain words.
[[nodiscard]] std::string extrapolation_html(const std::string& set_name, const nlohmann::json& summary);

}  // namespace pkm::postproc
