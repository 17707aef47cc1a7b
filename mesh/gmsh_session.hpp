#pragma once
// RAII around the Gmsh SDK's global state (gmsh::initialize / gmsh::finalize), and the
// conversion of Gmsh's exceptions (Gmsh 4.8 throws std::string or int, not
// std::exception) into a typed GmshError. Gmsh is used in mesh/ only.
#include <string>
#include <utility>

#include "core/error.hpp"

namespace pkm::mesh {

/// An error raised inside Gmsh (or by the mesh adapters around it). Kind internal: Gmsh
/// failing on geometry that passed validation is pkmfem's to fix.
class GmshError : public core::Error {
 public:
  explicit GmshError(const std::string& message) : core::Error(core::ErrorKind::internal, message) {}
  /// A Gmsh failure that the inputs cause (options out of range, a body that cannot be meshed
  /// at the sizes asked for): an input error.
  GmshError(core::ErrorKind kind, const std::string& message) : core::Error(kind, message) {}
};

/// One Gmsh session: exclusive use of the process's Gmsh instance (initialized on first use,
/// finalized at exit) with empty models at its start and end (gmsh::clear) and the meshing
/// options pkmfem sets back at Gmsh's defaults at its start, so a mesh does not depend on what
/// the process meshed before. Gmsh has
/// process-global state and is not thread-safe: a session on another thread waits for this
/// one to end; a second session on the same thread throws GmshError. `verbose` = false
/// silences Gmsh's terminal. A session left by an exception (a Gmsh failure, say a tube its
/// mesher cannot tetrahedralise) finalizes Gmsh instead of clearing it: what a failed mesh
/// leaves behind is not all in the models that clear() removes, so the next session starts from
/// a fresh initialize, and a failure at one pose does not spoil the next.
class GmshSession {
 public:
  explicit GmshSession(bool verbose = false);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  int exceptions_at_start_;
};

/// Rethrows whatever Gmsh threw as GmshError("<what>: <Gmsh message>"). Call inside a
/// catch (...) block.
[[noreturn]] void rethrow_gmsh_error(const std::string& what);

/// Runs f() and converts Gmsh's exceptions: gmsh_call("meshing the tube", [&] { ... }).
template <class F>
decltype(auto) gmsh_call(const std::string& what, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const GmshError&) {
    throw;
  } catch (...) {
    rethrow_gmsh_error(what);
  }
}

}  // namespace pkm::mesh
