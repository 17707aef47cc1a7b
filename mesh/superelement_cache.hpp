#pragma once
// The link bodies' and the joints' superelements, built once and kept: in memory for the process (threads
// share one build: a second thread asking for a body being built waits for it) and on disk in
// a folder shared by processes and MPI ranks, one file per body named by the FNV-1a hash of
// its identity (mesh/link_body.hpp). A file is used only when its identity equals the asking
// body's, its checksum holds and it passes the rigid-mode check; otherwise it is rebuilt and
// replaced atomically. Processes sharing the folder take an advisory lock per body while they
// look for and build it, so one of them builds and the others read its file. A folder that
// cannot be created or written is said once on the log and the cache runs in memory only.
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>

#include "fem/superelement.hpp"
#include "mesh/joint_superelement.hpp"
#include "mesh/link_body.hpp"

namespace pkm::mesh {

class SuperelementCache {
 public:
  /// `folder` empty: memory only. `log` (may be null) receives one line per body built, read
  /// or refused, and the folder's problems.
  explicit SuperelementCache(std::string folder = {}, std::ostream* log = nullptr);

  /// The body's superelement; throws what building it throws (GmshError, fem errors).
  [[nodiscard]] std::shared_ptr<const fem::Superelement> link(const LinkBody& body);
  /// A link body built by other means than meshing it (a check that morphs a body's mesh onto
  /// another length): returns the superelement, or nothing to let the cache build it as usual.
  using LinkBuilder = std::function<std::optional<fem::Superelement>(const LinkBody& body)>;
  /// Consults `builder` (empty: none) for every link body asked for from now on, unless the
  /// builder already built it; when it returns nothing the cache serves the body as usual (from
  /// memory, the folder or Gmsh). What it builds is kept in memory only, apart from the bodies the
  /// cache builds, and forgotten at the next call of this function.
  void set_link_builder(LinkBuilder builder);
  /// The joint's superelement (mesh/joint_superelement.hpp); throws as link() does.
  [[nodiscard]] std::shared_ptr<const fem::Superelement> joint(const JointBody& body);

  struct Stats {
    int built = 0;    ///< condensed in this process
    int read = 0;     ///< read from the folder
    int refused = 0;  ///< files found stale, damaged or foreign (then rebuilt)
    double build_seconds = 0.0;
  };
  [[nodiscard]] Stats stats() const;
  /// The folder in use ("" when memory only, also after a write failure).
  [[nodiscard]] std::string folder() const;
  /// The file a body is kept in (whether or not it exists).
  [[nodiscard]] std::string file_for(const LinkBody& body) const;
  [[nodiscard]] std::string file_for(const JointBody& body) const;

 private:
  /// One path for both kinds of body (LinkBody, JointBody: identity(), describe() and their
  /// condensation); the file and the description are made only when the body is not in memory.
  template <class Body>
  std::shared_ptr<const fem::Superelement> get(const Body& body);
  template <class Body>
  std::shared_ptr<const fem::Superelement> load_or_build(const Body& body, const std::string& key);
  /// "<folder>/<prefix>-<FNV-1a of key>.pkmse", "" when memory only.
  [[nodiscard]] std::string file_for(const char* prefix, const std::string& key) const;
  void say(const std::string& line);
  /// After a folder error: memory only from now on, said once on the log.
  void forget_folder(const std::string& reason);

  mutable std::mutex mutex_;
  std::string folder_;
  std::ostream* log_;
  std::map<std::string, std::shared_future<std::shared_ptr<const fem::Superelement>>> bodies_;
  LinkBuilder link_builder_;
  std::map<std::string, std::shared_ptr<const fem::Superelement>> built_by_builder_;
  Stats stats_;
};

}  // namespace pkm::mesh
