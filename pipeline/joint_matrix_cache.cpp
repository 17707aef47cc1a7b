#include "pipeline/joint_matrix_cache.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_lock.hpp"
#include "core/hash.hpp"
#include "core/stopwatch.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::pipeline {
namespace {

// What a kind's files are called and begin with, and how the log names them.
struct KindText {
  const char* file_prefix;
  const char* header;
  const char* what;
};
KindText text_of(JointMatrixKind kind) {
  if (kind == JointMatrixKind::contact_tangents)
    return {"contact-tangents", "pkmfem contact tangents 1", "the joints' contact tangents"};
  return {"bonded-joint-matrices", "pkmfem bonded joint matrices 1", "the bonded joints' matrices"};
}

struct Memory {
  std::mutex mutex;
  std::map<std::pair<JointMatrixKind, std::string>, JointMatrixPair> pairs;
  /// The keys whose computation threw, with what it threw: asked again (a Monte Carlo sample at
  /// the next pose), they throw the same without computing again.
  std::map<std::pair<JointMatrixKind, std::string>, std::exception_ptr> failed;
};
Memory& memory() {
  static Memory m;
  return m;
}

std::string file_for(const std::string& folder, const KindText& kind, const std::string& key) {
  return fmt::format("{}/{}-{:016x}.txt", folder, kind.file_prefix, core::fnv1a64(key));
}

// The pair in `path` when its header and key are these and it holds 72 finite numbers.
std::optional<JointMatrixPair> read_pair(const std::string& path, const KindText& kind, const std::string& key) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string header, stored_key;
  if (!std::getline(in, header) || header != kind.header || !std::getline(in, stored_key) || stored_key != key)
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

void write_pair(const std::string& path, const KindText& kind, const std::string& key, const JointMatrixPair& p) {
  core::write_file_atomically(path, [&](std::ostream& out) {
    out << kind.header << '\n' << key << '\n';
    for (const core::Matrix6* m : {&p.first, &p.second})
      for (int i = 0; i < 6; ++i)
        out << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", (*m)(i, 0), (*m)(i, 1), (*m)(i, 2),
                           (*m)(i, 3), (*m)(i, 4), (*m)(i, 5));
  });
}

}  // namespace

JointMatrixPair cached_joint_matrices(JointMatrixKind kind, const std::string& key,
                                      const std::function<JointMatrixPair()>& compute) {
  const KindText text = text_of(kind);
  Memory& mem = memory();
  // Held while reading or computing: the other threads wait, and a key is computed once.
  const std::lock_guard<std::mutex> lock(mem.mutex);
  const auto slot = std::make_pair(kind, key);
  if (const auto it = mem.pairs.find(slot); it != mem.pairs.end()) return it->second;
  if (const auto it = mem.failed.find(slot); it != mem.failed.end()) std::rethrow_exception(it->second);
  const std::string folder = superelement_cache().folder();
  const std::string path = folder.empty() ? std::string() : file_for(folder, text, key);
  // Held while reading or computing, across processes: of the MPI ranks or batches that ask for
  // one key at once, one computes and writes it, the others then read it (core/file_lock.hpp).
  std::string lock_path = path;
  try {
    if (!path.empty()) core::create_folders(folder);
  } catch (const core::Error&) {
    lock_path.clear();  // written below or said there
  }
  const core::FileLock file_lock(lock_path);
  if (!path.empty()) {
    if (const auto stored = read_pair(path, text, key)) {
      std::cerr << fmt::format("superelements: read {} from {}\n", text.what, path);
      return mem.pairs.emplace(slot, *stored).first->second;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  JointMatrixPair computed;
  try {
    computed = compute();
  } catch (...) {
    mem.failed.emplace(slot, std::current_exception());
    throw;
  }
  const double seconds = core::seconds_since(t0);
  if (path.empty()) {
    std::cerr << fmt::format("superelements: computed {} ({:.1f} s), kept in memory\n", text.what, seconds);
  } else {
    try {
      core::create_folders(folder);
      write_pair(path, text, key, computed);
      std::cerr << fmt::format("superelements: computed {} ({:.1f} s), written to {}\n", text.what, seconds, path);
    } catch (const core::Error& e) {
      std::cerr << fmt::format("superelements: computed {} ({:.1f} s), kept in memory: {}\n", text.what, seconds,
                               e.what());
    }
  }
  return mem.pairs.emplace(slot, computed).first->second;
}

}  // namespace pkm::pipeline
