#include "core/error.hpp"

#include "core/name_table.hpp"

namespace pkm::core {

namespace {

constexpr NameTable<ErrorKind, 5> kKindNames{{{ErrorKind::input, "input"},
                                              {ErrorKind::pose, "pose"},
                                              {ErrorKind::numerical, "numerical"},
                                              {ErrorKind::io, "io"},
                                              {ErrorKind::internal, "internal"}}};

}  // namespace

const char* to_string(ErrorKind kind) noexcept {
  return name_in(kKindNames, kind);
}

std::optional<ErrorKind> find_error_kind(std::string_view name) noexcept {
  return find_in(kKindNames, name);
}

std::vector<std::string> error_kind_names() {
  return names_in(kKindNames);
}

int exit_code(ErrorKind kind) noexcept {
  return kind == ErrorKind::internal ? 3 : 1;
}

}  // namespace pkm::core
