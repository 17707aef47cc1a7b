#include "pipeline/contact_tangent_cache.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/stopwatch.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {
namespace {

constexpr const char* kHeader = "pkmfem contact tangents 1";

struct Memory {
  std::mutex mutex;
  std::map<std::string, JointMatrixPair> pairs;
};
Memory& memory() {
  static Memory m;
  return m;
}

std::string file_for(const std::string& folder, const std::string& key) {
  return fmt::format("{}/contact-tangents-{:016x}.txt", folder, core::fnv1a64(key));
}

// The pair in `path` when its header and key are these and it holds 72 finite numbers.
std::optional<JointMatrixPair> read_pair(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string header, stored_key;
  if (!std::getline(in, header) || header != kHeader || !std::getline(in, stored_key) || stored_key != key)
    return std::nullopt;
  JointMatrixPair p;
  for (core::Matrix6* m : {&p.first, &p.second}) {
    for (int i = 0; i < 36; ++i) {
      double v = 0.0;
      if (!(in >> v) || !std::isfinite(v)) return std::nullopt;
      (*m)(i / 6, i % 6) = v;
    }
  }
  return p;
}

void write_pair(const std::string& path, const std::string& key, const JointMatrixPair& p) {
  core::write_file_atomically(path, [&](std::ostream& out) {
    out << kHeader << '\n' << key << '\n';
    for (const core::Matrix6* m : {&p.first, &p.second})
      for (int i = 0; i < 6; ++i)
        out << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", (*m)(i, 0), (*m)(i, 1), (*m)(i, 2),
                           (*m)(i, 3), (*m)(i, 4), (*m)(i, 5));
  });
}

}  // namespace

JointMatrixPair cached_contact_tangents(const std::string& key, const std::function<JointMatrixPair()>& compute) {
  Memory& mem = memory();
  // Held while reading or computing: the other threads wait, and a key is computed once.
  const std::lock_guard<std::mutex> lock(mem.mutex);
  if (const auto it = mem.pairs.find(key); it != mem.pairs.end()) return it->second;
  const std::string folder = superelement_cache().folder();
  const std::string path = folder.empty() ? std::string() : file_for(folder, key);
  if (!path.empty()) {
    if (const auto stored = read_pair(path, key)) {
      std::cerr << fmt::format("superelements: read the joints' contact tangents from {}\n", path);
      return mem.pairs.emplace(key, *stored).first->second;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const JointMatrixPair computed = compute();
  const double seconds = core::seconds_since(t0);
  if (path.empty()) {
    std::cerr << fmt::format("superelements: computed the joints' contact tangents ({:.1f} s), kept in memory\n",
                             seconds);
  } else {
    try {
      core::create_folders(folder);
      write_pair(path, key, computed);
      std::cerr << fmt::format("superelements: computed the joints' contact tangents ({:.1f} s), written to {}\n",
                               seconds, path);
    } catch (const core::Error& e) {
      std::cerr << fmt::format("superelements: computed the joints' contact tangents ({:.1f} s), kept in memory: {}\n",
                               seconds, e.what());
    }
  }
  return mem.pairs.emplace(key, computed).first->second;
}

}  // namespace pkm::pipeline
