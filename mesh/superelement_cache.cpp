#include "mesh/superelement_cache.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/file_lock.hpp"
#include "core/hash.hpp"
#include "fem/superelement_file.hpp"

namespace pkm::mesh {
namespace {

// The file name's prefix and the condensation of each kind of body.
const char* file_prefix(const LinkBody&) noexcept {
  return "link";
}
const char* file_prefix(const JointBody&) noexcept {
  return "joint";
}
fem::Superelement condense(const LinkBody& body, fem::SuperelementReport* report) {
  return condense_link_body(body, report);
}
fem::Superelement condense(const JointBody& body, fem::SuperelementReport* report) {
  return condense_joint_body(body, report);
}

}  // namespace

SuperelementCache::SuperelementCache(std::string folder, std::ostream* log) : folder_(std::move(folder)), log_(log) {}

void SuperelementCache::say(const std::string& line) {
  if (log_ != nullptr) *log_ << line << '\n' << std::flush;
}

SuperelementCache::Stats SuperelementCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

std::string SuperelementCache::folder() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return folder_;
}

std::string SuperelementCache::file_for(const char* prefix, const std::string& key) const {
  const std::string f = folder();
  return f.empty() ? std::string() : fmt::format("{}/{}-{}.pkmse", f, prefix, core::hex64(core::fnv1a64(key)));
}

std::string SuperelementCache::file_for(const LinkBody& body) const {
  return file_for(file_prefix(body), identity(body));
}

std::string SuperelementCache::file_for(const JointBody& body) const {
  return file_for(file_prefix(body), identity(body));
}

std::shared_ptr<const fem::Superelement> SuperelementCache::link(const LinkBody& body) {
  LinkBuilder builder;
  const std::string key = identity(body);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = built_by_builder_.find(key); it != built_by_builder_.end()) return it->second;
    builder = link_builder_;
  }
  if (builder) {
    if (auto s = builder(body)) {
      auto built = std::make_shared<const fem::Superelement>(std::move(*s));
      std::lock_guard<std::mutex> lock(mutex_);
      return built_by_builder_.emplace(key, std::move(built)).first->second;
    }
  }
  return get(body);
}

void SuperelementCache::set_link_builder(LinkBuilder builder) {
  std::lock_guard<std::mutex> lock(mutex_);
  link_builder_ = std::move(builder);
  built_by_builder_.clear();
}

std::shared_ptr<const fem::Superelement> SuperelementCache::joint(const JointBody& body) {
  return get(body);
}

template <class Body>
std::shared_ptr<const fem::Superelement> SuperelementCache::get(const Body& body) {
  const std::string key = identity(body);
  std::promise<std::shared_ptr<const fem::Superelement>> promise;
  std::shared_future<std::shared_ptr<const fem::Superelement>> future;
  bool build_here = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = bodies_.find(key);
    if (it != bodies_.end()) {
      future = it->second;
    } else {
      build_here = true;
      future = promise.get_future().share();
      bodies_.emplace(key, future);
    }
  }
  if (!build_here) return future.get();  // built (or being built) by another call
  try {
    auto s = load_or_build(body, key);
    promise.set_value(s);
    return s;
  } catch (...) {
    // Forget the failure so that a later call retries, and pass it to the waiting threads.
    promise.set_exception(std::current_exception());
    std::lock_guard<std::mutex> lock(mutex_);
    bodies_.erase(key);
    throw;
  }
}

template <class Body>
std::shared_ptr<const fem::Superelement> SuperelementCache::load_or_build(const Body& body, const std::string& key) {
  const std::string description = describe(body);
  std::string path = file_for(file_prefix(body), key);
  if (!path.empty()) {
    try {
      core::create_folders(std::filesystem::path(path).parent_path().string());
    } catch (const core::Error& e) {
      forget_folder(e.what());
      path.clear();
    }
  }
  const core::FileLock body_lock(path);
  if (!path.empty() && std::filesystem::exists(path)) {
    try {
      auto s = std::make_shared<fem::Superelement>(fem::read_superelement(path, key));
      fem::check_superelement(*s);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.read;
      }
      say(fmt::format("superelements: read {} from {}", description, path));
      return s;
    } catch (const core::Error& e) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.refused;
      }
      say(fmt::format("superelements: refusing {} ({}); rebuilding it", path, e.what()));
    }
  }
  fem::SuperelementReport report;
  auto s = std::make_shared<fem::Superelement>(condense(body, &report));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.built;
    stats_.build_seconds += report.seconds;
  }
  say(fmt::format(
      "superelements: built {} ({} DOFs condensed to 12 in {:.1f} s; rigid modes: 6th eigenvalue "
      "{:.1e}, 7th {:.1e} of the largest)",
      description, report.model_dofs, report.seconds, report.sixth_eigen_fraction, report.seventh_eigen_fraction));
  if (!path.empty()) {
    try {
      fem::write_superelement(path, *s, key);
    } catch (const core::Error& e) {
      forget_folder(e.what());
    }
  }
  return s;
}

void SuperelementCache::forget_folder(const std::string& reason) {
  std::string gone;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    gone = folder_;
    folder_.clear();
  }
  say(fmt::format("superelements: cannot keep superelements in {} ({}); running without the on-disk cache", gone,
                  reason));
}

}  // namespace pkm::mesh
