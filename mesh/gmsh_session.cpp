#include "mesh/gmsh_session.hpp"

#include <gmsh.h>

#include <atomic>
#include <exception>

namespace pkm::mesh {
namespace {
std::atomic<bool> g_active{false};
}

GmshSession::GmshSession(bool verbose) {
  if (g_active.exchange(true)) {
    throw GmshError("GmshSession: a Gmsh session is already active (Gmsh has global state)");
  }
  try {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", verbose ? 5 : 0);
  } catch (...) {
    g_active = false;
    rethrow_gmsh_error("initializing Gmsh");
  }
}

GmshSession::~GmshSession() {
  try {
    gmsh::finalize();
  } catch (...) {  // a destructor must not throw; Gmsh's state is gone either way
  }
  g_active = false;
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
