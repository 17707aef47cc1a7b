#include "pipeline/superelement_store.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "core/error.hpp"

namespace pkm::pipeline {
namespace {

std::mutex g_mutex;
std::optional<std::string> g_folder;
std::unique_ptr<mesh::SuperelementCache> g_cache;
std::string g_cache_folder;  // the folder the cache was created with

}  // namespace

std::string default_superelement_folder() {
  if (const char* e = std::getenv("PKMFEM_SUPERELEMENT_CACHE")) return e;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0')
    return std::string(x) + "/pkmfem/superelements";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0')
    return std::string(h) + "/.cache/pkmfem/superelements";
  return {};
}

void use_superelement_folder(const std::string& folder) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_cache && g_cache_folder != folder) {
    throw core::Error(core::ErrorKind::internal,
                      fmt::format("the superelement cache is already in use with folder \"{}\"", g_cache_folder));
  }
  g_folder = folder;
}

mesh::SuperelementCache& superelement_cache() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_cache) {
    g_cache_folder = g_folder ? *g_folder : default_superelement_folder();
    g_cache = std::make_unique<mesh::SuperelementCache>(g_cache_folder, &std::cerr);
  }
  return *g_cache;
}

}  // namespace pkm::pipeline
