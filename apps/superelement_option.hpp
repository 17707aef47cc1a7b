#pragma once
// --superelement-cache DIR of the FE commands: where the solid_reduced leg keeps its link
// superelements (pipeline/superelement_store.hpp gives the default); "none" keeps them in
// memory only.
#include <CLI/CLI.hpp>
#include <string>

namespace pkm::apps {

void add_superelement_cache_option(CLI::App& sub, std::string& folder);
/// Applies the option's value (nothing when it was not given).
void apply_superelement_cache_option(const std::string& folder);

}  // namespace pkm::apps
