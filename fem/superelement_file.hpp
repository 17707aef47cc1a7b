#pragma once
// A superelement on disk: a little-endian binary file written atomically, self-describing
// enough to refuse it when it does not belong to the inputs that ask for it.
//
//   "PKMSUPER" | format version (u32) | identity (the canonical text of every input the
//   superelement depends on, u64 length + bytes) | the Superelement's fields (sizes then
//   doubles and ints) | FNV-1a-64 of everything before it (u64)
//
// read_superelement refuses a file whose magic, version, identity, sizes or checksum do not
// match with SuperelementFileError naming the file and what is wrong, so a cache can rebuild
// it instead of using a stale, truncated or foreign body.
#include <string>

#include "fem/error.hpp"
#include "fem/superelement.hpp"

namespace pkm::fem {

inline constexpr std::uint32_t kSuperelementFormatVersion = 2;

class SuperelementFileError : public FemError {
 public:
  explicit SuperelementFileError(const std::string& message) : FemError(message, core::ErrorKind::io) {}
};

/// The file's bytes for `s` built from the inputs described by `identity`.
[[nodiscard]] std::string encode_superelement(const Superelement& s, const std::string& identity);

/// Decodes `bytes` (read from `path`, for messages); throws SuperelementFileError unless they
/// hold a complete superelement of format kSuperelementFormatVersion whose identity equals
/// `identity`.
[[nodiscard]] Superelement decode_superelement(const std::string& bytes, const std::string& identity,
                                               const std::string& path);

/// Writes atomically (core/atomic_file.hpp); throws core::Error of kind io.
void write_superelement(const std::string& path, const Superelement& s, const std::string& identity);
/// Reads and decodes; a missing or unreadable file is SuperelementFileError too.
[[nodiscard]] Superelement read_superelement(const std::string& path, const std::string& identity);

}  // namespace pkm::fem
