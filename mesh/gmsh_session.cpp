#include "mesh/gmsh_session.hpp"

#include <gmsh.h>

#include <array>
#include <exception>
#include <mutex>

namespace pkm::mesh {
namespace {

// Gmsh is initialized once per process, on first use, and finalized at exit: initialize and
// finalize cost ~0.7 ms together, more than a whole beam-leg build. A session is a lock on
// that one instance: sessions on other threads wait (Gmsh is not thread-safe), a second
// session on the same thread throws (it would deadlock), and a session clears Gmsh's models
// when it ends, so every session starts from an empty model as with a fresh initialize.
std::mutex g_mutex;
thread_local bool t_holding = false;

// The meshing options pkmfem's meshers set (mesh/*.cpp, tests/support). clear() keeps options, so
// without a reset one mesher's settings would leak into the next session's mesh (a tube meshed
// after a joint would differ from the same tube in a fresh process). Each session starts with
// these at the values Gmsh had when initialized. A mesher that sets another option adds it here.
constexpr std::array<const char*, 7> kMeshOptions{"Mesh.MeshSizeMax",           "Mesh.MeshSizeMin",
                                                  "Mesh.MeshSizeFromCurvature", "Mesh.MeshSizeExtendFromBoundary",
                                                  "Mesh.MeshSizeFromPoints",    "Mesh.SecondOrderIncomplete",
                                                  "Mesh.SecondOrderLinear"};

struct ProcessGmsh {
  bool initialized = false;
  std::array<double, kMeshOptions.size()> defaults{};
  ~ProcessGmsh() {
    if (!initialized) return;
    try {
      gmsh::finalize();
    } catch (...) {  // at exit; nothing left to report to
    }
  }
};
ProcessGmsh g_gmsh;

}  // namespace

GmshSession::GmshSession(bool verbose) : exceptions_at_start_(std::uncaught_exceptions()) {
  if (t_holding) {
    throw GmshError("GmshSession: a Gmsh session is already active on this thread (Gmsh has global state)");
  }
  g_mutex.lock();
  t_holding = true;
  try {
    if (!g_gmsh.initialized) {
      gmsh::initialize(0, nullptr, false);
      g_gmsh.initialized = true;
      for (std::size_t i = 0; i < kMeshOptions.size(); ++i)
        gmsh::option::getNumber(kMeshOptions[i], g_gmsh.defaults[i]);
    }
    for (std::size_t i = 0; i < kMeshOptions.size(); ++i) gmsh::option::setNumber(kMeshOptions[i], g_gmsh.defaults[i]);
    gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", verbose ? 5 : 0);
  } catch (...) {
    t_holding = false;
    g_mutex.unlock();
    rethrow_gmsh_error("initializing Gmsh");
  }
}

GmshSession::~GmshSession() {
  try {
    if (std::uncaught_exceptions() > exceptions_at_start_) {
      g_gmsh.initialized = false;  // the next session initializes again
      gmsh::finalize();
    } else {
      gmsh::clear();
    }
  } catch (...) {  // a destructor must not throw; the next session starts with clear() too
  }
  t_holding = false;
  g_mutex.unlock();
}

void rethrow_gmsh_error(const std::string& what) {
  try {
    throw;
  } catch (const std::string& s) {
    throw GmshError(what + ": " + s);
  } catch (const char* s) {
    throw GmshError(what + ": " + s);
  } catch (int code) {
    std::string last;
    try {
      gmsh::logger::getLastError(last);
    } catch (...) {
    }
    throw GmshError(what + ": Gmsh error " + std::to_string(code) + (last.empty() ? "" : " (" + last + ")"));
  } catch (const std::exception& e) {
    throw GmshError(what + ": " + e.what());
  } catch (...) {
    throw GmshError(what + ": unknown exception from Gmsh");
  }
}

}  // namespace pkm::mesh
