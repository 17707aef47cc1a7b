#pragma once
// The one root of every error pkmfem throws on purpose. Each error has a kind, and the kind
// alone decides what happens to it: the command line maps it to an exit code (exit_code), and
// a batch records it against the pose by name (to_string) and goes on.
//
//   input      a case file, an option, a data file or a parameter that cannot be used
//   pose       a pose the mechanism cannot take (no inverse kinematics, a limit violated)
//   numerical  a computation the inputs make impossible: a singular or indefinite stiffness,
//              a contact problem without a solution, a result that is not finite
//   io         a file or folder that cannot be read or written (the OS reason is named)
//   internal   a broken invariant of pkmfem itself
//
// Input, pose, numerical and io errors are the user's to fix: the message names what, where
// (file, key, limb, joint) and the values involved.
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pkm::core {

enum class ErrorKind { input, pose, numerical, io, internal };

/// "input", "pose", "numerical", "io", "internal".
[[nodiscard]] const char* to_string(ErrorKind kind) noexcept;
/// The kind named `name` (as to_string writes it); none for another name.
[[nodiscard]] std::optional<ErrorKind> find_error_kind(std::string_view name) noexcept;
/// Every kind's name, in declaration order.
[[nodiscard]] std::vector<std::string> error_kind_names();

/// The command line's exit code of an error of this kind: 1 for the user's errors (input,
/// pose, numerical, io), 3 for internal ones. (2 is usage, 4 an interrupted batch.)
[[nodiscard]] int exit_code(ErrorKind kind) noexcept;

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  [[nodiscard]] ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace pkm::core
