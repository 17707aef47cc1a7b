#include "apps/superelement_option.hpp"

#include "pipeline/superelement_store.hpp"

namespace pkm::apps {

void add_superelement_cache_option(CLI::App& sub, std::string& folder) {
  sub.add_option("--superelement-cache", folder,
                 "folder of the solid_reduced leg's link superelements, \"none\" for memory only (default: "
                 "$PKMFEM_SUPERELEMENT_CACHE, else $XDG_CACHE_HOME or ~/.cache, /pkmfem/superelements)");
}

void apply_superelement_cache_option(const std::string& folder) {
  if (folder.empty()) return;
  pipeline::use_superelement_folder(folder == "none" ? std::string() : folder);
}

}  // namespace pkm::apps
